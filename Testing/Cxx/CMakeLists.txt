# Unit tests of the VTK-free numerics (no VTK, no display).
foreach (test IN ITEMS TestLocale TestContentHash TestMpfrRounding TestRootPow TestSimdPow TestFastArithmetic TestBackendsAgree TestVectorIntegrator TestVoxelTypes TestHardCases TestLandscape TestErrorModel TestInstanceModel TestOctaveModel TestVolumeHeaders TestRawVolume TestConvergenceAlongP TestImageFidelity TestQuantizer TestRayGeometry TestSlabConvergence TestGpuRayCaster TestFixedPointRayCaster TestFixedPointShading TestRenderSettings TestPlainDoubleReference)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE PrecisionDVR::Base ZLIB::ZLIB)
  target_compile_options(${test} PRIVATE ${PRECISIONDVR_NUMERIC_FLAGS})
  add_test(NAME Base.${test} COMMAND ${test})
  # All of them are quick too (seconds in all); the long runs below are not.
  set_tests_properties(Base.${test} PROPERTIES LABELS "base;quick")
endforeach ()

# Not a test: replays a fitting procedure on a rendered landscape
# (ReplayInstanceFit --help; docs/models.md), to judge a change to it on training data.
add_executable(ReplayInstanceFit ReplayInstanceFit.cxx)
target_link_libraries(ReplayInstanceFit PRIVATE PrecisionDVR::Base)

# Not a test: times one render configuration of the C++ renderer
# (docs/bench.md's before/after figures of kernel changes).
add_executable(BenchRender BenchRender.cxx)
target_link_libraries(BenchRender PRIVATE PrecisionDVR::Base)
target_compile_options(BenchRender PRIVATE ${PRECISIONDVR_NUMERIC_FLAGS})

# Longer randomized differential runs (fresh seed, printed): ctest -L long.
add_test(NAME Base.TestFastArithmeticLong COMMAND TestFastArithmetic 200000 20261215)
add_test(NAME Base.TestBackendsAgreeLong COMMAND TestBackendsAgree 30000 random)
add_test(NAME Base.TestRootPowLong COMMAND TestRootPow 100000 20261215)
set_tests_properties(Base.TestFastArithmeticLong Base.TestBackendsAgreeLong Base.TestRootPowLong PROPERTIES LABELS "long")
