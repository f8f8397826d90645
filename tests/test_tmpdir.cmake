# The ctest fixture around the private temporary directory every test runs in (tests/CMakeLists.txt):
# MODE=setup empties DIR before the first test; MODE=check, after the last, fails listing whatever
# the tests left in DIR (left there to look at; the next setup removes it).
# Usage: cmake -DDIR=<directory> -DMODE=setup|check -P test_tmpdir.cmake
file(GLOB entries LIST_DIRECTORIES true "${DIR}/*" "${DIR}/.*")
if(MODE STREQUAL "setup")
  if(entries)
    file(REMOVE_RECURSE ${entries})
  endif()
  file(MAKE_DIRECTORY "${DIR}")
elseif(MODE STREQUAL "check")
  if(entries)
    list(LENGTH entries n)
    string(REPLACE "${DIR}/" "" names "${entries}")
    string(REPLACE ";" "\n  " names "${names}")
    message(FATAL_ERROR "the tests left ${n} entries in their temporary directory ${DIR}:\n  ${names}")
  endif()
else()
  message(FATAL_ERROR "test_tmpdir.cmake: MODE must be setup or check, not '${MODE}'")
endif()
