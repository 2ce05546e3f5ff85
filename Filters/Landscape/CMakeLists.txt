vtk_module_add_module(PrecisionDVR::Landscape
  CLASSES
    vtkPrecisionErrorModel
    vtkSNRLandscape)
vtk_module_link(PrecisionDVR::Landscape PRIVATE PrecisionDVR::Base)
vtk_module_compile_options(PrecisionDVR::Landscape PRIVATE ${PRECISIONDVR_NUMERIC_FLAGS})
