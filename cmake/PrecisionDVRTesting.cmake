# How PrecisionDVR's tests that need an X server are declared, in one place.
#
# Every test that starts an X server (with-x-server, or its own Xvfb) takes the
# lock x_display: one at a time. Their servers no longer race for a display
# number (both pick one with Xvfb -displayfd and wait for their server to
# exit), but the GUI tests measure the event loop's stalls, which a second
# renderer on this 2-core machine would make, and openbox has failed now
# and then to open a display a test just before had used.
# Testing.x_display_lock (Testing/check_x_display_lock.py) checks that no
# such test goes without it.

# precisiondvr_needs_x_display(TEST...): tests declared elsewhere
# (vtk_add_test_cxx) that start an X server.
function (precisiondvr_needs_x_display)
  set_property(TEST ${ARGN} APPEND PROPERTY RESOURCE_LOCK x_display)
endfunction ()

# precisiondvr_add_pvpython_test(NAME <name> SCRIPT <file> [ARGS <arg>...]
#   [RANKS <n>] [DRIVER] [LABELS <label>...] [TIMEOUT <s>]
#   [ENVIRONMENT <VAR=value>...] [SKIP_RETURN_CODE <code>])
#
# A pvpython test, run by the launcher (<build>/bin/precision-dvr --run
# SCRIPT ARGS) with the environment it gives every pvpython script: the
# build's Python packages on PYTHONPATH, an X server of its own (DISPLAY is
# emptied, so it is always with-x-server's), and with RANKS, mpiexec -np <n>
# pvbatch --symmetric. Testing/Python (the harness) is on PYTHONPATH too.
# DRIVER: SCRIPT is a plain python3 program that runs the launcher itself
# (its path is the first argument), as a user does; the build's packages
# are on its PYTHONPATH.
function (precisiondvr_add_pvpython_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "DRIVER" "NAME;SCRIPT;RANKS;TIMEOUT;SKIP_RETURN_CODE"
    "ARGS;LABELS;ENVIRONMENT")
  if (NOT arg_NAME OR NOT arg_SCRIPT OR arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "precisiondvr_add_pvpython_test: NAME and SCRIPT are needed (unknown: ${arg_UNPARSED_ARGUMENTS})")
  endif ()
  set(launcher "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/precision-dvr")
  if (arg_DRIVER)
    set(command "${Python3_EXECUTABLE}" "${arg_SCRIPT}" "${launcher}" ${arg_ARGS})
  else ()
    set(ranks)
    if (arg_RANKS)
      set(ranks --ranks "${arg_RANKS}")
    endif ()
    set(command "${launcher}" ${ranks} --run "${arg_SCRIPT}" ${arg_ARGS})
  endif ()
  if (NOT arg_TIMEOUT)
    set(arg_TIMEOUT 900)
  endif ()
  add_test(NAME "${arg_NAME}" COMMAND ${command})
  set(pythonpath "${PROJECT_SOURCE_DIR}/Testing/Python")
  if (arg_DRIVER)
    # python3 itself imports the package's pure-Python parts.
    set(pythonpath "${PRECISIONDVR_PYTHON_DIR}:${pythonpath}")
  endif ()
  set(environment "DISPLAY=" "PYTHONPATH=${pythonpath}" ${arg_ENVIRONMENT})
  set_tests_properties("${arg_NAME}" PROPERTIES
    LABELS "${arg_LABELS}"
    TIMEOUT "${arg_TIMEOUT}"
    ENVIRONMENT "${environment}"
    RESOURCE_LOCK x_display)
  if (DEFINED arg_SKIP_RETURN_CODE)
    set_tests_properties("${arg_NAME}" PROPERTIES SKIP_RETURN_CODE "${arg_SKIP_RETURN_CODE}")
  endif ()
endfunction ()

# precisiondvr_add_x_test(NAME <name> COMMAND <command>... [LABELS ...]
#   [TIMEOUT <s>] [ENVIRONMENT ...] [SKIP_RETURN_CODE <code>])
#
# A test whose command starts its own X server (the GUI tests' Xvfb with a
# window manager, the install test's with-x-server).
function (precisiondvr_add_x_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;TIMEOUT;SKIP_RETURN_CODE" "COMMAND;LABELS;ENVIRONMENT")
  if (NOT arg_NAME OR NOT arg_COMMAND OR arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "precisiondvr_add_x_test: NAME and COMMAND are needed (unknown: ${arg_UNPARSED_ARGUMENTS})")
  endif ()
  if (NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif ()
  add_test(NAME "${arg_NAME}" COMMAND ${arg_COMMAND})
  set_tests_properties("${arg_NAME}" PROPERTIES
    LABELS "${arg_LABELS}"
    TIMEOUT "${arg_TIMEOUT}"
    RESOURCE_LOCK x_display)
  if (arg_ENVIRONMENT)
    set_tests_properties("${arg_NAME}" PROPERTIES ENVIRONMENT "${arg_ENVIRONMENT}")
  endif ()
  if (DEFINED arg_SKIP_RETURN_CODE)
    set_tests_properties("${arg_NAME}" PROPERTIES SKIP_RETURN_CODE "${arg_SKIP_RETURN_CODE}")
  endif ()
endfunction ()
