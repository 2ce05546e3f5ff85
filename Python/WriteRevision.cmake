# cmake -D SOURCE_DIR=... -D OUTPUT=... -P WriteRevision.cmake: writes the
# short git commit of SOURCE_DIR as precisiondvr/_revision.py (REVISION = ""
# outside a git checkout), touching the file only when it changes. The
# installed package thus names the commit it was built from without running
# git, or knowing where the checkout was.
set(revision "")
find_package(Git QUIET)
if (GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --short HEAD
    OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE status)
  if (NOT status EQUAL 0)
    set(revision "")
  endif ()
endif ()
set(content "# Generated at build time (Python/WriteRevision.cmake): the commit built.\nREVISION = '${revision}'\n")
set(old "")
if (EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif ()
if (NOT old STREQUAL content)
  file(WRITE "${OUTPUT}" "${content}")
endif ()
