precisiondvr_base_room(Pipeline
  SOURCES PipelineProfile.cxx GpuRayCaster.cxx GpuTexturing.cxx ImageOutput.cxx FixedPointRayCaster.cxx
    FixedPointRayCasterLoop.cxx FixedPointRayCasterStages.cxx FixedPointNormals.cxx
    EncodedGradientShading.cxx RayModes.cxx BoxRasterizer.cxx
  DEPENDS Text Arithmetic Render
  LIBRARIES Threads::Threads)
set(precisiondvr_base_rooms ${precisiondvr_base_rooms} PARENT_SCOPE)
