cmake_minimum_required(VERSION 3.16)
# C too: ParaView's find modules probe the C compiler.
project(PrecisionDVR VERSION 0.1.0 LANGUAGES C CXX)

include(GNUInstallDirs)
include(CTest)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(BUILD_SHARED_LIBS ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_RPATH "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# Rounded results must not depend on the compiler: no contraction into fused
# multiply-adds, no fast-math, SSE2 arithmetic (never x87 extended precision).
set(PRECISIONDVR_NUMERIC_FLAGS -ffp-contract=off -fno-fast-math)
# Calls inside our libraries need not go through the PLT (GCC assumes they may
# be interposed otherwise, and will not inline them).
if (CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND PRECISIONDVR_NUMERIC_FLAGS -fno-semantic-interposition -fvisibility-inlines-hidden)
endif ()
if (CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  list(APPEND PRECISIONDVR_NUMERIC_FLAGS -msse2 -mfpmath=sse)
endif ()

find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)

find_package(ParaView REQUIRED)
if (NOT PARAVIEW_USE_QT)
  message(STATUS "ParaView was built without Qt: the GUI parts are skipped")
endif ()

# VTK-free numerics: rounded arithmetic, ray integration, SNR, quantization;
# one library per room of Base/ (Base/CMakeLists.txt), exported with the VTK
# modules that link them.
set(PRECISIONDVR_INSTALL_BASE ON)
add_subdirectory(Base)

# VTK modules (thin classes over Base), built once and shared by the
# ParaView plugin and the Python package.
vtk_module_find_modules(precisiondvr_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Landscape"
  "${CMAKE_CURRENT_SOURCE_DIR}/Audit"
  "${CMAKE_CURRENT_SOURCE_DIR}/IO"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering"
  "${CMAKE_CURRENT_SOURCE_DIR}/Representations")
vtk_module_scan(
  MODULE_FILES ${precisiondvr_module_files}
  REQUEST_MODULES PrecisionDVR::Filters PrecisionDVR::IO PrecisionDVR::Rendering PrecisionDVR::Landscape
    PrecisionDVR::Audit PrecisionDVR::Representations
  PROVIDES_MODULES precisiondvr_modules
  HIDE_MODULES_FROM_CACHE ON
  # Each module's Testing/ (C++ tests through vtk_add_test_cxx) and its
  # vtk.module TEST_DEPENDS follow BUILD_TESTING.
  ENABLE_TESTS "${BUILD_TESTING}")
vtk_module_build(
  MODULES ${precisiondvr_modules}
  INSTALL_EXPORT PrecisionDVR
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/PrecisionDVR"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/PrecisionDVR"
  VERSION "${PROJECT_VERSION}"
  # <module>/Testing is added for each module with tests; they write to
  # build/Testing/Temporary (-T).
  TEST_DIRECTORY_NAME "Testing")

# Python wrapping so pvpython scripts, the CLI and tests drive the classes.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
set(PRECISIONDVR_PYTHON_DIR "${CMAKE_BINARY_DIR}/python")
vtk_module_wrap_python(
  MODULES PrecisionDVR::Filters PrecisionDVR::IO PrecisionDVR::Rendering PrecisionDVR::Landscape
    PrecisionDVR::Audit
  TARGET PrecisionDVR::Python
  PYTHON_PACKAGE "precisiondvr_vtk"
  MODULE_DESTINATION "python"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)

# The ParaView plugin (server-manager XML, representation, GUI parts).
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS precisiondvr_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${precisiondvr_plugins}
  LIBRARY_SUBDIRECTORY "PrecisionDVR"
  PLUGINS_FILE_NAME "precisiondvr.plugins.xml"
  TARGET PrecisionDVR::paraview_plugins)

# Python package (CLI, data catalogue, transfer functions) into the build tree.
add_subdirectory(Python)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
