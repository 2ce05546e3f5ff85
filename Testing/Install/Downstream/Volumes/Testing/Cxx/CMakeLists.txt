# The regression image of the project's volume: baseline
# Volumes/Testing/Data/Baseline/TestMarschnerLobbVolume.png (VTK's default
# place). Install.relocated puts PrecisionDVR's own mapper baseline
# (Testing/Data/Baseline/TestPrecisionVolumeMapper.png, the same scene) there.
# DISABLE_FLOATING_POINT_EXCEPTIONS: builds without NDEBUG would trap the
# floating-point exception Mesa's llvmpipe raises while creating the window.
vtk_add_test_cxx(DownstreamVolumesCxxTests tests NO_DATA
  TestMarschnerLobbVolume.cxx)
vtk_test_cxx_executable(DownstreamVolumesCxxTests tests RENDERING_FACTORY
  DISABLE_FLOATING_POINT_EXCEPTIONS)
