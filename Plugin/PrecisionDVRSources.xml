<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MarschnerLobb" class="vtkMarschnerLobbSource" label="Marschner-Lobb">
      <Documentation short_help="Marschner-Lobb test signal on [-1,1]^3.">
        The Marschner-Lobb test signal (the paper's 40^3, f_M = 6, alpha = 0.25).
      </Documentation>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1"
                         default_values="40">
        <IntRangeDomain name="range" min="2" max="2048"/>
        <Documentation>Lattice points per axis.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Frequency" command="SetFrequency" number_of_elements="1"
                            default_values="6">
        <Documentation>Modulation frequency f_M.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Alpha" command="SetAlpha" number_of_elements="1"
                            default_values="0.25">
        <Documentation>Modulation amplitude alpha.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="PrecisionDVR"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SheppLogan" class="vtkSheppLoganSource" label="Shepp-Logan">
      <Documentation short_help="3-D Shepp-Logan head phantom on [-1,1]^3.">
        The 3-D Shepp-Logan phantom (ten ellipsoids), 128^3 by default.
      </Documentation>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1"
                         default_values="128">
        <IntRangeDomain name="range" min="2" max="2048"/>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="PrecisionDVR"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="FixedPointQuantizer" class="vtkFixedPointQuantizer"
                 label="Fixed-Point Quantizer">
      <Documentation short_help="Quantize scalars to q-bit fixed point.">
        Maps the point scalars to 2^q levels over their range (the paper's input
        quantization q). q above the data's own resolution is an error.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
      </InputProperty>
      <IntVectorProperty name="Bits" command="SetBits" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="2" max="53"/>
        <Documentation>Quantization bits q.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="PrecisionDVR"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ImageFidelity" class="vtkImageFidelity" label="Image Fidelity">
      <Documentation short_help="SNR, RMSE and max error of a test image against a reference.">
        SNR_dB = 20 log10(||X|| / ||X - Y||) with X the reference (first input).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <Documentation>The reference image X.</Documentation>
      </InputProperty>
      <InputProperty name="Test" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <Documentation>The test image Y.</Documentation>
      </InputProperty>
      <IntVectorProperty name="IncludeAlpha" command="SetIncludeAlpha" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="PrecisionDVR"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
