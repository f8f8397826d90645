# One check of the module boundaries (tests/architecture): compiles a source that includes HEADER
# with the include path of one module and expects EXPECT (compiles | fails). Run with cmake -P:
#   -DCXX=compiler -DINCLUDES="dir|dir..." -DHEADER=ssltool/world/tracker.hpp -DEXPECT=fails -DWORK=dir
file(MAKE_DIRECTORY ${WORK})
string(REPLACE "|" ";" INCLUDES "${INCLUDES}")
string(MAKE_C_IDENTIFIER "${HEADER}" stem)
set(source ${WORK}/${stem}.cpp)
file(WRITE ${source} "#include \"${HEADER}\"\nint main() { return 0; }\n")
set(flags "")
foreach(dir IN LISTS INCLUDES)
  list(APPEND flags -I${dir})
endforeach()
execute_process(COMMAND ${CXX} -std=c++20 -fsyntax-only ${flags} -isystem /usr/include/eigen3 ${source}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE_RECURSE ${WORK})
if(EXPECT STREQUAL "compiles" AND NOT rc EQUAL 0)
  message(FATAL_ERROR "expected ${HEADER} to compile with this module's include path:\n${err}")
elseif(EXPECT STREQUAL "fails")
  if(rc EQUAL 0)
    message(FATAL_ERROR "${HEADER} compiled with this module's include path: the arrow is not enforced")
  elseif(NOT err MATCHES "No such file or directory")
    message(FATAL_ERROR "${HEADER} failed for another reason than a missing include:\n${err}")
  endif()
endif()
