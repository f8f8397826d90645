# The ssl library: every algorithm of ssltool. Sources listed per module (ARCHITECTURE.md).

# The parameter defaults are compiled in, so the binary needs no data directory at run time.
set(SSL_PARAM_FILES
  ${PROJECT_SOURCE_DIR}/data/params/defaults.json
  ${PROJECT_SOURCE_DIR}/data/params/field-a.json
  ${PROJECT_SOURCE_DIR}/data/params/field-b.json)
# Opponent profiles of `ssltool possession --opponent NAME`, embedded under their file names.
file(GLOB SSL_OPPONENT_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/params/opponents/*.json)
set(SSL_EMBEDDED_HPP ${CMAKE_CURRENT_BINARY_DIR}/generated/core/embedded_params.hpp)
add_custom_command(
  OUTPUT ${SSL_EMBEDDED_HPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SSL_EMBEDDED_HPP} -DDEFAULTS=${PROJECT_SOURCE_DIR}/data/params/defaults.json
          -DFIELD_A=${PROJECT_SOURCE_DIR}/data/params/field-a.json -DFIELD_B=${PROJECT_SOURCE_DIR}/data/params/field-b.json
          -DOPPONENTS_DIR=${PROJECT_SOURCE_DIR}/data/params/opponents
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_params.cmake
  DEPENDS ${SSL_PARAM_FILES} ${SSL_OPPONENT_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_params.cmake
  COMMENT "Embedding data/params/*.json")

add_subdirectory(proto)  # ssl_proto: the league's protobuf messages (lib/proto)

add_library(ssl SHARED
  core/error.cpp
  core/angles.cpp
  core/field.cpp
  core/params.cpp
  core/atomic_file.cpp
  core/world_state.cpp
  model/ball_model.cpp
  model/robot_motion_1d.cpp
  model/robot_motion_2d.cpp
  predict/pursuit.cpp
  predict/possession.cpp
  io/scenario_json.cpp
  io/world_state_json.cpp
  io/possession_json.cpp
  io/possession_timeline.cpp
  io/possession_figure.cpp
  dribbler/contact_model.cpp
  dribbler/sweep.cpp
  io/figure.cpp
  compute/backends.cpp
  compute/grid.cpp
  compute/heatmap.cpp
  imu/yaw_calibration.cpp
  imu/trackline_sim.cpp
  world/robot_filter.cpp
  world/ball_filter.cpp
  world/tracker.cpp
  sim/scripted_scene.cpp
  sim/camera_model.cpp
  sim/sample_log.cpp
  io/imu_csv.cpp
  io/ssl_log.cpp
  io/udp.cpp
  io/league_packets.cpp
  io/log_summary.cpp
  io/log_record.cpp
  io/log_world.cpp
  ${SSL_EMBEDDED_HPP})
add_library(ssl::ssl ALIAS ssl)
target_compile_features(ssl PUBLIC cxx_std_20)
target_include_directories(ssl PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated
  ${PROJECT_SOURCE_DIR}/firmware/include)
target_link_libraries(ssl
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt OpenMP::OpenMP_CXX ssl_proto
  PRIVATE ssl_warnings PkgConfig::CAIRO ZLIB::ZLIB ssl_firmware)
target_compile_definitions(ssl PRIVATE SSL_VERSION="${PROJECT_VERSION}")
if(SSL_HAVE_CUDA)
  # The heatmap kernel runs the SSL_HD headers of core/, model/, predict/ and compute/ on the
  # device (C++20, set at the top level): nvcc must let device code call the constexpr std::
  # functions they use (std::max, std::clamp, std::numeric_limits...), and must not contract a*b+c
  # into FMAs, so that device arithmetic rounds like the host's (g++ on x86-64 contracts nothing)
  # and the CUDA map matches the CPU one.
  target_sources(ssl PRIVATE compute/cuda_device.cu compute/cuda_heatmap.cu)
  target_compile_options(ssl PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr --fmad=false>)
  target_compile_definitions(ssl PRIVATE SSL_HAVE_CUDA=1)
  target_link_libraries(ssl PRIVATE CUDA::cudart)
  set_target_properties(ssl PROPERTIES CUDA_SEPARABLE_COMPILATION OFF)
endif()
