# Writes OUT, a header with the source tree's commit (GROUNDHOG_COMMIT: the hash, "+dirty" with uncommitted
# changes, "unknown" outside a git checkout), and touches it only when that changes, so that a build after a
# commit recompiles only what includes it. Run at every build: cmake -DSOURCE_DIR=... -DOUT=... -P this.
execute_process(
  COMMAND git -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
  OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed ERROR_QUIET)
if(failed)
  set(commit "unknown")
else()
  execute_process(
    COMMAND git -C "${SOURCE_DIR}" status --porcelain --untracked-files=no
    OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(changes)
    string(APPEND commit "+dirty")
  endif()
endif()
set(text "#pragma once\n// Generated at build time by cmake/build_commit.cmake.\n#define GROUNDHOG_COMMIT \"${commit}\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
