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
      <StringVectorProperty name="RefusedSettings" command="GetRefusedSettings"
                            information_only="1" number_of_elements="1"
                            panel_visibility="default">
        <Documentation>The stock Volume's settings (Shade, Blend Mode, Isosurfaces, Slice,
          Interpolation Type, Scalar Opacity Unit Distance, Use Cropping, Use Separate Opacity
          Array, Use Transfer 2D, scattering), shown here with the ones the Precision Volume
          does not honour and why: while one is set nothing is drawn, and the render says so
          in Output Messages.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="StudyRefusedSettings" command="GetStudyRefusedSettings"
                            information_only="1" number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The settings the precision study (the advisor's Fit and Compare, the
          landscapes) refuses for this scene, one per line: those the Precision Volume refuses
          (the study renders Shade, the blend modes, Nearest and cropping as it draws them).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AuditRefusedSettings" command="GetAuditRefusedSettings"
                            information_only="1" number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The settings the audit refuses for this scene, one per line: those the
          Precision Volume refuses and those the audit's exact reference and renderer profiles do
          not render yet (Shade, every blend mode but Composite, Nearest interpolation, cropping,
          clipping).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="LastStillFrameSeconds" command="GetLastStillFrameSeconds" information_only="1"
                            number_of_elements="1" default_values="0" panel_visibility="never">
        <Documentation>Seconds of the last exact still frame (the advisor's frame times).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StillSamplesPerVoxel" command="GetStillSamplesPerVoxel" information_only="1"
                            number_of_elements="1" default_values="0" panel_visibility="never">
        <Documentation>Samples per voxel of a still frame of this input: Samples Per Voxel, or
          the stock Volume's distance in samples per voxel for Samples Per Voxel 0 (the
          advisor's s).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="BackgroundStillFrames" command="SetBackgroundStillFrames"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Cast slow still frames (predicted over 0.3 s, or of unknown cost) on a
          worker thread: a coarse preview is drawn at once, then the exact image replaces it;
          the view stays interactive and any change cancels the frame. The GUI turns this on
          for the representations it shows; scripts keep it off, so that Render() returns the
          exact image. Screenshots always wait for the exact image.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StillFrameState" command="GetStillFrameState" information_only="1"
                         number_of_elements="1" default_values="0" panel_visibility="never">
        <Documentation>0 nothing pending, 1 a still frame is being cast in the background,
          2 a finished level waits to be drawn (render the view).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StillFrameProgress" command="GetStillFrameProgress"
                            information_only="1" number_of_elements="1" default_values="1"
                            panel_visibility="never">
        <Documentation>The background still frame's progress, 0..1.</Documentation>
      </DoubleVectorProperty>
      <Property name="CancelStillFrame" command="CancelStillFrame" panel_visibility="never">
        <Documentation>Stop the background still frame; the image on screen stays.</Documentation>
      </Property>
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
      <IntVectorProperty name="ImageSampleDistance" command="SetImageSampleDistance"
                         number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Documentation>Pixels per ray in each direction of still frames (1: every pixel, the exact
          image; higher is faster and coarser).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutoAdjustSampleDistances" command="SetAutoAdjustSampleDistances"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Level of detail while interacting: while the camera moves, cast one ray per
          several pixels so that the frame keeps ParaView's interactive rate; when it stops, one
          still frame at ImageSampleDistance (the exact image). Screenshots are still frames.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumImageSampleDistance" command="SetMaximumImageSampleDistance"
                         number_of_elements="1" default_values="16" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Coarsest image sample distance of an interactive frame.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="InteractiveFrameRate" command="SetInteractiveFrameRate"
                            number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1000"/>
        <Documentation>Frames per second interactive frames aim at (or ParaView's interactive
          rate when higher; it asks 5). The frame's share is what remains after the rest of the
          view's frame, measured during the drag.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Backend" command="SetBackend" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="MPFR"/>
          <Entry value="2" text="Fast"/>
        </EnumerationDomain>
        <Documentation>Arithmetic back-end. Automatic uses the exact fast kernels where every
          stage has one (p up to 53), else MPFR; all give the same bits.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EmptySpaceSkipping" command="SetEmptySpaceSkipping"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Skip blocks that provably classify to opacity 0 (same bits).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Worker threads per process. 0: this MPI rank's share of the node's cores (every hardware thread divided by the ranks on this node, from OMPI_COMM_WORLD_LOCAL_SIZE, MPI_LOCALNRANKS or SLURM_NTASKS_PER_NODE; at least 1), so without MPI every core. The image does not depend on it.</Documentation>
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
            <Property name="RendererProfile"/>
            <Property name="RendererProfileSettings"/>
            <Property name="Format"/>
            <Property name="Precision"/>
            <Property name="EffectivePrecisions"/>
            <Property name="LowestPrecision"/>
            <Property name="LastStillFrameSeconds"/>
            <Property name="StillSamplesPerVoxel"/>
            <Property name="StudyRefusedSettings"/>
            <Property name="AuditRefusedSettings"/>
            <Property name="BackgroundStillFrames"/>
            <Property name="StillFrameState"/>
            <Property name="StillFrameProgress"/>
            <Property name="CancelStillFrame"/>
            <Property name="Quantization"/>
            <Property name="SamplesPerVoxel"/>
              <Property name="ImageSampleDistance"/>
            <Property name="AutoAdjustSampleDistances"/>
            <Property name="MaximumImageSampleDistance"/>
            <Property name="InteractiveFrameRate"/>
            <Property name="PositionPrecision"/>
            <Property name="InterpolationPrecision"/>
            <Property name="ClassificationPrecision"/>
            <Property name="CorrectionPrecision"/>
            <Property name="CompositingPrecision"/>
            <Property name="ShadingPrecision"/>
            <Property name="ExponentMin"/>
            <Property name="ExponentMax"/>
            <Property name="Subnormals"/>
            <Property name="VoxelOpacityUnitDistance"/>
            <Property name="PositionFormat"/>
            <Property name="InterpolationFormat"/>
            <Property name="ClassificationFormat"/>
            <Property name="CorrectionFormat"/>
            <Property name="CompositingFormat"/>
            <Property name="ShadingFormat"/>
            <Property name="Backend"/>
            <Property name="EmptySpaceSkipping"/>
            <Property name="NumberOfThreads"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Precision Volume"/>
            </Hints>
          </PropertyGroup>
          <!-- ParaView shows the stock Volume's own settings only for
               "Volume"; the Precision Volume shows them here, with what it
               does with each (pqStockVolumeSettingsWidget). -->
          <PropertyGroup label="Stock Volume Settings"
                         panel_widget="precision_dvr_stock_volume_settings">
            <Property name="RefusedSettings" function="RefusedSettings"/>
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
