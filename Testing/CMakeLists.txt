add_subdirectory(Cxx)

# pvpython tests, run by the build's launcher (bin/precision-dvr --run) with
# an X server of their own, one at a time (cmake/PrecisionDVRTesting.cmake).
find_program(PRECISIONDVR_PVPYTHON pvpython REQUIRED)
find_program(PRECISIONDVR_XVFB Xvfb REQUIRED)
set(precisiondvr_py "${CMAKE_CURRENT_SOURCE_DIR}/Python")

foreach (test IN ITEMS plugin bad_input backends landscape models transfer_function numerics_from_docs frames
    background_frames advisor audit reference_comparison refusals settings_table descriptors study_scene)
  precisiondvr_add_pvpython_test(NAME Python.${test} SCRIPT "${precisiondvr_py}/test_${test}.py" LABELS paraview)
endforeach ()
precisiondvr_add_pvpython_test(NAME Python.regression SCRIPT "${precisiondvr_py}/test_regression.py"
  ARGS "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline" LABELS paraview)
# The command line end to end through the launcher, as a user runs it.
precisiondvr_add_pvpython_test(NAME Python.cli SCRIPT "${precisiondvr_py}/test_cli.py" DRIVER LABELS paraview)
# paraview-icet-N: N ranks of ParaView's stock Volume composited by IceT
# (mpiexec pvbatch) against their simulation.
precisiondvr_add_pvpython_test(NAME Python.audit_icet SCRIPT "${precisiondvr_py}/test_audit_icet.py"
  LABELS paraview mpi)
# Precision Volume at fp64 gives the stock Volume's image for the same
# properties (built-in source always; the real MRI skips, visibly, without
# shared/data: exit code 77).
precisiondvr_add_pvpython_test(NAME Python.matches_stock_volume SCRIPT "${precisiondvr_py}/test_matches_stock_volume.py"
  LABELS paraview TIMEOUT 600 SKIP_RETURN_CODE 77)
# VTK's blend modes at fp64 give VTK's GPU mapper's images (the real MRI
# part skips, visibly, without shared/data).
precisiondvr_add_pvpython_test(NAME Python.blend_modes SCRIPT "${precisiondvr_py}/test_blend_modes.py"
  LABELS paraview TIMEOUT 600 SKIP_RETURN_CODE 77)
# Shade at fp64 gives VTK's GPU mapper's lit images (headlight and light
# kit; the real MRI part skips, visibly, without shared/data).
precisiondvr_add_pvpython_test(NAME Python.shading SCRIPT "${precisiondvr_py}/test_shading.py"
  LABELS paraview TIMEOUT 600 SKIP_RETURN_CODE 77)
# Clipping planes and cropping at fp64 give VTK's GPU mapper's images (the
# real MRI part skips, visibly, without shared/data).
precisiondvr_add_pvpython_test(NAME Python.clipping_cropping SCRIPT "${precisiondvr_py}/test_clipping_cropping.py"
  LABELS paraview TIMEOUT 600 SKIP_RETURN_CODE 77)
# The renderer profiles give the real mappers' images in each blend mode and
# interpolation type (the real MRI part skips, visibly, without shared/data).
precisiondvr_add_pvpython_test(NAME Python.profile_blend_modes SCRIPT "${precisiondvr_py}/test_profile_blend_modes.py"
  LABELS paraview TIMEOUT 600 SKIP_RETURN_CODE 77)
# The vtk-gpu profile lights a shaded volume as VTK's GPU mapper does
# (headlight and light kit; the real MRI part skips, visibly, without
# shared/data).
precisiondvr_add_pvpython_test(NAME Python.profile_shading SCRIPT "${precisiondvr_py}/test_profile_shading.py"
  LABELS paraview TIMEOUT 600 SKIP_RETURN_CODE 77)
# The vtk-gpu profile crops as VTK's GPU mapper does (the real MRI part
# skips, visibly, without shared/data).
precisiondvr_add_pvpython_test(NAME Python.profile_cropping SCRIPT "${precisiondvr_py}/test_profile_cropping.py"
  LABELS paraview TIMEOUT 600 SKIP_RETURN_CODE 77)
