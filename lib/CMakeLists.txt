# The ssltool library: every algorithm of ssltool, one object library a module (cmake/ssl_module.cmake),
# each linking only the modules it may use (docs/ARCHITECTURE.md, "Dependencies point one way"), and
# one shared library, libssltool.so, that aggregates them. Modules are declared in dependency order.
include(${PROJECT_SOURCE_DIR}/cmake/ssl_module.cmake)

# The parameter defaults are compiled in, so the binary needs no data directory at run time.
set(SSL_PARAM_FILES
  ${PROJECT_SOURCE_DIR}/data/params/defaults.json
  ${PROJECT_SOURCE_DIR}/data/params/field-a.json
  ${PROJECT_SOURCE_DIR}/data/params/field-b.json)
# Opponent profiles of `ssltool possession --opponent NAME`, embedded under their file names.
file(GLOB SSL_OPPONENT_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/params/opponents/*.json)
set(SSL_GENERATED_ROOT ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(SSL_EMBEDDED_HPP ${SSL_GENERATED_ROOT}/ssltool/core/embedded_params.hpp)
add_custom_command(
  OUTPUT ${SSL_EMBEDDED_HPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SSL_EMBEDDED_HPP} -DDEFAULTS=${PROJECT_SOURCE_DIR}/data/params/defaults.json
          -DFIELD_A=${PROJECT_SOURCE_DIR}/data/params/field-a.json -DFIELD_B=${PROJECT_SOURCE_DIR}/data/params/field-b.json
          -DOPPONENTS_DIR=${PROJECT_SOURCE_DIR}/data/params/opponents
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_params.cmake
  DEPENDS ${SSL_PARAM_FILES} ${SSL_OPPONENT_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_params.cmake
  COMMENT "Embedding data/params/*.json")

add_subdirectory(protocol/proto)  # ssl_proto: the league's protobuf messages, for lib/protocol only

ssl_module(core
  SOURCES error.cpp angles.cpp field.cpp params.cpp atomic_file.cpp world_state.cpp world_state_json.cpp
          ${SSL_EMBEDDED_HPP}
  LINK Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt OpenMP::OpenMP_CXX)
target_include_directories(ssl_core PUBLIC $<BUILD_INTERFACE:${SSL_GENERATED_ROOT}>)

# JSON Lines in and out, CSV out: the one reader and writer of each, for every subcommand.
ssl_module(formats SOURCES text_input.cpp text_output.cpp json_lines.cpp csv_writer.cpp USES core)
ssl_module(model SOURCES ball_model.cpp robot_motion_1d.cpp robot_motion_2d.cpp USES core)
ssl_module(plot SOURCES figure.cpp USES core PRIVATE_LINK PkgConfig::CAIRO)
ssl_module(predict
  SOURCES pursuit.cpp possession.cpp scenario_json.cpp possession_json.cpp possession_timeline.cpp
          possession_figure.cpp
  USES model plot formats)
ssl_module(compute SOURCES backends.cpp grid.cpp heatmap.cpp USES predict)
target_compile_definitions(ssl_compute PRIVATE SSL_VERSION="${PROJECT_VERSION}")  # build info of --version
ssl_module(dribbler SOURCES contact_model.cpp sweep.cpp USES core)
# The trackline experiment runs the firmware's own angle planner and velocity PID (host-built).
ssl_module(imu SOURCES yaw_calibration.cpp trackline_sim.cpp imu_csv.cpp USES core formats PRIVATE_LINK ssl_firmware)
ssl_module(protocol SOURCES league_packets.cpp USES core PRIVATE_LINK ssl_proto)
ssl_module(net SOURCES udp.cpp USES core)
# log record writes what net receives into a log file.
ssl_module(logfile SOURCES ssl_log.cpp log_summary.cpp log_record.cpp USES protocol net PRIVATE_LINK ZLIB::ZLIB)
ssl_module(world SOURCES robot_filter.cpp ball_filter.cpp tracker.cpp USES model)
ssl_module(sim SOURCES camera_model.cpp USES model protocol net)
ssl_module(pipeline SOURCES log_world.cpp USES logfile net protocol world sim)
ssl_module(synth SOURCES scripted_scene.cpp sample_log.cpp USES model imu sim protocol logfile)

if(SSL_HAVE_CUDA)
  # The heatmap kernel runs the SSL_HD headers of core/, model/, predict/ and compute/ on the
  # device (C++20, set at the top level): nvcc must let device code call the constexpr std::
  # functions they use (std::max, std::clamp, std::numeric_limits...), and must not contract a*b+c
  # into FMAs, so that device arithmetic rounds like the host's (g++ on x86-64 contracts nothing)
  # and the CUDA map matches the CPU one.
  target_sources(ssl_compute PRIVATE compute/cuda_device.cu compute/cuda_heatmap.cu)
  target_compile_options(ssl_compute PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr --fmad=false>)
  target_compile_definitions(ssl_compute PRIVATE SSL_HAVE_CUDA=1)
  target_link_libraries(ssl_compute PRIVATE CUDA::cudart)
  set_target_properties(ssl_compute PROPERTIES CUDA_SEPARABLE_COMPILATION OFF)
endif()

# The shared library: named after the project (OpenSSL owns libssl), found next to the binary's
# ../lib once installed ($ORIGIN), and in the build tree through the build RUNPATH.
get_property(SSL_MODULE_TARGETS GLOBAL PROPERTY SSL_MODULE_TARGETS)
add_library(ssltool_lib SHARED)
add_library(ssltool::ssltool ALIAS ssltool_lib)
target_link_libraries(ssltool_lib PUBLIC ${SSL_MODULE_TARGETS})
set_target_properties(ssltool_lib PROPERTIES OUTPUT_NAME ssltool
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LINKER_LANGUAGE CXX INSTALL_RPATH "$ORIGIN")
target_link_libraries(ssltool_lib PRIVATE ssl_warnings)
