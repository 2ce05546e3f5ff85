<ServerManagerConfiguration>
  <!-- The render settings, declared once for every proxy that renders
       (Base/Settings/RenderSettings.h is the table; Testing/Python/
       test_settings_table.py checks these properties and their enumerations
       against it): the Precision Volume representation, the Precision
       Reference Comparison and the SNR Error Landscape each hold one as a
       subproxy and expose its properties under these names. -->
  <ProxyGroup name="precisiondvr_settings">
    <Proxy name="RenderSettings" class="vtkPrecisionRenderSettings"
           processes="client|renderserver|dataserver">
      <Documentation>Every setting that changes a pixel of a precision render.</Documentation>
      <IntVectorProperty name="RendererProfile" command="SetRendererProfileIndex" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="idealized (the formats below)"/>
          <Entry value="1" text="vtk-gpu"/>
          <Entry value="2" text="vtk-fixed-point"/>
        </EnumerationDomain>
        <Documentation>Render as a real renderer's pipeline does (docs/audit.md): vtk-gpu is VTK's
          GPU ray caster on Mesa llvmpipe (8-bit textures filtered in 8 bits, 1024-entry float
          tables, an fp32 ray loop, an RGBA8 framebuffer), vtk-fixed-point VTK's CPU fixed-point
          ray caster. The idealized pipeline rounds every stage to the formats below; a profile
          ignores them and q, and takes SamplesPerVoxel as its sample distance.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="RendererProfileSettings" command="SetRendererProfileSettings"
                            number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Per-stage overrides of the renderer profile, key=value,...: storage, filter,
          table, arithmetic, output (for example table=4096 or arithmetic=fp16;
          docs/audit.md).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Format" command="SetFormatIndex" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="custom"/>
          <Entry value="1" text="fp64"/>
          <Entry value="2" text="fp32"/>
          <Entry value="3" text="tf32"/>
          <Entry value="4" text="fp16"/>
          <Entry value="5" text="bf16"/>
          <Entry value="6" text="fp8-e4m3"/>
          <Entry value="7" text="fp8-e5m2"/>
          <Entry value="8" text="fp16-fp32-addressing"/>
          <Entry value="9" text="bf16-fp32-addressing"/>
        </EnumerationDomain>
        <Documentation>A named hardware format for every stage (real exponent range and
          subnormals), or a pipeline preset: fp16-fp32-addressing (bf16-...) computes in fp16
          (bf16) but keeps the sample positions in fp32, as GPU renderers address their textures;
          custom uses Precision, ExponentMin/Max and Subnormals.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Precision" command="SetPrecision" number_of_elements="1"
                         default_values="24">
        <IntRangeDomain name="range" min="2" max="256"/>
        <Documentation>Pipeline precision p in bits (11 = half, 24 = single, 53 = double).
          Used when Format is custom.</Documentation>
        <!-- Hidden while a named Format replaces it: a greyed field would show a
             value that is not used (EffectivePrecisions shows what is). -->
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Format" value="0"/>
        </Hints>
      </IntVectorProperty>
      <StringVectorProperty name="EffectivePrecisions" command="GetEffectivePrecisions"
                            information_only="1" number_of_elements="1"
                            panel_visibility="default"
                            panel_widget="precision_dvr_effective_precisions">
        <Documentation>The precision p each stage computes in for the current Format,
          Precision and per-stage settings, with the named format in parentheses.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="LowestPrecision" command="GetLowestPrecision" information_only="1"
                         number_of_elements="1" default_values="0" panel_visibility="never">
        <Documentation>The lowest stage precision (the advisor's operating point).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Quantization" command="SetQuantization" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" max="53"/>
        <Documentation>Input quantization q in bits; 0 keeps the data as it is.</Documentation>
      </IntVectorProperty>
      <!-- 0 by default: a still frame samples where the stock Volume samples it,
           so that switching from it changes only the arithmetic; the CLI and the
           landscape filter keep the table's s = 2 (the paper's). -->
      <DoubleVectorProperty name="SamplesPerVoxel" command="SetSamplesPerVoxel"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Sampling rate s in samples per voxel (of the smallest spacing). 0: a
          still frame samples where ParaView's stock Volume samples it, at VTK's
          SpacingAdjustedSampleDistance (half the mean spacing; less below 100 cells a side),
          rounded to a float as VTK's GPU mapper rounds it (2 samples per voxel on an
          isotropic volume of 100 cells a side or more).</Documentation>
      </DoubleVectorProperty>
      <!-- Off by default so that the same properties give the stock Volume's
           image; the CLI and the landscape filter keep the mapper's default (on). -->
      <IntVectorProperty name="VoxelOpacityUnitDistance" command="SetVoxelOpacityUnitDistance"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Which distance the opacity function refers to. Off (ParaView's
          convention, the stock Volume's): the representation's Scalar Opacity Unit
          Distance, so the image matches the stock Volume for the same properties. On (the paper's, and the
          command line's and the SNR Error Landscape's default): one voxel, so the
          correction exponent is exactly 1/s.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PositionPrecision" command="SetPositionPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Override for the position stage (sample positions; 0: use
          Precision). Hidden while PositionFormat names a format.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="PositionFormat" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="InterpolationPrecision" command="SetInterpolationPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Override for the interpolation stage (0: use Precision).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="InterpolationFormat" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="ClassificationPrecision" command="SetClassificationPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Override for the classification stage (0: use Precision).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="ClassificationFormat" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="CorrectionPrecision" command="SetCorrectionPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Override for the correction stage (0: use Precision).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="CorrectionFormat" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="CompositingPrecision" command="SetCompositingPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Override for the compositing stage (0: use Precision).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="CompositingFormat" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="ShadingPrecision" command="SetShadingPrecision"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Override for the shading stage: the gradients and lighting of a scene with
          Shade on (0: use Precision).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="ShadingFormat" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="ExponentMin" command="SetExponentMin" number_of_elements="1"
                         default_values="-1000" panel_visibility="advanced">
        <Documentation>Smallest exponent (MPFR convention); used when Format is custom.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Format" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="ExponentMax" command="SetExponentMax" number_of_elements="1"
                         default_values="1000" panel_visibility="advanced">
        <Documentation>Largest exponent (MPFR convention); used when Format is custom.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Format" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="Subnormals" command="SetSubnormals" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Gradual underflow; used when Format is custom.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Format" value="0"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="PositionFormat" command="SetPositionFormatIndex" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="none"/>
          <Entry value="1" text="fp64"/>
          <Entry value="2" text="fp32"/>
          <Entry value="3" text="tf32"/>
          <Entry value="4" text="fp16"/>
          <Entry value="5" text="bf16"/>
          <Entry value="6" text="fp8-e4m3"/>
          <Entry value="7" text="fp8-e5m2"/>
        </EnumerationDomain>
        <Documentation>Named format of the position stage (overrides its precision).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InterpolationFormat" command="SetInterpolationFormatIndex" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="none"/>
          <Entry value="1" text="fp64"/>
          <Entry value="2" text="fp32"/>
          <Entry value="3" text="tf32"/>
          <Entry value="4" text="fp16"/>
          <Entry value="5" text="bf16"/>
          <Entry value="6" text="fp8-e4m3"/>
          <Entry value="7" text="fp8-e5m2"/>
        </EnumerationDomain>
        <Documentation>Named format of the interpolation stage (overrides its precision).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ClassificationFormat" command="SetClassificationFormatIndex" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="none"/>
          <Entry value="1" text="fp64"/>
          <Entry value="2" text="fp32"/>
          <Entry value="3" text="tf32"/>
          <Entry value="4" text="fp16"/>
          <Entry value="5" text="bf16"/>
          <Entry value="6" text="fp8-e4m3"/>
          <Entry value="7" text="fp8-e5m2"/>
        </EnumerationDomain>
        <Documentation>Named format of the classification stage (overrides its precision).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CorrectionFormat" command="SetCorrectionFormatIndex" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="none"/>
          <Entry value="1" text="fp64"/>
          <Entry value="2" text="fp32"/>
          <Entry value="3" text="tf32"/>
          <Entry value="4" text="fp16"/>
          <Entry value="5" text="bf16"/>
          <Entry value="6" text="fp8-e4m3"/>
          <Entry value="7" text="fp8-e5m2"/>
        </EnumerationDomain>
        <Documentation>Named format of the correction stage (overrides its precision).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CompositingFormat" command="SetCompositingFormatIndex" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="none"/>
          <Entry value="1" text="fp64"/>
          <Entry value="2" text="fp32"/>
          <Entry value="3" text="tf32"/>
          <Entry value="4" text="fp16"/>
          <Entry value="5" text="bf16"/>
          <Entry value="6" text="fp8-e4m3"/>
          <Entry value="7" text="fp8-e5m2"/>
        </EnumerationDomain>
        <Documentation>Named format of the compositing stage (overrides its precision).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShadingFormat" command="SetShadingFormatIndex" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="none"/>
          <Entry value="1" text="fp64"/>
          <Entry value="2" text="fp32"/>
          <Entry value="3" text="tf32"/>
          <Entry value="4" text="fp16"/>
          <Entry value="5" text="bf16"/>
          <Entry value="6" text="fp8-e4m3"/>
          <Entry value="7" text="fp8-e5m2"/>
        </EnumerationDomain>
        <Documentation>Named format of the shading stage (overrides its precision).</Documentation>
      </IntVectorProperty>
    </Proxy>

    <!-- The landscape's renders keep the paper's convention (one voxel), as
         the command line does. -->
    <Proxy name="LandscapeRenderSettings" base_proxygroup="precisiondvr_settings"
           base_proxyname="RenderSettings" class="vtkPrecisionRenderSettings"
           processes="client|renderserver|dataserver">
      <IntVectorProperty name="VoxelOpacityUnitDistance" command="SetVoxelOpacityUnitDistance"
                         number_of_elements="1" default_values="1" override="1">
        <BooleanDomain name="bool"/>
        <Documentation>On (the paper's and the command line's convention): the opacity
          function refers to one voxel, so the correction exponent is exactly 1/s. Off:
          to the input's Scalar Opacity Unit Distance as ParaView's Volume uses it.</Documentation>
      </IntVectorProperty>
    </Proxy>

    <!-- How the comparison and the landscape place their own camera
         (Base/Settings/CameraSettings.h). -->
    <Proxy name="CameraSettings" class="vtkPrecisionCameraSettings"
           processes="client|renderserver|dataserver">
      <Documentation>The camera of a render that has no view of its own.</Documentation>
      <DoubleVectorProperty name="CameraDirection" command="SetCameraDirection" number_of_elements="3"
                            default_values="1 1 2">
        <Documentation>View direction onto the volume's centre, from the distance at which its
          bounding sphere fills the view angle (unless UseExplicitCamera).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ViewAngle" command="SetViewAngle" number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="1" max="179"/>
        <Documentation>Vertical view angle in degrees.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ParallelProjection" command="SetParallelProjection" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Orthographic projection.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ParallelScale" command="SetParallelScale" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <Documentation>Half the view height in world units with parallel projection; 0: the
          bounding sphere's radius.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseExplicitCamera" command="SetUseExplicitCamera" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Use CameraPosition, CameraFocalPoint and CameraViewUp as given (a view's
          camera) instead of CameraDirection.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraPosition" command="SetCameraPosition" number_of_elements="3"
                            default_values="0 0 1" panel_visibility="advanced"/>
      <DoubleVectorProperty name="CameraFocalPoint" command="SetCameraFocalPoint" number_of_elements="3"
                            default_values="0 0 0" panel_visibility="advanced"/>
      <DoubleVectorProperty name="CameraViewUp" command="SetCameraViewUp" number_of_elements="3"
                            default_values="0 1 0" panel_visibility="advanced"/>
    </Proxy>
    <!-- The scene beyond the transfer function and the camera of a render
         that has no view of its own (vtkPrecisionSceneSettings): the
         landscape, the comparison and the remote fit render it as the view
         draws it. Default: the plain unlit composite trilinear scene. -->
    <Proxy name="SceneSettings" class="vtkPrecisionSceneSettings"
           processes="client|renderserver|dataserver">
      <Documentation>Lighting, blend mode, interpolation and region of a render that has no view of its own.</Documentation>
      <IntVectorProperty name="Shade" command="SetShade" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Light the volume: gradients and the lights (docs/numerics.md 3.11).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Ambient" command="SetAmbient" number_of_elements="1" default_values="0.1"/>
      <DoubleVectorProperty name="Diffuse" command="SetDiffuse" number_of_elements="1" default_values="0.7"/>
      <DoubleVectorProperty name="Specular" command="SetSpecular" number_of_elements="1" default_values="0.2"/>
      <DoubleVectorProperty name="SpecularPower" command="SetSpecularPower" number_of_elements="1"
                            default_values="10"/>
      <IntVectorProperty name="Lighting" command="SetLighting" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Headlight"/>
          <Entry value="1" text="Light Kit"/>
          <Entry value="2" text="Explicit Lights"/>
        </EnumerationDomain>
        <Documentation>The lights of a shaded volume: the headlight a renderer makes without lights,
          VTK's light kit (ParaView's default lights) placed for the camera, or SceneLights.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SceneLights" command="AddLight" clean_command="RemoveAllLights"
                            repeat_command="1" number_of_elements_per_command="18" use_index="0"
                            number_of_elements="0" panel_visibility="advanced">
        <Documentation>Explicit lights, 18 numbers each: type (1 headlight, 2 camera light, 3 scene
          light), position, focal point (a camera light's in the camera's frame), ambient, diffuse and
          specular colour, intensity, positional (refused by the render).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BlendMode" command="SetBlendMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Composite"/>
          <Entry value="1" text="Maximum Intensity"/>
          <Entry value="2" text="Minimum Intensity"/>
          <Entry value="3" text="Average Intensity"/>
          <Entry value="4" text="Additive"/>
          <Entry value="5" text="Isosurface"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <DoubleVectorProperty name="IsosurfaceValues" command="AddIsoValue" clean_command="RemoveAllIsoValues"
                            repeat_command="1" number_of_elements_per_command="1" use_index="0"
                            number_of_elements="0">
        <Documentation>The iso-values of an Isosurface blend, in data units.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="InterpolationType" command="SetInterpolationType" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest"/>
          <Entry value="1" text="Linear"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="Cropping" command="SetCropping" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="CroppingRegionPlanes" command="SetCroppingRegionPlanes" number_of_elements="6"
                            default_values="0 1 0 1 0 1">
        <Documentation>x0, x1, y0, y1, z0, z1 in the volume's data coordinates.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CroppingRegionFlags" command="SetCroppingRegionFlags" number_of_elements="1"
                         default_values="8192">
        <Documentation>VTK's 27 region flags (8192 = 0x2000: the sub-volume).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ClippingPlanes" command="AddClippingPlane" clean_command="RemoveAllClippingPlanes"
                            repeat_command="1" number_of_elements_per_command="6" use_index="0"
                            number_of_elements="0">
        <Documentation>Clipping planes ox, oy, oz, nx, ny, nz in world coordinates (the side the normal
          points to is kept).</Documentation>
      </DoubleVectorProperty>
    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>