# The vtk-fixed-point profile's Shade gives the real mapper's lit images
# (headlight and light kit; the real MRI part skips, visibly, without
# shared/data).
precisiondvr_add_pvpython_test(NAME Python.profile_shading_fixed_point
  SCRIPT "${precisiondvr_py}/test_profile_shading_fixed_point.py"
  LABELS paraview TIMEOUT 600 SKIP_RETURN_CODE 77)
# ParaView opens every volume the CLI opens (the plugin's readers; the
# shared/data part skips, visibly, without that folder).
precisiondvr_add_pvpython_test(NAME Python.readers SCRIPT "${precisiondvr_py}/test_readers.py"
  LABELS paraview data TIMEOUT 600 SKIP_RETURN_CODE 77)
# NumberOfThreads = 0 is this MPI rank's share of the node's cores.
precisiondvr_add_pvpython_test(NAME Python.threads_per_rank SCRIPT "${precisiondvr_py}/test_threads_per_rank.py"
  LABELS paraview TIMEOUT 300 ENVIRONMENT "OMPI_COMM_WORLD_LOCAL_SIZE=2")
# The real volumes of ../shared/data (skipped, visibly, where that folder is absent).
precisiondvr_add_pvpython_test(NAME Python.real_data SCRIPT "${precisiondvr_py}/test_real_data.py" DRIVER
  LABELS paraview data SKIP_RETURN_CODE 77)
# A landscape shared out over 2 MPI ranks (ParaView's own engine) equals the
# serial run.
find_program(PRECISIONDVR_MPIEXEC NAMES mpiexec mpirun)
find_program(PRECISIONDVR_PVBATCH pvbatch)
if (PRECISIONDVR_MPIEXEC AND PRECISIONDVR_PVBATCH)
  precisiondvr_add_pvpython_test(NAME Python.landscape_mpi SCRIPT "${precisiondvr_py}/test_landscape_mpi.py" RANKS 2
    LABELS paraview mpi TIMEOUT 600 ENVIRONMENT "OMPI_MCA_rmaps_base_oversubscribe=1")
  # docs/plugin.md's client-server recipe as written: a pvserver of 2 ranks
  # under with-x-server renders the Precision Volume for a pvpython client; the
  # same server without an X server draws nothing of it.
  precisiondvr_add_pvpython_test(NAME Python.client_server SCRIPT "${precisiondvr_py}/test_client_server.py" DRIVER
    LABELS paraview mpi TIMEOUT 600 SKIP_RETURN_CODE 77)
endif ()

# The real ParaView GUI on its own Xvfb server (with openbox and real input
# events from xdotool, but GUI.precision_volume), each with a screenshot:
# GUI/test_gui_NAME.sh PLUGIN_DIR [more] OUTPUT_PNG.
set(precisiondvr_plugin_dir "${CMAKE_BINARY_DIR}/${PRECISIONDVR_PLUGIN_DESTINATION}")
function (precisiondvr_add_gui_test name script timeout)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "SKIP_RETURN_CODE" "ARGS;LABELS")
  set(skip)
  if (DEFINED arg_SKIP_RETURN_CODE)
    set(skip SKIP_RETURN_CODE "${arg_SKIP_RETURN_CODE}")
  endif ()
  precisiondvr_add_x_test(NAME GUI.${name}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/${script}" "${precisiondvr_plugin_dir}" ${arg_ARGS}
      "${CMAKE_BINARY_DIR}/Testing/gui_${name}.png"
    LABELS paraview gui ${arg_LABELS} TIMEOUT ${timeout} ${skip})
