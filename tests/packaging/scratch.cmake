# A temp folder of this test's own (tests may run in parallel): <tmp>/forkbench_<tag>_<random>,
# created empty. Sets SCRATCH.
function(forkbench_make_scratch tag)
  if(DEFINED ENV{TMPDIR} AND IS_DIRECTORY "$ENV{TMPDIR}")
    set(tmp "$ENV{TMPDIR}")
  else()
    set(tmp /tmp)
  endif()
  string(RANDOM LENGTH 8 suffix)
  set(dir "${tmp}/forkbench_${tag}_${suffix}")
  file(REMOVE_RECURSE "${dir}")
  file(MAKE_DIRECTORY "${dir}")
  set(SCRATCH "${dir}" PARENT_SCOPE)
endfunction()

# Fails the test with `message` and what the command printed.
function(forkbench_fail message out err)
  message(FATAL_ERROR "${message}\n--- stdout:\n${out}\n--- stderr:\n${err}")
endfunction()
