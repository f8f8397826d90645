# libFuzzer targets (issue #7 point 5): the SSL log reader and protocol packet decoding, built with
# clang under AddressSanitizer and UndefinedBehaviorSanitizer. Configured alone (SSL_FUZZ=ON builds
# only lib/protocol/proto and these, from the sources they exercise); scripts/fuzz drives them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SSL_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(SSL_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

set(SSL_FUZZ_LIB_SOURCES
  ${PROJECT_SOURCE_DIR}/lib/core/error.cpp
  ${PROJECT_SOURCE_DIR}/lib/core/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/lib/logfile/ssl_log.cpp
  ${PROJECT_SOURCE_DIR}/lib/logfile/log_summary.cpp
  ${PROJECT_SOURCE_DIR}/lib/protocol/league_packets.cpp)

# The library code under test, compiled once with the fuzzers' instrumentation (but not their main).
add_library(ssl_fuzz_lib STATIC ${SSL_FUZZ_LIB_SOURCES})
# The modules' include roots ("ssltool/MODULE/x.hpp"), as the main build makes them.
include(${PROJECT_SOURCE_DIR}/cmake/ssl_module.cmake)
foreach(module core model protocol logfile)
  ssl_module_include_root(${module} root)
  target_include_directories(ssl_fuzz_lib PUBLIC ${root})
endforeach()
target_compile_options(ssl_fuzz_lib PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                       -fno-omit-frame-pointer -g)
target_link_libraries(ssl_fuzz_lib PUBLIC ssl_proto fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen ZLIB::ZLIB)

function(ssl_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${SSL_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${SSL_FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE ssl_fuzz_lib)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

ssl_add_fuzzer(fuzz_log_reader)
ssl_add_fuzzer(fuzz_packet_decode)
