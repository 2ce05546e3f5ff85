# VTK-free numerics, one library per room, each declaring the rooms it
# depends on (as TTK's core/base modules do), so that the build checks the
# dependency graph: a file including a header of a room it does not declare
# does not compile.
#
#   Text        locale-free number text (std::to_chars / from_chars)
#   Arithmetic  number formats, MPFR rounding, the exact fast kernels, RootPow
#   IO          JSON, colour maps, volume headers
#               (the fuzzed parsers of untrusted input)
#   Volume      analytic test volumes, fixed-point quantization
#   Render      ray geometry, transfer functions, scene preparation,
#               integrators (scalar and AVX2 lanes), the threaded renderer
#   Study       image fidelity, landscapes, features, error models, render cache
#   Pipeline    profiles of real renderers (VTK's GPU and fixed-point ray
#               casters, IceT compositing): their own stages and loops
#   Settings    the render settings (every setting that changes a pixel,
#               declared once) and the camera placement the commands share
#
# This file is also read by Testing/Sanitizers (a separate project) with its
# own flags in PRECISIONDVR_NUMERIC_FLAGS.
include_guard(GLOBAL)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
if (NOT TARGET PkgConfig::MPFR)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
  pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
endif ()

set(precisiondvr_base_rooms)

# precisiondvr_base_room(NAME SOURCES ... [DEPENDS rooms...] [LIBRARIES targets...]
#   [PRIVATE_LIBRARIES targets...])
function (precisiondvr_base_room name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;DEPENDS;LIBRARIES;PRIVATE_LIBRARIES")
  set(target PrecisionDVRBase${name})
  add_library(${target} ${arg_SOURCES})
  add_library(PrecisionDVR::Base${name} ALIAS ${target})
  # Only the room's own folder is on its include path; a dependency's
  # headers come through DEPENDS alone.
  target_include_directories(${target} PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/PrecisionDVR>")
  target_compile_options(${target} PRIVATE ${PRECISIONDVR_NUMERIC_FLAGS})
  foreach (dep IN LISTS arg_DEPENDS)
    target_link_libraries(${target} PUBLIC PrecisionDVRBase${dep})
  endforeach ()
  target_link_libraries(${target} PUBLIC ${arg_LIBRARIES} PRIVATE ${arg_PRIVATE_LIBRARIES})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if (PRECISIONDVR_INSTALL_BASE)
    install(TARGETS ${target} EXPORT PrecisionDVR
      LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
      ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
      RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  endif ()
  set(precisiondvr_base_rooms ${precisiondvr_base_rooms} ${target} PARENT_SCOPE)
endfunction ()

add_subdirectory(Text)
add_subdirectory(Arithmetic)
add_subdirectory(IO)
add_subdirectory(Volume)
add_subdirectory(Render)
add_subdirectory(Study)
add_subdirectory(Pipeline)
add_subdirectory(Settings)

# Every room, for the VTK modules and the tests that use several.
add_library(PrecisionDVRBase INTERFACE)
add_library(PrecisionDVR::Base ALIAS PrecisionDVRBase)
target_link_libraries(PrecisionDVRBase INTERFACE ${precisiondvr_base_rooms})
if (PRECISIONDVR_INSTALL_BASE)
  install(TARGETS PrecisionDVRBase EXPORT PrecisionDVR)
endif ()
