# Benchmarks: separate executables on Google Benchmark, never run by ctest (tests check results,
# benchmarks speed). bench_main.hpp holds what they share; support/ the tests' data generators.
find_package(benchmark REQUIRED)

function(ssl_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ssltool::ssltool benchmark::benchmark ssl_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

foreach(name model predict heatmap dribbler possession tracker log batch sim pass)
  ssl_add_benchmark(${name}_bench)
endforeach()
# batch_bench runs the built binary, as a user does (the whole process, input to output).
target_compile_definitions(batch_bench PRIVATE SSLTOOL_BINARY="$<TARGET_FILE:ssltool>")
add_dependencies(batch_bench ssltool)

# Whole processes: the built binary, run as a user runs it (heatmap and log export, issue #15).
ssl_add_benchmark(process_bench)
target_compile_definitions(process_bench PRIVATE SSLTOOL_BINARY="$<TARGET_FILE:ssltool>")
add_dependencies(process_bench ssltool)
