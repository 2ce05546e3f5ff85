vtk_module_add_module(PrecisionDVR::Representations
  CLASSES vtkPrecisionVolumeRepresentation)
vtk_module_link(PrecisionDVR::Representations PRIVATE PrecisionDVR::Base)
