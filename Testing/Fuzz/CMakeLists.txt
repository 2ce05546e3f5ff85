# The libFuzzer targets (scripts/fuzz.sh), a separate project built with
# clang: the Base rooms the targets link are compiled from Base/CMakeLists.txt
# with coverage instrumentation and ASan + UBSan (-fsanitize=fuzzer-no-link),
# so a new source in a room, or a new dependency between rooms, reaches the
# fuzzers without a list of files here.
cmake_minimum_required(VERSION 3.16)
project(PrecisionDVRFuzz LANGUAGES C CXX)
if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang (scripts/fuzz.sh passes CMAKE_CXX_COMPILER=clang++)")
endif ()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
include(GNUInstallDirs)
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
set(flags -O1 -g -fno-omit-frame-pointer -ffp-contract=off -fno-fast-math ${sanitizers})
# The rooms as static libraries with these flags (Base/CMakeLists.txt reads
# PRECISIONDVR_NUMERIC_FLAGS).
set(BUILD_SHARED_LIBS OFF)
set(PRECISIONDVR_NUMERIC_FLAGS ${flags} -fsanitize=fuzzer-no-link)
# EXCLUDE_FROM_ALL: only the rooms the targets link are built.
add_subdirectory("${root}/Base" base EXCLUDE_FROM_ALL)

# fuzz_target(NAME ROOMS...): Testing/Fuzz/NAME.cxx linked with libFuzzer's main.
function (fuzz_target name)
  add_executable(${name} "${CMAKE_CURRENT_SOURCE_DIR}/${name}.cxx")
  target_compile_options(${name} PRIVATE ${flags} -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${sanitizers})
  foreach (room IN LISTS ARGN)
    target_link_libraries(${name} PRIVATE PrecisionDVR::Base${room})
  endforeach ()
endfunction ()
# The rounding kernels against MPFR.
fuzz_target(FuzzRoundingKernels Arithmetic)
# The colour-map and error-model JSON readers.
fuzz_target(FuzzJsonReaders IO Study)
# The volume-file header checks and raw-volume layouts.
fuzz_target(FuzzVolumeHeaders IO)
# RootPow, the pow above 53 bits, against mpfr_pow.
fuzz_target(FuzzRootPow Arithmetic)
# The vector integrator's pow (SimdPow.h) against mpfr_pow at p bits.
fuzz_target(FuzzLanePow Render)
