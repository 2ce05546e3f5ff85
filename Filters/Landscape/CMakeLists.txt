vtk_module_add_module(PrecisionDVR::Landscape
  CLASSES
    vtkPrecisionAdvice
    vtkPrecisionAdvisor
    vtkPrecisionErrorModel
    vtkPrecisionFrameCost
    vtkPrecisionReferenceComparison
    vtkPrecisionRemoteFit
    vtkPrecisionSceneDescriptors
    vtkSNRLandscape
  SOURCES
    vtkPrecisionReferenceComparisonRenders.cxx
    vtkSNRLandscapeCharts.cxx
    vtkSNRLandscapeOutputs.cxx
    vtkSNRLandscapePlan.cxx
  PRIVATE_HEADERS
    vtkPrecisionReferenceComparisonScene.h
    vtkSNRLandscapeOutputs.h
    vtkSNRLandscapePlan.h)
vtk_module_link(PrecisionDVR::Landscape PRIVATE PrecisionDVR::BaseStudy PrecisionDVR::BaseRender PrecisionDVR::BaseIO)
vtk_module_compile_options(PrecisionDVR::Landscape PRIVATE ${PRECISIONDVR_NUMERIC_FLAGS})
