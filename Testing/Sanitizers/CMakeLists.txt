# The VTK-free numerics and their C++ tests, built on their own with
# AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh).
cmake_minimum_required(VERSION 3.16)
project(PrecisionDVRSanitized LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
include(GNUInstallDirs)
set(flags -O1 -g -fno-omit-frame-pointer -ffp-contract=off -fno-fast-math
  -fsanitize=address,undefined -fno-sanitize-recover=all)
# The same rooms and dependency graph as the main build (Base/CMakeLists.txt),
# as static libraries with the sanitizer flags. No VTK is found here, so a
# VTK header in Base/ fails this build.
set(BUILD_SHARED_LIBS OFF)
# Base/ finds zlib in its own directory scope; the tests here link it too
# (TestRawVolume writes gzip files).
find_package(ZLIB REQUIRED)
set(PRECISIONDVR_NUMERIC_FLAGS ${flags})
add_subdirectory("${root}/Base" base)
add_library(base INTERFACE)
target_link_libraries(base INTERFACE PrecisionDVR::Base)
target_link_options(base INTERFACE -fsanitize=address,undefined)
enable_testing()
foreach (test IN ITEMS TestLocale TestContentHash TestMpfrRounding TestFastArithmetic TestBackendsAgree TestVectorIntegrator TestHardCases TestConvergenceAlongP TestImageFidelity
    TestQuantizer TestRayGeometry TestSlabConvergence TestLandscape TestErrorModel TestInstanceModel TestVolumeHeaders TestRawVolume TestRootPow
    TestSimdPow TestFixedPointRayCaster TestGpuRayCaster)
  add_executable(${test} "${root}/Testing/Cxx/${test}.cxx")
  target_compile_options(${test} PRIVATE ${flags})
  target_link_libraries(${test} PRIVATE base ZLIB::ZLIB)
  add_test(NAME ${test} COMMAND ${test})
endforeach ()
