add_subdirectory(Cxx)

# pvpython tests: they need an X server, so each runs under xvfb-run.
find_program(PRECISIONDVR_PVPYTHON pvpython REQUIRED)
find_program(PRECISIONDVR_XVFB_RUN xvfb-run REQUIRED)
set(precisiondvr_test_env
  "PYTHONPATH=${PRECISIONDVR_PYTHON_DIR}:${CMAKE_CURRENT_SOURCE_DIR}/Python"
  "PRECISIONDVR_BUILD=${CMAKE_BINARY_DIR}")
set(precisiondvr_xvfb "${PRECISIONDVR_XVFB_RUN}" -a -s "-screen 0 1280x1024x24")

foreach (test IN ITEMS plugin bad_input backends landscape models transfer_function numerics_from_docs frames background_frames advisor audit
    reference_comparison refusals settings_table)
  add_test(NAME Python.${test}
    COMMAND ${precisiondvr_xvfb} "${PRECISIONDVR_PVPYTHON}" --no-mpi
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_${test}.py")
endforeach ()
add_test(NAME Python.regression
  COMMAND ${precisiondvr_xvfb} "${PRECISIONDVR_PVPYTHON}" --no-mpi
    "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_regression.py" "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
add_test(NAME Python.cli
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_cli.py"
    "${CMAKE_SOURCE_DIR}/bin/precision-dvr")
set_tests_properties(Python.plugin Python.audit Python.bad_input Python.refusals Python.settings_table Python.backends Python.landscape Python.models Python.transfer_function Python.numerics_from_docs Python.frames Python.background_frames Python.advisor Python.reference_comparison Python.regression Python.cli PROPERTIES
  ENVIRONMENT "${precisiondvr_test_env}" LABELS "paraview" TIMEOUT 900)
set_tests_properties(Python.cli PROPERTIES ENVIRONMENT "${precisiondvr_test_env};DISPLAY=")
# paraview-icet-N: N ranks of ParaView's stock Volume composited by IceT
# (mpiexec pvbatch) against their simulation.
add_test(NAME Python.audit_icet
  COMMAND ${precisiondvr_xvfb} "${PRECISIONDVR_PVPYTHON}" --no-mpi
    "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_audit_icet.py")
set_tests_properties(Python.audit_icet PROPERTIES
  ENVIRONMENT "${precisiondvr_test_env}" LABELS "paraview;mpi" TIMEOUT 900 RESOURCE_LOCK x_display)
# Against VTK's own renderers, on a built-in source always and on the real
# MRI, which skips, visibly, without shared/data (exit code 77):
# matches_stock_volume: the Precision Volume at fp64 gives the stock
# Volume's image for the same properties; blend_modes: VTK's blend modes at
# fp64 give VTK's GPU mapper's images; profile_blend_modes: the renderer
# profiles give the real mappers' images in each blend mode and
# interpolation type.
foreach (test IN ITEMS matches_stock_volume blend_modes profile_blend_modes)
  add_test(NAME Python.${test}
    COMMAND ${precisiondvr_xvfb} "${PRECISIONDVR_PVPYTHON}" --no-mpi
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_${test}.py")
  set_tests_properties(Python.${test} PROPERTIES
    ENVIRONMENT "${precisiondvr_test_env}" LABELS "paraview" TIMEOUT 600 SKIP_RETURN_CODE 77
    RESOURCE_LOCK x_display)
endforeach ()
# ParaView opens every volume the CLI opens (the plugin's readers; the
# shared/data part skips, visibly, without that folder).
add_test(NAME Python.readers
  COMMAND ${precisiondvr_xvfb} "${PRECISIONDVR_PVPYTHON}" --no-mpi
    "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_readers.py")
set_tests_properties(Python.readers PROPERTIES
  ENVIRONMENT "${precisiondvr_test_env}" LABELS "paraview;data" TIMEOUT 600 SKIP_RETURN_CODE 77)
# NumberOfThreads = 0 is this MPI rank's share of the node's cores.
add_test(NAME Python.threads_per_rank
  COMMAND ${precisiondvr_xvfb} "${PRECISIONDVR_PVPYTHON}" --no-mpi
    "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_threads_per_rank.py")
set_tests_properties(Python.threads_per_rank PROPERTIES LABELS "paraview" TIMEOUT 300
  ENVIRONMENT "${precisiondvr_test_env};OMPI_COMM_WORLD_LOCAL_SIZE=2")

# The real volumes of ../shared/data (skipped, visibly, where that folder is absent).
add_test(NAME Python.real_data
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_real_data.py"
    "${CMAKE_SOURCE_DIR}/bin/precision-dvr")
set_tests_properties(Python.real_data PROPERTIES
  ENVIRONMENT "${precisiondvr_test_env};DISPLAY=" LABELS "paraview;data" TIMEOUT 900
  SKIP_RETURN_CODE 77)

# The real ParaView GUI on its own Xvfb server, with a screenshot.
add_test(NAME GUI.precision_volume
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/test_gui.sh"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/PrecisionDVR/PrecisionDVR"
    "${CMAKE_BINARY_DIR}/Testing/gui_precision_volume.png")
set_tests_properties(GUI.precision_volume PROPERTIES LABELS "paraview;gui" TIMEOUT 300)

# Level of detail under a real mouse drag (xdotool, openbox on the Xvfb
# server): coarse interactive frames, then one still frame of every pixel.
add_test(NAME GUI.drag
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/test_gui_drag.sh"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/PrecisionDVR/PrecisionDVR"
    "${CMAKE_BINARY_DIR}/Testing/gui_drag.png")
set_tests_properties(GUI.drag PROPERTIES LABELS "paraview;gui" TIMEOUT 300)

# A slow (MPFR) still frame in the background under real input: preview,
# progress in the status bar, a drag mid-frame, a click on Cancel, and the
# exact frame of the next change; the event loop answers throughout.
add_test(NAME GUI.background
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/test_gui_background.sh"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/PrecisionDVR/PrecisionDVR"
    "${CMAKE_BINARY_DIR}/Testing/gui_background.png")
set_tests_properties(GUI.background PROPERTIES LABELS "paraview;gui" TIMEOUT 420)

# A stock Volume setting the Precision Volume does not compute (Shade, Blend
# Mode), set with real clicks and keys in its panel, is refused, never ignored.
add_test(NAME GUI.refusals
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/test_gui_refusals.sh"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/PrecisionDVR/PrecisionDVR"
    "${CMAKE_BINARY_DIR}/Testing/gui_refusals.png")
set_tests_properties(GUI.refusals PROPERTIES LABELS "paraview;gui" TIMEOUT 300)

# The advisor dock under real clicks: a background fit with Cancel, no
# event-loop stall, stale after a colour-map change, per data set.
add_test(NAME GUI.advisor
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/test_gui_advisor.sh"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/PrecisionDVR/PrecisionDVR"
    "${CMAKE_BINARY_DIR}/Testing/gui_advisor.png")
set_tests_properties(GUI.advisor PROPERTIES LABELS "paraview;gui" TIMEOUT 600)

# Audit this Volume under real clicks: the stock Volume's scene gathered by
# the dock, precision-dvr audit in a process of its own (Cancel, then to the
# end), real and simulated SNR within 1 dB, the user's scene unchanged.
add_test(NAME GUI.audit
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/test_gui_audit.sh"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/PrecisionDVR/PrecisionDVR"
    "${CMAKE_BINARY_DIR}/Testing/gui_audit.png")
set_tests_properties(GUI.audit PROPERTIES LABELS "paraview;gui" TIMEOUT 1200
  ENVIRONMENT "PRECISIONDVR_BUILD=${CMAKE_BINARY_DIR}")

# The numerics and their C++ tests under AddressSanitizer + UBSan, and the
# MPFR paths under valgrind (no errors, no leaks): a separate build.
add_test(NAME Sanitizers.base
  COMMAND bash "${CMAKE_SOURCE_DIR}/scripts/sanitize.sh")
set_tests_properties(Sanitizers.base PROPERTIES LABELS "sanitize" TIMEOUT 1200
  ENVIRONMENT "PRECISIONDVR_BUILD=${CMAKE_BINARY_DIR};PRECISIONDVR_SANITIZE_BUILD=${CMAKE_BINARY_DIR}/sanitize")

# Bounded libFuzzer runs (clang) of the rounding kernels and RootPow against MPFR and of
# the JSON readers and volume headers, on the corpora kept in
# Testing/Fuzz/corpus (copied).
add_test(NAME Fuzz.readers_and_kernels
  COMMAND bash "${CMAKE_SOURCE_DIR}/scripts/fuzz.sh" 40)
set_tests_properties(Fuzz.readers_and_kernels PROPERTIES LABELS "fuzz" TIMEOUT 600
  ENVIRONMENT "PRECISIONDVR_FUZZ_BUILD=${CMAKE_BINARY_DIR}/fuzz")

# A landscape shared out over 2 MPI ranks (ParaView's own engine) equals the
# serial run.
find_program(PRECISIONDVR_MPIEXEC NAMES mpiexec mpirun)
find_program(PRECISIONDVR_PVBATCH pvbatch)
if (PRECISIONDVR_MPIEXEC AND PRECISIONDVR_PVBATCH)
  add_test(NAME Python.landscape_mpi
    COMMAND ${precisiondvr_xvfb} "${PRECISIONDVR_MPIEXEC}" -np 2 "${PRECISIONDVR_PVBATCH}" --symmetric
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_landscape_mpi.py")
  set_tests_properties(Python.landscape_mpi PROPERTIES LABELS "paraview;mpi" TIMEOUT 600
    ENVIRONMENT "${precisiondvr_test_env};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1"
    RESOURCE_LOCK x_display)
endif ()

# File > Open with real keystrokes opens the volumes ParaView has no reader
# for (the plugin's readers; skipped, visibly, without shared/data).
add_test(NAME GUI.open
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/test_gui_open.sh"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/PrecisionDVR/PrecisionDVR"
    "${CMAKE_SOURCE_DIR}/../shared/data"
    "${CMAKE_BINARY_DIR}/Testing/gui_open.png")
set_tests_properties(GUI.open PROPERTIES LABELS "paraview;gui;data" TIMEOUT 300 SKIP_RETURN_CODE 77)

# The landscape filter from the quick launch: its input's transfer function,
# the plan before Apply, abort from the status bar, Apply again from the
# cache, and the charts it opens (real clicks and keys).
add_test(NAME GUI.landscape
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/test_gui_landscape.sh"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/PrecisionDVR/PrecisionDVR"
    "${CMAKE_BINARY_DIR}/Testing/gui_landscape.png")
set_tests_properties(GUI.landscape PROPERTIES LABELS "paraview;gui" TIMEOUT 600)

# The advisor's Fit, Compare and a landscape against a pvserver of 2 MPI
# ranks on localhost, with real clicks.
add_test(NAME GUI.client_server
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/GUI/test_gui_client_server.sh"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/PrecisionDVR/PrecisionDVR"
    "${CMAKE_BINARY_DIR}/Testing/gui_client_server.png")
set_tests_properties(GUI.client_server PROPERTIES LABELS "paraview;gui;mpi" TIMEOUT 600)

# Tests that start an X server (xvfb-run -a, or their own Xvfb and openbox)
# pick a free display number and then start the server: two at once can
# pick the same one (ctest -j). One at a time.
foreach (test IN ITEMS Python.plugin Python.bad_input Python.backends Python.landscape Python.models
    Python.transfer_function Python.numerics_from_docs Python.frames Python.background_frames Python.advisor Python.audit Python.reference_comparison Python.regression
    Python.threads_per_rank Python.readers Python.refusals Python.settings_table GUI.precision_volume GUI.refusals GUI.drag GUI.background GUI.advisor GUI.audit GUI.open GUI.landscape GUI.client_server)
  set_tests_properties(${test} PROPERTIES RESOURCE_LOCK x_display)
endforeach ()
