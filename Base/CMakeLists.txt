add_library(PrecisionDVRBase
  AnalyticVolumes.cxx
  ColourMapJson.cxx
  ContentHash.cxx
  ErrorModel.cxx
  FastArithmetic.cxx
  FixedPointQuantizer.cxx
  ImageFidelity.cxx
  InstanceModel.cxx
  Json.cxx
  Landscape.cxx
  LandscapeFeatures.cxx
  MpfrArithmetic.cxx
  NumberFormat.cxx
  RayCastRenderer.cxx
  RayGeometry.cxx
  RayIntegrator.cxx
  RayIntegratorSimd.cxx
  RenderCache.cxx
  RootPow.cxx
  TransferFunction.cxx
  VolumeHeaders.cxx)
add_library(PrecisionDVR::Base ALIAS PrecisionDVRBase)
target_include_directories(PrecisionDVRBase PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/PrecisionDVR>")
target_compile_options(PrecisionDVRBase PRIVATE ${PRECISIONDVR_NUMERIC_FLAGS})
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
target_link_libraries(PrecisionDVRBase PUBLIC PkgConfig::MPFR PkgConfig::GMP Threads::Threads PRIVATE ZLIB::ZLIB)
set_target_properties(PrecisionDVRBase PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Exported with the VTK modules that link it.
install(TARGETS PrecisionDVRBase EXPORT PrecisionDVR
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
