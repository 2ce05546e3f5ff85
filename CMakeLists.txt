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
# Installed libraries find each other relative to themselves ($ORIGIN), so
# that an install prefix can be moved; the VTK modules, the wrapped Python
# modules and the plugin get theirs from VTK's and ParaView's CMake code, the
# Base rooms from Base/CMakeLists.txt.
set(CMAKE_INSTALL_RPATH "$ORIGIN")
# No absolute source or build path in a binary: __FILE__ (VTK's error
# macros print it) and debug information name files relative to the trees.
# The build tree's mapping comes last, as it is the more specific one when
# the build is inside the source tree.
add_compile_options("-ffile-prefix-map=${CMAKE_SOURCE_DIR}/=" "-ffile-prefix-map=${CMAKE_BINARY_DIR}/=")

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

# One layout for the build tree and an install (PREFIX): the package, the
# launcher and the plugin find each other through these relative paths
# (Python/precisiondvr/installation.py, Plugin/PrecisionDVRInstallation.h).
#   PREFIX/bin/precision-dvr                          the launcher
#   PREFIX/libexec/PrecisionDVR/precision_dvr_main.py its entry script
#   PREFIX/lib/python3.X/site-packages                precisiondvr, precisiondvr_vtk
#   PREFIX/lib/PrecisionDVR/PrecisionDVR              the ParaView plugin
#   PREFIX/lib/cmake/PrecisionDVR                     find_package(PrecisionDVR)
#   PREFIX/share/PrecisionDVR/data                    the real volumes' default folder
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
set(VTK_PYTHON_VERSION 3)
# The interpreter's site-packages layout, as VTK names it.
vtk_module_python_default_destination(PRECISIONDVR_PYTHON_DESTINATION)
set(PRECISIONDVR_PYTHON_DIR "${CMAKE_BINARY_DIR}/${PRECISIONDVR_PYTHON_DESTINATION}")
set(PRECISIONDVR_PLUGIN_DESTINATION "${CMAKE_INSTALL_LIBDIR}/PrecisionDVR/PrecisionDVR")
set(PRECISIONDVR_LIBEXEC_DESTINATION "${CMAKE_INSTALL_LIBEXECDIR}/PrecisionDVR")
# What runs a command with an X server of its own when there is no DISPLAY
# (Python/launcher/with-x-server, copied here by Python/): the launcher and
# every test that renders use it.
set(PRECISIONDVR_WITH_X_SERVER "${CMAKE_BINARY_DIR}/${PRECISIONDVR_LIBEXEC_DESTINATION}/with-x-server")
set(PRECISIONDVR_DATA_DESTINATION "${CMAKE_INSTALL_DATADIR}/PrecisionDVR/data")
set(PRECISIONDVR_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/PrecisionDVR")
get_filename_component(precisiondvr_default_data "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(PRECISIONDVR_DATA_DIR "${precisiondvr_default_data}" CACHE PATH
  "The real volumes the build tree's data catalogue reads (an install reads PRECISIONDVR_DATA or PREFIX/${PRECISIONDVR_DATA_DESTINATION})")

# Test helpers (the X display lock, pvpython tests through the launcher);
# the modules' Testing/ folders use them too.
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(PrecisionDVRTesting)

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
  CMAKE_DESTINATION "${PRECISIONDVR_CMAKE_DESTINATION}"
  VERSION "${PROJECT_VERSION}"
  # <module>/Testing is added for each module with tests; they write to
  # build/Testing/Temporary (-T).
  TEST_DIRECTORY_NAME "Testing")

# Python wrapping so pvpython scripts, the CLI and tests drive the classes.
# VTK names a header <build>/include/<target>.h after the TARGET: not
# "Python" (an include/Python.h beside lib/python3.X made FindPython take the
# build tree for a Python installation in a downstream project that has it
# on CMAKE_PREFIX_PATH). Older builds left that header behind.
file(REMOVE "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_INCLUDEDIR}/Python.h")
vtk_module_wrap_python(
  MODULES PrecisionDVR::Filters PrecisionDVR::IO PrecisionDVR::Rendering PrecisionDVR::Landscape
    PrecisionDVR::Audit
  TARGET PrecisionDVR::PrecisionDVRPython
  PYTHON_PACKAGE "precisiondvr_vtk"
  MODULE_DESTINATION "${PRECISIONDVR_PYTHON_DESTINATION}"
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

# Python package (CLI, data catalogue, transfer functions) and the launcher,
# into the build tree and installed from there.
add_subdirectory(Python)

# find_package(PrecisionDVR) for downstream VTK projects (cmake/).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/PrecisionDVRConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${PRECISIONDVR_CMAKE_DESTINATION}/PrecisionDVRConfig.cmake"
  INSTALL_DESTINATION "${PRECISIONDVR_CMAKE_DESTINATION}"
  PATH_VARS PRECISIONDVR_PLUGIN_DESTINATION PRECISIONDVR_PYTHON_DESTINATION CMAKE_INSTALL_BINDIR)
# 0.x: a new minor version may change the interface.
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${PRECISIONDVR_CMAKE_DESTINATION}/PrecisionDVRConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${PRECISIONDVR_CMAKE_DESTINATION}/PrecisionDVRConfig.cmake"
  "${CMAKE_BINARY_DIR}/${PRECISIONDVR_CMAKE_DESTINATION}/PrecisionDVRConfigVersion.cmake"
  DESTINATION "${PRECISIONDVR_CMAKE_DESTINATION}")

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
