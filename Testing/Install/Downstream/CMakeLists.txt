# A downstream VTK project that renders with PrecisionDVR's mapper, the way
# docs/testing.md tells one to: find_package(PrecisionDVR) gives the
# modules (and finds MPFR and GMP for them); its own module and its own
# regression-image test (vtk_add_test_cxx). Install.relocated
# (Testing/Install/test_install.sh) builds it against an installed prefix
# with the PrecisionDVR source and build trees hidden, and runs its test.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<PrecisionDVR prefix>
cmake_minimum_required(VERSION 3.16)
project(PrecisionDVRDownstream LANGUAGES C CXX)

include(GNUInstallDirs)
include(CTest)
find_package(ParaView REQUIRED)
find_package(PrecisionDVR 0.1 REQUIRED)
include("${VTK_DIR}/vtkModuleTesting.cmake")

vtk_module_find_modules(downstream_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Volumes")
vtk_module_scan(
  MODULE_FILES ${downstream_module_files}
  REQUEST_MODULES Downstream::Volumes
  PROVIDES_MODULES downstream_modules
  ENABLE_TESTS ON)
vtk_module_build(
  MODULES ${downstream_modules}
  TEST_DIRECTORY_NAME "Testing")
