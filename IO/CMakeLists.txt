# Readers for the volumes ParaView 5.11 cannot open by itself (SLC, raw
# volumes with a Voreen/Inviwo descriptor or an Open SciVis file name), each
# checking the file against its header first (Base/IO).
vtk_module_add_module(PrecisionDVR::IO
  CLASSES
    vtkRawVolumeReader
    vtkSLCVolumeReader)
vtk_module_link(PrecisionDVR::IO PRIVATE PrecisionDVR::BaseIO)
