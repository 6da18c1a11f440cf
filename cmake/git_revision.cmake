# Writes OUT (a header defining FORKBENCH_GIT_REVISION) from the source tree's git HEAD, at
# every build, and touches it only when the revision changed: the report's title page and
# run.json then name the commit actually built, not the one CMake was configured at.
# "-dirty" marks a tree with uncommitted changes to tracked files.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE revision
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                RESULT_VARIABLE failed)
if(failed OR NOT revision)
  set(revision "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD --
                  WORKING_DIRECTORY ${SOURCE_DIR}
                  RESULT_VARIABLE dirty ERROR_QUIET)
  if(dirty)
    set(revision "${revision}-dirty")
  endif()
endif()
set(content "#pragma once\n// Generated at build time by cmake/git_revision.cmake.\n#define FORKBENCH_GIT_REVISION \"${revision}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${content}")
  file(WRITE ${OUT} "${content}")
endif()
