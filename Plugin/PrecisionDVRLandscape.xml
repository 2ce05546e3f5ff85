<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SNRLandscape" class="vtkSNRLandscape" label="SNR Error Landscape">
      <Documentation short_help="SNR over precision p and quantization q or sampling rate s (Kronander et al. 2010).">
        Renders the input volume over pipeline precision p and input quantization q
        (p-q), sampling rate s (p-s) or both (p-q-s), each against a reference at
        p = 100, and outputs the landscape (an image, one point per parameter pair,
        SNR_dB colour-mapped), the same rows as a table, and the paper's features
        (flat 0 dB region, slopes of II/V and III, ridges I/IV, VI) fitted by least
        squares with their residuals. With a cache directory every render is kept
        on disk: re-running or extending a range renders only new points. Under
        MPI the points are shared out over the ranks.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>The volume (its active point scalars).</Documentation>
      </InputProperty>
      <StringVectorProperty name="PlanSummary" command="GetPlanError" information_only="1"
                            number_of_elements="1" panel_visibility="default"
                            panel_widget="precision_dvr_landscape_plan">
        <Documentation>
          How many renders the settings shown plan, and about how long they take
          on this machine, before Apply.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SweepKind" command="SetSweepKind" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="p-q (fixed s)"/>
          <Entry value="1" text="p-s (fixed q)"/>
          <Entry value="2" text="p-q-s volume"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="ReferenceKind" command="SetReferenceKind" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="same s, p = reference (no truncation, Fig. 1b)"/>
          <Entry value="1" text="converged: s = reference too (truncated, Fig. 1a)"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="PrecisionRange" command="SetPrecisionRange" number_of_elements="2"
                         default_values="2 32">
        <Documentation>First and last pipeline precision p (bits, the leading one included).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PrecisionStep" command="SetPrecisionStep" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="64"/>
      </IntVectorProperty>
      <IntVectorProperty name="QuantizationRange" command="SetQuantizationRange" number_of_elements="2"
                         default_values="2 16">
        <Documentation>First and last input quantization q (capped at the data's own resolution).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SweepKind" value="1" inverse="1"/></Hints>
      </IntVectorProperty>
      <IntVectorProperty name="QuantizationStep" command="SetQuantizationStep" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="53"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SweepKind" value="1" inverse="1"/></Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="SamplesPerVoxelRange" command="SetSamplesPerVoxelRange" number_of_elements="2"
                            default_values="1 8">
        <Documentation>First and last sampling rate s (samples per voxel).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SweepKind" value="0" inverse="1"/></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SamplesPerVoxelStep" command="SetSamplesPerVoxelStep" number_of_elements="1" default_values="1">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SweepKind" value="0" inverse="1"/></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="FixedQuantization" command="SetFixedQuantization" number_of_elements="1" default_values="0">
        <Documentation>q of a p-s sweep (0: the data as it is).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SweepKind" value="1"/></Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="FixedSamplesPerVoxel" command="SetFixedSamplesPerVoxel" number_of_elements="1" default_values="2">
        <Documentation>s of a p-q sweep.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SweepKind" value="0"/></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="ReferencePrecision" command="SetReferencePrecision" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="2" max="4096"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="ReferenceSamplesPerVoxel" command="SetReferenceSamplesPerVoxel" number_of_elements="1"
                            default_values="100">
        <Documentation>s of the converged reference.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ReferenceKind" value="1"/></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="ImageSize" command="SetImageSize" number_of_elements="2" default_values="128 128">
        <IntRangeDomain name="range" min="1 1" max="16384 16384"/>
      </IntVectorProperty>
      <StringVectorProperty name="TransferFunctionJSON" command="SetTransferFunctionJSON" number_of_elements="1"
                            default_values="">
        <Documentation>
          The transfer function as ParaView colour-map JSON (Color Map Editor, Save to
          preset / Export). A new landscape made in the GUI starts with its input's
          colour map and opacity function here (a snapshot, saved with the state).
          Empty: the Opacity and Color nodes below.
        </Documentation>
        <Hints><Widget type="multi_line"/></Hints>
      </StringVectorProperty>
      <IntVectorProperty name="NormalizedTransferFunction" command="SetNormalizedTransferFunction"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Node positions on [0, 1], scaled to the data range.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="OpacityNodes" command="AddOpacityNode" clean_command="RemoveAllOpacityNodes"
                            repeat_command="1" number_of_elements_per_command="2" use_index="0"
                            number_of_elements="8" default_values="0 0 0.3 0 0.5 0.05 1 0">
        <Documentation>Opacity nodes (x, a) in data units (or normalized).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ColorNodes" command="AddColorNode" clean_command="RemoveAllColorNodes"
                            repeat_command="1" number_of_elements_per_command="4" use_index="0"
                            number_of_elements="8" default_values="0 1 1 1 1 1 1 1">
        <Documentation>Color nodes (x, r, g, b).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Grayscale" command="SetGrayscale" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Render the luminance of the colours, as the paper.</Documentation>
      </IntVectorProperty>
      <!-- The camera and the settings every render starts from, declared once
           (PrecisionDVRSettings.xml); each point sets p, q and s. -->
      <SubProxy command="SetCameraSettings">
        <Proxy name="CameraSettings" proxygroup="precisiondvr_settings" proxyname="CameraSettings"/>
        <ExposedProperties>
          <Property name="CameraDirection"/>
          <Property name="ViewAngle"/>
          <Property name="ParallelProjection"/>
          <Property name="ParallelScale"/>
          <Property name="UseExplicitCamera"/>
          <Property name="CameraPosition"/>
          <Property name="CameraFocalPoint"/>
          <Property name="CameraViewUp"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetSceneSettings">
        <Proxy name="SceneSettings" proxygroup="precisiondvr_settings" proxyname="SceneSettings"/>
        <ExposedProperties>
          <PropertyGroup label="Scene (as the view draws it)">
            <Property name="Shade"/>
            <Property name="Ambient"/>
            <Property name="Diffuse"/>
            <Property name="Specular"/>
            <Property name="SpecularPower"/>
            <Property name="Lighting"/>
            <Property name="SceneLights"/>
            <Property name="BlendMode"/>
            <Property name="IsosurfaceValues"/>
            <Property name="InterpolationType"/>
            <Property name="Cropping"/>
            <Property name="CroppingRegionPlanes"/>
            <Property name="CroppingRegionFlags"/>
            <Property name="ClippingPlanes"/>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetRenderSettings">
        <Proxy name="RenderSettings" proxygroup="precisiondvr_settings" proxyname="LandscapeRenderSettings"/>
        <ExposedProperties>
          <Property name="RendererProfile"/>
          <Property name="RendererProfileSettings"/>
          <Property name="ExponentMin"/>
          <Property name="ExponentMax"/>
          <Property name="Subnormals"/>
          <Property name="VoxelOpacityUnitDistance"/>
        </ExposedProperties>
      </SubProxy>
      <IntVectorProperty name="Backend" command="SetBackend" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="MPFR"/>
          <Entry value="2" text="Fast (exact)"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
      </IntVectorProperty>
      <IntVectorProperty name="UseDefaultCache" command="SetUseDefaultCache" number_of_elements="1"
                         default_values="1" label="Cache Renders">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep every render on disk, so that re-applying, extending a range,
          reloading a state or going on after an abort renders only new points:
          in Cache Directory, or when that is empty in the CLI's folder
          ($XDG_CACHE_HOME/precisiondvr/renders, else ~/.cache/precisiondvr/renders).
          Off with an empty Cache Directory: nothing is read or written.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="CacheDirectory" command="SetCacheDirectory" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>Keep every render here (empty: the CLI's folder when Cache Renders is on).</Documentation>
        <Hints><UseDirectoryName/><AcceptAnyFile/></Hints>
      </StringVectorProperty>
      <IntVectorProperty name="DistributeOverRanks" command="SetDistributeOverRanks" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <IntVectorProperty name="RunToken" command="SetRunToken" number_of_elements="1" default_values="0"
                         panel_visibility="never">
        <Documentation>
          Changed by the GUI after an aborted run, so that Apply goes on (from
          the cache) although no setting changed.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="LastError" command="GetLastError" information_only="1"
                            number_of_elements="1" panel_visibility="never">
        <Documentation>Empty after a complete run; what stopped it otherwise.</Documentation>
      </StringVectorProperty>
      <OutputPort name="Landscape" index="0"/>
      <OutputPort name="Table" index="1"/>
      <OutputPort name="Features" index="2"/>
      <OutputPort name="SNR against p" index="3"/>
      <OutputPort name="Contours" index="4"/>
      <Hints>
        <ShowInMenu category="PrecisionDVR"/>
        <!-- The heat map (port 0, with the contours of port 4 over it) in
             the render view, the curves in a line chart; the GUI's
             pqSNRLandscapeBehavior labels them as the CLI's figures. The
             two tables open from the pipeline browser's eye (four views at
             once left each too small to read). -->
        <RepresentationType view="RenderView" type="Slice" port="0"/>
        <View type="None" port="1"/>
        <View type="None" port="2"/>
        <View type="XYChartView" port="3"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="PrecisionReferenceComparison" class="vtkPrecisionReferenceComparison"
                 label="Precision Reference Comparison">
      <Documentation short_help="One view at the precision under test against the reference (p = 100): measured and predicted SNR, and the difference image.">
        Renders the input volume as the Precision Volume representation does (the
        same numeric properties, transfer function and camera) and again at the
        reference precision (p = 100 in MPFR, the data as it is, the same s or a
        converged s), and outputs the difference image (Rendered, Reference,
        Difference, Error, Log10Error) with the measured SNR beside the error
        model's prediction. The Precision Advisor's Compare button makes one for
        the active view; change Format or Precision here to try another format
        (the reference is kept, so only one image is rendered).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>The volume.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" label="Scalars">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array rendered.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastSummary" command="GetLastSummary" information_only="1"
                            number_of_elements="1" panel_visibility="never">
        <Documentation>Measured and predicted SNR of the last run, as text.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastError" command="GetLastError" information_only="1"
                            number_of_elements="1" panel_visibility="never">
        <Documentation>Empty after a complete run; what stopped it otherwise.</Documentation>
      </StringVectorProperty>
      <!-- The render under test: the Precision Volume's settings (the advisor
           dock copies its settings subproxy into this one), declared once. -->
      <SubProxy command="SetRenderSettings">
        <Proxy name="RenderSettings" proxygroup="precisiondvr_settings" proxyname="RenderSettings"/>
        <ExposedProperties>
          <Property name="RendererProfile"/>
          <Property name="RendererProfileSettings"/>
          <Property name="Format"/>
          <Property name="Precision"/>
          <Property name="EffectivePrecisions"/>
          <Property name="LowestPrecision"/>
          <Property name="Quantization"/>
          <Property name="SamplesPerVoxel"/>
          <Property name="VoxelOpacityUnitDistance"/>
          <Property name="PositionPrecision"/>
          <Property name="InterpolationPrecision"/>
          <Property name="ClassificationPrecision"/>
          <Property name="CorrectionPrecision"/>
          <Property name="CompositingPrecision"/>
          <Property name="ShadingPrecision"/>
          <Property name="ExponentMin"/>
          <Property name="ExponentMax"/>
          <Property name="Subnormals"/>
          <Property name="PositionFormat"/>
          <Property name="InterpolationFormat"/>
          <Property name="ClassificationFormat"/>
          <Property name="CorrectionFormat"/>
          <Property name="CompositingFormat"/>
          <Property name="ShadingFormat"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetCameraSettings">
        <Proxy name="CameraSettings" proxygroup="precisiondvr_settings" proxyname="CameraSettings"/>
        <ExposedProperties>
          <Property name="UseExplicitCamera"/>
          <Property name="CameraPosition"/>
          <Property name="CameraFocalPoint"/>
          <Property name="CameraViewUp"/>
          <Property name="ViewAngle"/>
          <Property name="ParallelProjection"/>
          <Property name="ParallelScale"/>
          <Property name="CameraDirection"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetSceneSettings">
        <Proxy name="SceneSettings" proxygroup="precisiondvr_settings" proxyname="SceneSettings"/>
        <ExposedProperties>
          <PropertyGroup label="Scene (as the view draws it)">
            <Property name="Shade"/>
            <Property name="Ambient"/>
            <Property name="Diffuse"/>
            <Property name="Specular"/>
            <Property name="SpecularPower"/>
            <Property name="Lighting"/>
            <Property name="SceneLights"/>
            <Property name="BlendMode"/>
            <Property name="IsosurfaceValues"/>
            <Property name="InterpolationType"/>
            <Property name="Cropping"/>
            <Property name="CroppingRegionPlanes"/>
            <Property name="CroppingRegionFlags"/>
            <Property name="ClippingPlanes"/>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
      <IntVectorProperty name="ReferencePrecision" command="SetReferencePrecision" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="2" max="4096"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="ReferenceSamplesPerVoxel" command="SetReferenceSamplesPerVoxel" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>s of the reference; 0: the same s (only the arithmetic differs). A larger s
          compares with a converged image and adds the sampling error.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ImageSize" command="SetImageSize" number_of_elements="2" default_values="256 256">
        <IntRangeDomain name="range" min="1 1" max="16384 16384"/>
        <Documentation>Pixels of both renders (the Compare button: the view's aspect, at most 400 a side).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="TransferFunctionJSON" command="SetTransferFunctionJSON" number_of_elements="1"
                            default_values="">
        <Documentation>ParaView colour-map JSON in data units (a new comparison takes its input's colour map and opacity).</Documentation>
        <Hints><Widget type="multi_line"/></Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="ScalarOpacityUnitDistance" command="SetScalarOpacityUnitDistance"
                            number_of_elements="1" default_values="1">
        <Documentation>The representation's: the distance the opacity refers to when VoxelOpacityUnitDistance is off.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Grayscale" command="SetGrayscale" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Render the colours' luminance (as the paper and the advisor's fit) instead of what the view shows.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StageAttribution" command="SetStageAttribution" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Where the error comes from: renders each stage under test that computes in
          fewer than 53 bits once more with that stage alone in fp64 and reports its gain in SNR
          (the summary's last sentence, the table's AloneInFp64Gain_dB columns). Up to six more
          renders at the cost of the one under test.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ModelJSON" command="SetModelJSON" number_of_elements="1" default_values=""
                            panel_visibility="advanced">
        <Documentation>The error model that predicts (the advisor's, as JSON); empty: the paper's mean model.</Documentation>
        <Hints><Widget type="multi_line"/></Hints>
      </StringVectorProperty>
      <IntVectorProperty name="Backend" command="SetBackend" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="MPFR"/>
          <Entry value="2" text="Fast (exact)"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
      </IntVectorProperty>
      <OutputPort name="Difference" index="0"/>
      <OutputPort name="Summary" index="1"/>
      <Hints>
        <ShowInMenu category="PrecisionDVR"/>
        <RepresentationType view="RenderView" type="Slice" port="0"/>
        <View type="SpreadSheetView" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <!-- Not in any menu: the advisor dock's Fit on a remote server. -->
  <ProxyGroup name="precision_dvr_helpers">
    <SourceProxy name="RemoteFit" class="vtkPrecisionRemoteFit">
      <Documentation>The Precision Advisor's Fit where the data is (vtkPrecisionRemoteFit).</Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="TransferFunctionJSON" command="SetTransferFunctionJSON" number_of_elements="1"
                            default_values=""/>
      <IntVectorProperty name="FitQuantization" command="SetFitQuantization" number_of_elements="1" default_values="0"/>
      <IntVectorProperty name="ParallelProjection" command="SetParallelProjection" number_of_elements="1"
                         default_values="0"/>
      <IntVectorProperty name="ImageSize" command="SetImageSize" number_of_elements="1" default_values="32"/>
      <StringVectorProperty name="ModelForm" command="SetModelForm" number_of_elements="1" default_values="octave"/>
      <SubProxy command="SetSceneSettings">
        <Proxy name="SceneSettings" proxygroup="precisiondvr_settings" proxyname="SceneSettings"/>
        <ExposedProperties>
          <Property name="Shade"/>
          <Property name="Ambient"/>
          <Property name="Diffuse"/>
          <Property name="Specular"/>
          <Property name="SpecularPower"/>
          <Property name="Lighting"/>
          <Property name="SceneLights"/>
          <Property name="BlendMode"/>
          <Property name="IsosurfaceValues"/>
          <Property name="InterpolationType"/>
          <Property name="Cropping"/>
          <Property name="CroppingRegionPlanes"/>
          <Property name="CroppingRegionFlags"/>
          <Property name="ClippingPlanes"/>
        </ExposedProperties>
      </SubProxy>
      <StringVectorProperty name="CacheDirectory" command="SetCacheDirectory" number_of_elements="1"
                            default_values=""/>
      <Property name="StartFit" command="StartFit"/>
      <Property name="CancelFit" command="CancelFit"/>
      <IntVectorProperty name="FitState" command="GetFitState" information_only="1" number_of_elements="1"
                         default_values="0"/>
      <IntVectorProperty name="FitPointsDone" command="GetFitPointsDone" information_only="1"
                         number_of_elements="1" default_values="0"/>
      <IntVectorProperty name="ImagesUsed" command="GetImagesUsed" information_only="1" number_of_elements="1"
                         default_values="0"/>
      <DoubleVectorProperty name="FitSeconds" command="GetFitSeconds" information_only="1"
                            number_of_elements="1" default_values="0"/>
      <StringVectorProperty name="ModelJSON" command="GetModelJSON" information_only="1" number_of_elements="1"/>
      <StringVectorProperty name="FitImagesText" command="GetFitImagesText" information_only="1"
                            number_of_elements="1"/>
      <StringVectorProperty name="LastError" command="GetLastError" information_only="1" number_of_elements="1"/>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
