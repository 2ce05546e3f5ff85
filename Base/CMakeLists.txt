# VTK-free numerics, one library per room, each declaring the rooms it
# depends on (as TTK's core/base modules do), so that the build checks the
# dependency graph. Two checks, of different strength:
#   - compiling: only a room's own folder is on its include path, and a
#     dependency's folder comes through its (PUBLIC) link, so a header of a
#     room outside a room's dependencies, direct or through the rooms it
#     declares, does not compile (Text cannot include Arithmetic's);
#   - configuring: a file of a room that includes a header of another room
#     that it does not declare itself (reached only through a declared room's
#     PUBLIC link) stops the configure (precisiondvr_check_base_includes).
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
  # PUBLIC_HEADERS: the room's headers that the installed VTK headers include
  # (the settings table the VTK classes are generated from), installed with them.
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;DEPENDS;LIBRARIES;PRIVATE_LIBRARIES;PUBLIC_HEADERS")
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
    if (arg_PUBLIC_HEADERS)
      install(FILES ${arg_PUBLIC_HEADERS} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/PrecisionDVR")
    endif ()
  endif ()
  set(precisiondvr_base_rooms ${precisiondvr_base_rooms} ${target} PARENT_SCOPE)
  set_property(GLOBAL APPEND PROPERTY PRECISIONDVR_BASE_ROOMS ${name})
  set_property(GLOBAL PROPERTY PRECISIONDVR_BASE_ROOM_${name}_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  set_property(GLOBAL PROPERTY PRECISIONDVR_BASE_ROOM_${name}_DEPENDS ${arg_DEPENDS})
endfunction ()

# Every #include "X.h" in a room's files names a header of the room itself
# or of a room it DEPENDS on directly; else a FATAL_ERROR naming the file.
function (precisiondvr_check_base_includes)
  get_property(rooms GLOBAL PROPERTY PRECISIONDVR_BASE_ROOMS)
  foreach (room IN LISTS rooms)
    get_property(dir GLOBAL PROPERTY PRECISIONDVR_BASE_ROOM_${room}_DIR)
    file(GLOB headers RELATIVE "${dir}" "${dir}/*.h")
    foreach (header IN LISTS headers)
      set(room_of_${header} ${room})
    endforeach ()
  endforeach ()
  set(errors)
  foreach (room IN LISTS rooms)
    get_property(dir GLOBAL PROPERTY PRECISIONDVR_BASE_ROOM_${room}_DIR)
    get_property(declared GLOBAL PROPERTY PRECISIONDVR_BASE_ROOM_${room}_DEPENDS)
    file(GLOB files "${dir}/*.h" "${dir}/*.cxx")
    foreach (file IN LISTS files)
      file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"[^\"]+\"")
      foreach (line IN LISTS includes)
        string(REGEX REPLACE "^[^\"]*\"([^\"]+)\".*$" "\\1" header "${line}")
        set(other "${room_of_${header}}")
        if (other AND NOT other STREQUAL room AND NOT other IN_LIST declared)
          file(RELATIVE_PATH shown "${CMAKE_CURRENT_LIST_DIR}" "${file}")
          list(APPEND errors "Base/${shown} includes ${header} of the room ${other}, which ${room} does not declare in DEPENDS")
        endif ()
      endforeach ()
    endforeach ()
  endforeach ()
  if (errors)
    list(JOIN errors "\n  " text)
    message(FATAL_ERROR "Base rooms include headers of rooms they do not declare:\n  ${text}")
  endif ()
endfunction ()

add_subdirectory(Text)
add_subdirectory(Arithmetic)
add_subdirectory(IO)
add_subdirectory(Volume)
add_subdirectory(Render)
add_subdirectory(Study)
add_subdirectory(Pipeline)
add_subdirectory(Settings)
precisiondvr_check_base_includes()

# Every room, for the VTK modules and the tests that use several.
add_library(PrecisionDVRBase INTERFACE)
add_library(PrecisionDVR::Base ALIAS PrecisionDVRBase)
target_link_libraries(PrecisionDVRBase INTERFACE ${precisiondvr_base_rooms})
if (PRECISIONDVR_INSTALL_BASE)
  install(TARGETS PrecisionDVRBase EXPORT PrecisionDVR)
endif ()
