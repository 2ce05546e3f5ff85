vtk_module_add_module(PrecisionDVR::Rendering
  CLASSES vtkPipelineProfileRenderer vtkPrecisionCameraSettings vtkPrecisionRenderSettings vtkPrecisionTransferFunction vtkPrecisionVolumeMapper
  SOURCES PrecisionBackgroundCaster.cxx PrecisionCast.cxx PrecisionDisplayCache.cxx PrecisionFixedPointGlue.cxx
    PrecisionFramePlanner.cxx PrecisionFunctionConversion.cxx PrecisionImageDisplay.cxx PrecisionProfileCast.cxx
    PrecisionSceneSupport.cxx vtkPrecisionVolumeMapperFrames.cxx
  PRIVATE_HEADERS PrecisionBackgroundCaster.h PrecisionCast.h PrecisionDisplayCache.h PrecisionFixedPointGlue.h
    PrecisionFramePlanner.h PrecisionFunctionConversion.h PrecisionImageDisplay.h PrecisionProfileCast.h
    PrecisionSceneSupport.h vtkPrecisionVolumeMapperInternals.h)
vtk_module_link(PrecisionDVR::Rendering PUBLIC PrecisionDVR::BaseSettings PRIVATE PrecisionDVR::BasePipeline PrecisionDVR::BaseRender PrecisionDVR::BaseVolume PrecisionDVR::BaseIO)
vtk_module_compile_options(PrecisionDVR::Rendering PRIVATE ${PRECISIONDVR_NUMERIC_FLAGS})
