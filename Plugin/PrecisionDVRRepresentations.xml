<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- Inherits every property of ParaView's image volume representation
         (colour array, lookup table, opacity function, unit distance, ...);
         adds the numeric parameters of vtkPrecisionVolumeMapper. -->
    <RepresentationProxy name="PrecisionVolumeRepresentation"
                         class="vtkPrecisionVolumeRepresentation"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation"
                         processes="client|renderserver|dataserver">
      <Documentation>Volume rendering with every operation rounded to precision p (MPFR).</Documentation>
      <IntVectorProperty name="Precision" command="SetPrecision" number_of_elements="1"
                         default_values="24">
        <IntRangeDomain name="range" min="2" max="256"/>
        <Documentation>Pipeline precision p in bits (11 = half, 24 = single, 53 = double).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Quantization" command="SetQuantization" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" max="53"/>
        <Documentation>Input quantization q in bits; 0 keeps the data as it is.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SamplesPerVoxel" command="SetSamplesPerVoxel"
                            number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0.1" max="100"/>
        <Documentation>Sampling rate s in samples per voxel.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PositionPrecision" command="SetPositionPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Override for sample positions (0: use Precision).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InterpolationPrecision" command="SetInterpolationPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
      </IntVectorProperty>
      <IntVectorProperty name="ClassificationPrecision" command="SetClassificationPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
      </IntVectorProperty>
      <IntVectorProperty name="CorrectionPrecision" command="SetCorrectionPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
      </IntVectorProperty>
      <IntVectorProperty name="CompositingPrecision" command="SetCompositingPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
      </IntVectorProperty>
      <IntVectorProperty name="ExponentMin" command="SetExponentMin" number_of_elements="1"
                         default_values="-1000" panel_visibility="advanced">
        <Documentation>Smallest exponent (MPFR convention).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExponentMax" command="SetExponentMax" number_of_elements="1"
                         default_values="1000" panel_visibility="advanced">
        <Documentation>Largest exponent (MPFR convention).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Subnormals" command="SetSubnormals" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <IntVectorProperty name="VoxelOpacityUnitDistance" command="SetVoxelOpacityUnitDistance"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Opacity reference distance d_r of one voxel (the paper's); off uses
          ScalarOpacityUnitDistance.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ImageSampleDistance" command="SetImageSampleDistance"
                         number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>Pixels per ray in each direction (higher is faster, coarser).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="PrecisionVolumeRepresentation" text="Precision Volume"/>
      <SubProxy>
        <Proxy name="PrecisionVolumeRepresentation" proxygroup="representations"
               proxyname="PrecisionVolumeRepresentation"/>
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Precision Volume">
            <Property name="Precision"/>
            <Property name="Quantization"/>
            <Property name="SamplesPerVoxel"/>
            <Property name="ImageSampleDistance"/>
            <Property name="PositionPrecision"/>
            <Property name="InterpolationPrecision"/>
            <Property name="ClassificationPrecision"/>
            <Property name="CorrectionPrecision"/>
            <Property name="CompositingPrecision"/>
            <Property name="ExponentMin"/>
            <Property name="ExponentMax"/>
            <Property name="Subnormals"/>
            <Property name="VoxelOpacityUnitDistance"/>
            <Property name="NumberOfThreads"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Precision Volume"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
