# The filters against known values (no display, no baseline images).
vtk_add_test_cxx(PrecisionDVRFiltersCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestFixedPointQuantizer.cxx
  TestImageFidelity.cxx)
vtk_test_cxx_executable(PrecisionDVRFiltersCxxTests tests)
# The project's one check harness (Testing/Cxx/TestHarness.h).
target_include_directories(PrecisionDVRFiltersCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cxx")

set_property(TEST PrecisionDVR::FiltersCxx-TestFixedPointQuantizer PrecisionDVR::FiltersCxx-TestImageFidelity
  APPEND PROPERTY LABELS "vtk" "quick")
