# Benchmarks: separate executables, never run by ctest (tests check results, benchmarks speed).
find_package(benchmark REQUIRED)
add_executable(model_bench model_bench.cpp)
target_link_libraries(model_bench PRIVATE ssltool::ssltool benchmark::benchmark ssl_warnings)
set_target_properties(model_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

add_executable(predict_bench predict_bench.cpp)
target_link_libraries(predict_bench PRIVATE ssltool::ssltool ssl_warnings)
target_include_directories(predict_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(predict_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

add_executable(heatmap_bench heatmap_bench.cpp)
target_link_libraries(heatmap_bench PRIVATE ssltool::ssltool ssl_warnings)
set_target_properties(heatmap_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

add_executable(dribbler_bench dribbler_bench.cpp)
target_link_libraries(dribbler_bench PRIVATE ssltool::ssltool ssl_warnings)
set_target_properties(dribbler_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

add_executable(possession_bench possession_bench.cpp)
target_link_libraries(possession_bench PRIVATE ssltool::ssltool ssl_warnings)
target_include_directories(possession_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(possession_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

add_executable(tracker_bench tracker_bench.cpp)
target_link_libraries(tracker_bench PRIVATE ssltool::ssltool ssl_warnings)
target_include_directories(tracker_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(tracker_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

add_executable(log_bench log_bench.cpp)
target_link_libraries(log_bench PRIVATE ssltool::ssltool ssl_warnings)
set_target_properties(log_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
