# vtk_module_build adds this directory for PrecisionDVR::Rendering's tests
# (vtk_module_scan(... ENABLE_TESTS ...) in the root CMakeLists.txt).
if (NOT COMMAND vtk_add_test_cxx)
  include("${VTK_DIR}/vtkModuleTesting.cmake")
endif ()
add_subdirectory(Cxx)
