# libFuzzer targets (issue #7 point 5, issue #15 point 5): every reader of outside input, built with
# clang under AddressSanitizer and UndefinedBehaviorSanitizer. Configured alone (SSL_FUZZ=ON, from
# the top-level CMakeLists.txt): lib/ and firmware/ are declared here as in the main build, with
# the fuzzers' instrumentation, and built only as far as the targets need them; scripts/fuzz drives
# them. One target a reader, fuzz/fuzz_<name>.cpp, seeds in fuzz/corpus/<name>/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SSL_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(SSL_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

# The library code under test (the protocol messages included, so that the fuzzer sees the coverage
# of their parsers): coverage-instrumented, without libFuzzer's main.
add_compile_options(-fsanitize=fuzzer-no-link ${SSL_SANITIZER_FLAGS})
add_subdirectory(${PROJECT_SOURCE_DIR}/firmware ${PROJECT_BINARY_DIR}/firmware EXCLUDE_FROM_ALL)
add_subdirectory(${PROJECT_SOURCE_DIR}/lib ${PROJECT_BINARY_DIR}/lib EXCLUDE_FROM_ALL)

# The modules the targets read with, in one archive: each target links only the objects it uses.
add_library(ssl_fuzz_lib STATIC)
target_link_libraries(ssl_fuzz_lib PUBLIC ssl_core ssl_formats ssl_model ssl_plot ssl_predict ssl_dribbler ssl_imu
                      ssl_world ssl_sim ssl_pass ssl_strategy ssl_params ssl_protocol ssl_net ssl_logfile)
set_target_properties(ssl_fuzz_lib PROPERTIES LINKER_LANGUAGE CXX)

function(ssl_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${SSL_SANITIZER_FLAGS})
  target_link_libraries(${name} PRIVATE ssl_fuzz_lib ssl_proto)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

# Every fuzz/fuzz_<name>.cpp is a target (scripts/fuzz runs them all, each from fuzz/corpus/<name>/).
file(GLOB SSL_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source IN LISTS SSL_FUZZ_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  ssl_add_fuzzer(${name})
endforeach()
