vtk_module_add_module(PrecisionDVR::Rendering
  CLASSES vtkPrecisionTransferFunction vtkPrecisionVolumeMapper
  SOURCES PrecisionImageDisplay.cxx vtkPrecisionVolumeMapperFrames.cxx
  PRIVATE_HEADERS PrecisionImageDisplay.h vtkPrecisionVolumeMapperInternals.h)
vtk_module_link(PrecisionDVR::Rendering PRIVATE PrecisionDVR::BaseRender PrecisionDVR::BaseVolume PrecisionDVR::BaseIO)
vtk_module_compile_options(PrecisionDVR::Rendering PRIVATE ${PRECISIONDVR_NUMERIC_FLAGS})
