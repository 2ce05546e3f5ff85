# The pure-Python part of the package (CLI, data catalogue, transfer
# functions) is copied next to the wrapped modules in the build tree, so
# PYTHONPATH=<build>/python is all a script needs.
# Subpackages (precisiondvr/cli/) keep their folders.
file(GLOB_RECURSE precisiondvr_python_sources CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/precisiondvr/*.py")
# cli.py became the cli/ package; a copy left by an older build would sit
# beside it (the package wins on import, but the file misleads).
file(REMOVE "${PRECISIONDVR_PYTHON_DIR}/precisiondvr/cli.py")
set(precisiondvr_python_outputs)
foreach (name IN LISTS precisiondvr_python_sources)
  set(src "${CMAKE_CURRENT_SOURCE_DIR}/${name}")
  set(dst "${PRECISIONDVR_PYTHON_DIR}/${name}")
  add_custom_command(OUTPUT "${dst}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${src}" "${dst}"
    DEPENDS "${src}")
  list(APPEND precisiondvr_python_outputs "${dst}")
endforeach ()
# The transfer-function presets (ParaView preset files in Data/).
file(GLOB precisiondvr_presets CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/Data/TransferFunctions/*.json")
foreach (src IN LISTS precisiondvr_presets)
  get_filename_component(name "${src}" NAME)
  set(dst "${PRECISIONDVR_PYTHON_DIR}/precisiondvr/presets/${name}")
  add_custom_command(OUTPUT "${dst}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${src}" "${dst}"
    DEPENDS "${src}")
  list(APPEND precisiondvr_python_outputs "${dst}")
endforeach ()
add_custom_target(precisiondvr_python ALL DEPENDS ${precisiondvr_python_outputs})

# Where the package finds the build's plugin and data presets.
file(GENERATE OUTPUT "${PRECISIONDVR_PYTHON_DIR}/precisiondvr/_build_paths.py" CONTENT
"PLUGIN = r'$<TARGET_FILE:PrecisionDVR>'
SOURCE_DIR = r'${CMAKE_SOURCE_DIR}'
VERSION = '${PROJECT_VERSION}'
")