endfunction ()
# The Precision Volume in the GUI, its panel and the advisor's first state.
precisiondvr_add_gui_test(precision_volume test_gui.sh 300)
# Level of detail under a real mouse drag: coarse interactive frames, then
# one still frame of every pixel.
precisiondvr_add_gui_test(drag test_gui_drag.sh 300)
# A slow (MPFR) still frame in the background under real input: preview,
# progress in the status bar, a drag mid-frame, a click on Cancel, and the
# exact frame of the next change; the event loop answers throughout.
precisiondvr_add_gui_test(background test_gui_background.sh 420)
# A stock Volume setting the Precision Volume does not compute (Shade, Blend
# Mode), set with real clicks and keys in its panel, is refused, never ignored.
precisiondvr_add_gui_test(refusals test_gui_refusals.sh 300)
# The advisor dock under real clicks: a background fit with Cancel, no
# event-loop stall, stale after a colour-map change, per data set.
precisiondvr_add_gui_test(advisor test_gui_advisor.sh 600)
# One job at a time under real clicks: a Fit asked for during a Compare is
# refused with a message, Cancel stops the Compare, then a Fit and its Cancel.
precisiondvr_add_gui_test(jobs test_gui_jobs.sh 600)
# Audit this Volume under real clicks: the stock Volume's scene gathered by
# the dock, the audit engine in ParaView's process where the data is (Cancel,
# then to the end), real and simulated SNR within 1 dB, the user's scene
# unchanged, Shade refused by the one rule, stale after a colour-map change.
precisiondvr_add_gui_test(audit test_gui_audit.sh 1200)
# File > Open with real keystrokes opens the volumes ParaView has no reader
# for (the plugin's readers; skipped, visibly, without shared/data).
precisiondvr_add_gui_test(open test_gui_open.sh 300 ARGS "${PRECISIONDVR_DATA_DIR}" LABELS data SKIP_RETURN_CODE 77)
# The landscape filter from the quick launch: its input's transfer function,
# the plan before Apply, abort from the status bar, Apply again from the
# cache, and the charts it opens (real clicks and keys).
precisiondvr_add_gui_test(landscape test_gui_landscape.sh 600)
# The advisor's Fit, Compare and a landscape against a pvserver of 2 MPI
# ranks on localhost, with real clicks.
precisiondvr_add_gui_test(client_server test_gui_client_server.sh 600 LABELS mpi)

# cmake --install to a temporary prefix, moved, with the source and build
# trees hidden (a mount namespace): the plugin through PV_PLUGIN_PATH, a
# Precision Volume's pixels, the regression images, an audit, and a
# downstream project with find_package(PrecisionDVR) and its own
# regression-image test (Install/test_install.sh).
precisiondvr_add_x_test(NAME Install.relocated
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Install/test_install.sh" "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}"
  LABELS paraview install TIMEOUT 900)

# The numerics and their C++ tests under AddressSanitizer + UBSan, and the
# MPFR paths under valgrind (no errors, no leaks): a separate build.
add_test(NAME Sanitizers.base
  COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/sanitize.sh")
set_tests_properties(Sanitizers.base PROPERTIES LABELS "sanitize" TIMEOUT 1200
  ENVIRONMENT "PRECISIONDVR_BUILD=${CMAKE_BINARY_DIR};PRECISIONDVR_SANITIZE_BUILD=${CMAKE_BINARY_DIR}/sanitize")

# Bounded libFuzzer runs (clang) of the rounding kernels and RootPow against
# MPFR and of the JSON readers and volume headers, on the corpora kept in
# Testing/Fuzz/corpus (copied); the targets link the Base rooms built with
# the fuzzer's instrumentation (Testing/Fuzz/CMakeLists.txt).
add_test(NAME Fuzz.readers_and_kernels
  COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/fuzz.sh" 40)
set_tests_properties(Fuzz.readers_and_kernels PROPERTIES LABELS "fuzz" TIMEOUT 900
  ENVIRONMENT "PRECISIONDVR_FUZZ_BUILD=${CMAKE_BINARY_DIR}/fuzz")

# Every test that starts an X server takes the x_display lock (read from
# ctest's own list of the tests).
add_test(NAME Testing.x_display_lock
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_x_display_lock.py" "${CMAKE_CTEST_COMMAND}"
    "${CMAKE_BINARY_DIR}")
set_tests_properties(Testing.x_display_lock PROPERTIES LABELS "base")

# quick: a first check of a change across the layers in a couple of minutes
# (docs/testing.md has each label's time): the numerics (Cxx/), the VTK
# modules (their Testing/ folders: the Filters tests and the mapper's
# regression image), pvpython with the plugin (its regression images, bad
# input, 2 MPI ranks, the study rendering the scene the view draws), the GUI
# once, and an install with the command line and a downstream project.
set_property(TEST Testing.x_display_lock Python.plugin Python.regression Python.bad_input Python.landscape_mpi
    Python.study_scene
    GUI.precision_volume Install.relocated
  APPEND PROPERTY LABELS quick)
