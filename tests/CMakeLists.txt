find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(ssl_test_main STATIC test_main.cpp)
target_link_libraries(ssl_test_main PUBLIC Catch2::Catch2)

# Under AddressSanitizer, fontconfig's process-lifetime caches are not leaks of ours.
set(SSL_TEST_ENVIRONMENT "")
if(SSL_SANITIZE STREQUAL "address")
  set(SSL_TEST_ENVIRONMENT ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()

# Every test runs in a private temporary directory, as TMPDIR and as its working directory (an
# ssltool child inherits both); support/temp_dir.hpp makes each test's own folder there. A fixture
# empties it before the first test, and its check fails after the last when anything is left.
set(SSL_TEST_TMPDIR ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${SSL_TEST_TMPDIR})  # catch_discover_tests lists the tests in it at build time
# ... and again before each test executable is linked, should it have been removed since.
function(ssl_test_needs_tmpdir target)
  add_custom_command(TARGET ${target} PRE_LINK COMMAND ${CMAKE_COMMAND} -E make_directory ${SSL_TEST_TMPDIR})
endfunction()
foreach(mode setup check)
  add_test(NAME tmpdir:${mode} COMMAND ${CMAKE_COMMAND} -DDIR=${SSL_TEST_TMPDIR} -DMODE=${mode}
                                       -P ${CMAKE_CURRENT_SOURCE_DIR}/test_tmpdir.cmake)
endforeach()
set_tests_properties(tmpdir:setup PROPERTIES FIXTURES_SETUP ssl_tmpdir)
set_tests_properties(tmpdir:check PROPERTIES FIXTURES_CLEANUP ssl_tmpdir)
set(SSL_TEST_PROPERTIES ENVIRONMENT_MODIFICATION TMPDIR=set:${SSL_TEST_TMPDIR} FIXTURES_REQUIRED ssl_tmpdir)

# One executable per library module, one ctest test per TEST_CASE (catch_discover_tests).
function(ssl_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ssltool::ssltool ssl_test_main ssl_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  ssl_test_needs_tmpdir(${name})
  target_compile_definitions(${name} PRIVATE SSLTOOL_BINARY="$<TARGET_FILE:ssltool>"
                                             SSL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}:" WORKING_DIRECTORY ${SSL_TEST_TMPDIR}
                       PROPERTIES TIMEOUT 120 ${SSL_TEST_PROPERTIES} ${SSL_TEST_ENVIRONMENT})
endfunction()

ssl_add_test(core_test core/error_test.cpp core/angles_test.cpp core/field_test.cpp core/bounds_test.cpp core/json_text_test.cpp
             core/text_file_test.cpp core/param_section_test.cpp core/field_params_test.cpp core/atomic_file_test.cpp
             core/world_state_test.cpp core/world_state_json_test.cpp core/json_vec2_test.cpp
             core/parallel_for_test.cpp core/json_number_test.cpp core/json_string_test.cpp
             core/detection_json_test.cpp)
ssl_add_test(formats_test formats/text_input_test.cpp formats/text_output_test.cpp formats/json_lines_test.cpp
             formats/csv_writer_test.cpp formats/pipelined_lines_test.cpp)
ssl_add_test(model_test model/ball_params_test.cpp model/robot_params_test.cpp model/ball_model_test.cpp
             model/robot_motion_1d_test.cpp model/robot_motion_2d_test.cpp model/robot_motion_2d_reference_test.cpp)
ssl_add_test(predict_test predict/pursuit_params_test.cpp predict/pursuit_test.cpp predict/scenario_json_test.cpp)
ssl_add_test(possession_test predict/possession_params_test.cpp predict/possession_test.cpp predict/possession_timeline_test.cpp
             predict/possession_figure_test.cpp predict/possession_json_test.cpp)
target_link_libraries(possession_test PRIVATE PkgConfig::CAIRO)  # the figure test reads its PNG back
ssl_add_test(possession_cli_test cli/possession_cli_test.cpp support/run_ssltool.cpp)
add_dependencies(possession_cli_test ssltool)
ssl_add_test(plot_test plot/figure_test.cpp plot/png_encoder_test.cpp)
target_link_libraries(plot_test PRIVATE PkgConfig::CAIRO)  # the test reads its PNGs back with cairo
ssl_add_test(net_test net/udp_test.cpp)
# The wire tests write league packets with protoc's classes: the only tests that see *.pb.h.
ssl_add_test(protocol_test protocol/wire_test.cpp protocol/league_packets_test.cpp protocol/simulator_packets_test.cpp)
target_link_libraries(protocol_test PRIVATE ssl_proto)
ssl_add_test(logfile_test logfile/ssl_log_test.cpp logfile/log_summary_test.cpp)
target_link_libraries(logfile_test PRIVATE ssl_proto ZLIB::ZLIB)  # the test gzips bytes of its own
ssl_add_test(compute_test compute/heatmap_test.cpp compute/heatmap_files_test.cpp compute/pass_field_test.cpp
             compute/pass_best_points_test.cpp compute/pass_planner_test.cpp)
ssl_add_test(pass_test pass/pass_params_test.cpp pass/robot_bounds_test.cpp pass/pass_cells_test.cpp pass/direct_kick_test.cpp)
ssl_add_test(dribbler_test dribbler/dribbler_params_test.cpp dribbler/contact_model_test.cpp)
ssl_add_test(imu_test imu/yaw_calibration_test.cpp imu/imu_csv_test.cpp)
ssl_add_test(trackline_test imu/trackline_params_test.cpp imu/trackline_sim_test.cpp)
ssl_add_test(world_test world/tracker_params_test.cpp world/tracker_test.cpp world/ball_filter_test.cpp world/robot_filter_test.cpp world/cv_covariance_test.cpp)
ssl_add_test(flash_test flash/signing_test.cpp)
target_link_libraries(flash_test PRIVATE ssl::firmware)  # the robot's verification, beside the host's signing
ssl_add_test(strategy_test strategy/assignment_test.cpp strategy/ssltool_ai_test.cpp)
ssl_add_test(match_test match/match_test.cpp match/match_figure_test.cpp)
ssl_add_test(play_test play/lua_play_test.cpp)
ssl_add_test(sim_test sim/camera_model_test.cpp sim/physics_test.cpp sim/referee_test.cpp sim/simulation_test.cpp
  sim/sim_script_json_test.cpp sim/wheel_kinematics_test.cpp)
ssl_add_test(params_test params/params_test.cpp)
ssl_add_test(synth_test synth/scripted_scene_test.cpp)
ssl_add_test(cli_test cli/ssltool_test.cpp cli/bounds_cli_test.cpp cli/predict_cli_test.cpp cli/heatmap_cli_test.cpp cli/heatmap_pass_cli_test.cpp cli/dribbler_cli_test.cpp cli/imu_calib_cli_test.cpp cli/options_cli_test.cpp support/run_ssltool.cpp)
add_dependencies(cli_test ssltool)
ssl_add_test(log_cli_test cli/log_cli_test.cpp support/run_ssltool.cpp)
add_dependencies(log_cli_test ssltool)
ssl_add_test(pipeline_test pipeline/log_world_test.cpp pipeline/capture_steps_test.cpp pipeline/capture_time_check_test.cpp)
ssl_add_test(log_export_cli_test cli/log_export_cli_test.cpp cli/log_live_cli_test.cpp support/run_ssltool.cpp)
add_dependencies(log_export_cli_test ssltool)
ssl_add_test(sim_cli_test cli/sim_cli_test.cpp support/run_ssltool.cpp)
add_dependencies(sim_cli_test ssltool)
# The server's loopback test speaks grSim and the simulation protocol as a client: protoc's classes.
ssl_add_test(sim_serve_cli_test cli/sim_serve_cli_test.cpp support/run_ssltool.cpp)
target_link_libraries(sim_serve_cli_test PRIVATE ssl_proto)
add_dependencies(sim_serve_cli_test ssltool)
ssl_add_test(run_ai_cli_test cli/run_ai_cli_test.cpp support/run_ssltool.cpp)
add_dependencies(run_ai_cli_test ssltool)
ssl_add_test(signal_cli_test cli/signal_cli_test.cpp support/run_ssltool.cpp)
add_dependencies(signal_cli_test ssltool)

add_executable(firmware_test firmware/yaw_correction_test.cpp firmware/angle_planner_test.cpp firmware/velocity_pid_test.cpp
  firmware/sha2_test.cpp firmware/ed25519_test.cpp)
target_link_libraries(firmware_test PRIVATE ssl::firmware ssl_test_main ssl_warnings)
ssl_test_needs_tmpdir(firmware_test)
catch_discover_tests(firmware_test TEST_PREFIX "firmware_test:" WORKING_DIRECTORY ${SSL_TEST_TMPDIR}
                     PROPERTIES ${SSL_TEST_PROPERTIES})

add_subdirectory(architecture)
add_subdirectory(install)
add_subdirectory(bench)

# The demo's jobs (scripts/demo.d) with the built binary: scripts/demo must keep working.
add_test(NAME demo_parts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/demo_parts_test.sh $<TARGET_FILE:ssltool>
                                 ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${SSL_TEST_TMPDIR})
set_tests_properties(demo_parts PROPERTIES TIMEOUT 300 ${SSL_TEST_PROPERTIES})
