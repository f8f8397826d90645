cmake_minimum_required(VERSION 3.25)
project(ssltool VERSION 0.1.0 LANGUAGES CXX)

# Options (ARCHITECTURE.md): one per optional backend, plus sanitizers and -Werror for CI.
set(SSL_CUDA AUTO CACHE STRING "Build the CUDA compute backend: AUTO (when nvcc is found), ON, OFF")
set_property(CACHE SSL_CUDA PROPERTY STRINGS AUTO ON OFF)
set(SSL_SANITIZE OFF CACHE STRING "Sanitizer build: OFF, address, undefined")
set_property(CACHE SSL_SANITIZE PROPERTY STRINGS OFF address undefined)
option(SSL_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(SSL_BUILD_TESTS "Build the Catch2 tests and benchmarks" ON)
option(SSL_FUZZ "Build only the libFuzzer targets (fuzz/), with clang; scripts/fuzz sets it" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Relative RUNPATHs only: bin/ssltool finds lib/libssltool.so as $ORIGIN/../lib, in the build tree
# and once installed.
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

# Dependencies: Debian packages only, nothing downloaded or vendored.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Protobuf 3.21 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(ZLIB REQUIRED)  # gzip SSL log files (lib/logfile/ssl_log), the figures' PNGs (lib/plot/png_encoder)
find_package(simdjson 3 REQUIRED)  # the JSON Lines batches' parser (lib/core, lib/predict; privately)
find_package(box2d 2.4 REQUIRED)  # the simulator's rigid-body contacts (lib/sim/physics; privately)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)  # flash's keys and signatures (lib/flash; privately)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)  # the Lua plays (lib/play; privately)
if(NOT Protobuf_PROTOC_EXECUTABLE)
  message(FATAL_ERROR "protoc not found: install Debian's protobuf-compiler")
endif()

# CUDA backend: compiled when nvcc is found (AUTO) or required (ON).
set(SSL_HAVE_CUDA OFF)
if(NOT SSL_CUDA STREQUAL "OFF" AND NOT SSL_FUZZ)
  include(CheckLanguage)
  if(NOT CMAKE_CUDA_COMPILER AND EXISTS /usr/local/cuda/bin/nvcc)
    set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
  endif()
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      # Hopper (H100/H200) and a PTX fallback that the driver can JIT for newer cards.
      set(CMAKE_CUDA_ARCHITECTURES 90)
    endif()
    enable_language(CUDA)
    find_package(CUDAToolkit REQUIRED)
    # The device code shares its headers with the host code, which is C++20 (std::span...), and
    # CUDA sources inherit CMAKE_CXX_STANDARD 20. CMake 3.25 knows no C++20 flag for nvcc (nvcc has
    # taken -std=c++20 since CUDA 12), so tell it, once, here.
    if(NOT CMAKE_CUDA20_STANDARD_COMPILE_OPTION)
      set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
      set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
    endif()
    set(CMAKE_CUDA_STANDARD 20)
    set(CMAKE_CUDA_STANDARD_REQUIRED ON)
    set(SSL_HAVE_CUDA ON)
  elseif(SSL_CUDA STREQUAL "ON")
    message(FATAL_ERROR "SSL_CUDA=ON but no CUDA compiler (nvcc) was found")
  endif()
endif()
message(STATUS "ssltool: CUDA backend ${SSL_HAVE_CUDA}, sanitizer ${SSL_SANITIZE}, -Werror ${SSL_WERROR}")

# Warning flags and sanitizers for our own targets only.
add_library(ssl_warnings INTERFACE)
target_compile_options(ssl_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<BOOL:${SSL_WERROR}>>:-Werror>
  $<$<AND:$<COMPILE_LANGUAGE:CUDA>,$<BOOL:${SSL_WERROR}>>:--Werror=all-warnings>)
if(NOT SSL_SANITIZE STREQUAL "OFF")
  if(NOT SSL_SANITIZE MATCHES "^(address|undefined)$")
    message(FATAL_ERROR "SSL_SANITIZE must be OFF, address or undefined, got '${SSL_SANITIZE}'")
  endif()
  target_compile_options(ssl_warnings INTERFACE
    $<$<COMPILE_LANGUAGE:CXX>:-fsanitize=${SSL_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all>)
  target_link_options(ssl_warnings INTERFACE -fsanitize=${SSL_SANITIZE})
endif()

# A fuzzing build is its own configuration: the fuzz targets and the library modules they link
# (lib/ declared as in the main build, built only where a target needs it), nothing else.
if(SSL_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(firmware)
add_subdirectory(lib)
add_subdirectory(cli)

if(SSL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
