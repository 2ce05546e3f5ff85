vtk_module_add_module(Downstream::Volumes
  CLASSES vtkMarschnerLobbVolume)
