vtk_module_add_module(PrecisionDVR::Filters
  CLASSES
    vtkAnalyticVolumeSource
    vtkFixedPointQuantizer
    vtkImageFidelity
    vtkMarschnerLobbSource
    vtkSheppLoganSource
    vtkVolumeFileCheck
  HEADERS
    vtkWholeVolumeRequest.h)
vtk_module_link(PrecisionDVR::Filters PRIVATE PrecisionDVR::BaseText PrecisionDVR::BaseVolume PrecisionDVR::BaseStudy PrecisionDVR::BaseIO)
vtk_module_compile_options(PrecisionDVR::Filters PRIVATE ${PRECISIONDVR_NUMERIC_FLAGS})
