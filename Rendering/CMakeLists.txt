vtk_module_add_module(PrecisionDVR::Rendering
  CLASSES vtkPrecisionVolumeMapper)
vtk_module_link(PrecisionDVR::Rendering PRIVATE PrecisionDVR::BaseRender PrecisionDVR::BaseVolume)
vtk_module_compile_options(PrecisionDVR::Rendering PRIVATE ${PRECISIONDVR_NUMERIC_FLAGS})
