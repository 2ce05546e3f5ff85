vtk_module_add_module(PrecisionDVR::Audit
  CLASSES vtkPrecisionAudit vtkPrecisionAuditJob vtkRealMapperImage
  SOURCES PrecisionAuditImage.cxx PrecisionIceT.cxx PrecisionRealRenderers.cxx
  PRIVATE_HEADERS PrecisionAuditImage.h PrecisionIceT.h PrecisionRealRenderers.h)
vtk_module_link(PrecisionDVR::Audit PRIVATE PrecisionDVR::BasePipeline PrecisionDVR::BaseIO PrecisionDVR::BaseText)
vtk_module_compile_options(PrecisionDVR::Audit PRIVATE ${PRECISIONDVR_NUMERIC_FLAGS})
vtk_module_definitions(PrecisionDVR::Audit PRIVATE "PRECISIONDVR_VERSION=\"${PROJECT_VERSION}\"")
