# Regression images of vtkPrecisionVolumeMapper in a VTK render window.
# The baselines live with the project's others in Testing/Data/Baseline, not
# in VTK's default ../Data/Baseline, so -V is given here (NO_VALID turns the
# default off). The render window needs an X server: every test runs under
# with-x-server (CMakeLists.txt), put in front of the command through the
# variable vtk_add_test_cxx uses for its own launcher (mpiexec in VTK's MPI
# builds, unset here).
set(_vtk_test_cxx_pre_args "${PRECISIONDVR_WITH_X_SERVER}")
set(precisiondvr_baselines "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")

set(TestPrecisionVolumeMapper_ARGS -V "DATA{${precisiondvr_baselines}/TestPrecisionVolumeMapper.png}")
# The same scene at p = 5 and p = 7 must fail against the p = 6 baseline:
# these pass only when the image comparison itself reports the failure
# (not on a crash or a missing display).
set(TestPrecisionVolumeMapperP5_ARGS --precision 5 ${TestPrecisionVolumeMapper_ARGS})
set(TestPrecisionVolumeMapperP7_ARGS --precision 7 ${TestPrecisionVolumeMapper_ARGS})
vtk_add_test_cxx(PrecisionDVRRenderingCxxTests tests
  NO_DATA NO_VALID
  TestPrecisionVolumeMapper.cxx
  TestPrecisionVolumeMapperP5,TestPrecisionVolumeMapper.cxx
  TestPrecisionVolumeMapperP7,TestPrecisionVolumeMapper.cxx)
# One source, three tests: the driver lists it once. Builds without NDEBUG
# would trap floating-point exceptions, and Mesa's llvmpipe raises one
# while creating the window (SIGFPE in swrast_dri.so), before our code runs.
list(REMOVE_DUPLICATES tests)
vtk_test_cxx_executable(PrecisionDVRRenderingCxxTests tests RENDERING_FACTORY
  DISABLE_FLOATING_POINT_EXCEPTIONS)

set(precisiondvr_mapper_tests PrecisionDVR::RenderingCxx-TestPrecisionVolumeMapper
  PrecisionDVR::RenderingCxx-TestPrecisionVolumeMapperP5 PrecisionDVR::RenderingCxx-TestPrecisionVolumeMapperP7)
set_property(TEST ${precisiondvr_mapper_tests} APPEND PROPERTY LABELS "vtk" "render")
precisiondvr_needs_x_display(${precisiondvr_mapper_tests})
set_property(TEST PrecisionDVR::RenderingCxx-TestPrecisionVolumeMapper APPEND PROPERTY LABELS "quick")
set_tests_properties(PrecisionDVR::RenderingCxx-TestPrecisionVolumeMapperP5
  PrecisionDVR::RenderingCxx-TestPrecisionVolumeMapperP7 PROPERTIES
  FAIL_REGULAR_EXPRESSION "ImageNotFound"
  PASS_REGULAR_EXPRESSION "Failed Image Test")
