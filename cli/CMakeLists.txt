add_executable(ssltool
  main.cpp
  commands.cpp
  options.cpp
  progress.cpp
  stop_signal.cpp
  cmd_predict.cpp
  cmd_heatmap.cpp
  cmd_possession.cpp
  cmd_dribbler_sim.cpp
  cmd_imu_calib.cpp
  cmd_run_ai.cpp
  cmd_flash.cpp
  cmd_sim.cpp
  log/log.cpp
  log/info.cpp
  log/cut.cpp
  log/index.cpp
  log/record.cpp
  log/export.cpp
  log/generate.cpp)
target_include_directories(ssltool PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ssltool PRIVATE ssltool::ssltool CLI11::CLI11 ssl_warnings)
set_target_properties(ssltool PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
  BUILD_RPATH "$ORIGIN/../lib" INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS ssltool RUNTIME DESTINATION bin)
