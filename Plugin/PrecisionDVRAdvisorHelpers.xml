<ServerManagerConfiguration>
  <!-- The Precision Advisor dock's work where the data is (built-in session
       or pvserver): proxies it makes and polls, never registered. -->
  <ProxyGroup name="precision_dvr_helpers">
    <SourceProxy name="SceneDescriptors" class="vtkPrecisionSceneDescriptors">
      <Documentation>The scene's descriptors for the descriptor mean model (vtkPrecisionSceneDescriptors).</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1" default_values=""/>
      <StringVectorProperty name="TransferFunctionJSON" command="SetTransferFunctionJSON" number_of_elements="1"
                            default_values=""/>
      <Property name="StartCompute" command="StartCompute"/>
      <IntVectorProperty name="State" command="GetState" information_only="1" number_of_elements="1"
                         default_values="0"/>
      <StringVectorProperty name="DescriptorsJSON" command="GetDescriptorsJSON" information_only="1"
                            number_of_elements="1"/>
      <StringVectorProperty name="LastError" command="GetLastError" information_only="1" number_of_elements="1"/>
    </SourceProxy>
    <SourceProxy name="AuditJob" class="vtkPrecisionAuditJob">
      <Documentation>The Precision Advisor's Audit this Volume where the data is (vtkPrecisionAuditJob).</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="ArrayName" command="SetArrayName" number_of_elements="1" default_values=""/>
      <StringVectorProperty name="TransferFunctionJSON" command="SetTransferFunctionJSON" number_of_elements="1"
                            default_values=""/>
      <StringVectorProperty name="Renderer" command="SetRenderer" number_of_elements="1" default_values="vtk-gpu"/>
      <IntVectorProperty name="ImageSize" command="SetImageSize" number_of_elements="2" default_values="200 200"/>
      <DoubleVectorProperty name="CameraPosition" command="SetCameraPosition" number_of_elements="3"
                            default_values="0 0 1"/>
      <DoubleVectorProperty name="CameraFocalPoint" command="SetCameraFocalPoint" number_of_elements="3"
                            default_values="0 0 0"/>
      <DoubleVectorProperty name="CameraViewUp" command="SetCameraViewUp" number_of_elements="3"
                            default_values="0 1 0"/>
      <DoubleVectorProperty name="CameraViewAngle" command="SetCameraViewAngle" number_of_elements="1"
                            default_values="30"/>
      <DoubleVectorProperty name="SampleDistance" command="SetSampleDistance" number_of_elements="1"
                            default_values="0"/>
      <DoubleVectorProperty name="UnitDistance" command="SetUnitDistance" number_of_elements="1" default_values="0"/>
      <IntVectorProperty name="Jitter" command="SetJitter" number_of_elements="1" default_values="0"/>
      <IntVectorProperty name="Shade" command="SetShade" number_of_elements="1" default_values="0"/>
      <IntVectorProperty name="LightKit" command="SetLightKit" number_of_elements="1" default_values="0"/>
      <DoubleVectorProperty name="Material" command="SetMaterial" number_of_elements="4"
                            default_values="0.1 0.7 0.2 10"/>
      <IntVectorProperty name="BlendMode" command="SetBlendMode" number_of_elements="1" default_values="0"/>
      <DoubleVectorProperty name="IsoValues" command="AddIsoValue" clean_command="RemoveAllIsoValues"
                            repeat_command="1" number_of_elements_per_command="1" number_of_elements="0"/>
      <StringVectorProperty name="Source" command="SetSource" number_of_elements="1" default_values=""/>
      <Property name="StartAudit" command="StartAudit"/>
      <Property name="CancelAudit" command="CancelAudit"/>
      <IntVectorProperty name="AuditState" command="GetAuditState" information_only="1" number_of_elements="1"
                         default_values="0"/>
      <StringVectorProperty name="AuditMessage" command="GetAuditMessage" information_only="1"
                            number_of_elements="1"/>
      <DoubleVectorProperty name="ElapsedSeconds" command="GetElapsedSeconds" information_only="1"
                            number_of_elements="1" default_values="0"/>
      <StringVectorProperty name="ResultJSON" command="GetResultJSON" information_only="1" number_of_elements="1"/>
      <StringVectorProperty name="OutputFolder" command="GetOutputFolder" information_only="1"
                            number_of_elements="1"/>
      <StringVectorProperty name="LastError" command="GetLastError" information_only="1" number_of_elements="1"/>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
