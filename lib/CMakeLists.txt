# The ssltool library: every algorithm of ssltool, one object library a module (cmake/ssl_module.cmake),
# each linking only the modules it may use (docs/ARCHITECTURE.md, "Dependencies point one way"), and
# one shared library, libssltool.so, that aggregates them. Modules are declared in dependency order.
include(${PROJECT_SOURCE_DIR}/cmake/ssl_module.cmake)

# Each module's parameter files are compiled into it, so the binary needs no data directory at run
# time: ssl_embed_params(MODULE [kName=data/params/FILE.json ...] [OPPONENTS]) writes
# ssltool/MODULE/embedded_params.hpp (cmake/embed_params.cmake) on an include path of that module
# alone. OPPONENTS adds the opponent profiles of `ssltool possession --opponent NAME`
# (data/params/opponents/*.json, embedded under their file names).
file(GLOB SSL_OPPONENT_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/params/opponents/*.json)
function(ssl_embed_params module)
  cmake_parse_arguments(E "OPPONENTS" "" "" ${ARGN})
  set(root ${CMAKE_CURRENT_BINARY_DIR}/generated/${module})
  set(out ${root}/ssltool/${module}/embedded_params.hpp)
  set(entries "")
  set(depends ${PROJECT_SOURCE_DIR}/cmake/embed_params.cmake)
  foreach(entry IN LISTS E_UNPARSED_ARGUMENTS)
    string(REGEX REPLACE "^([A-Za-z0-9_]+)=(.*)$" "\\1=${PROJECT_SOURCE_DIR}/\\2" entry ${entry})
    string(REGEX REPLACE "^[A-Za-z0-9_]+=" "" file ${entry})
    list(APPEND entries ${entry})
    list(APPEND depends ${file})
  endforeach()
  string(REPLACE ";" "|" entries "${entries}")
  set(opponents "")
  if(E_OPPONENTS)
    set(opponents -DOPPONENTS_DIR=${PROJECT_SOURCE_DIR}/data/params/opponents)
    list(APPEND depends ${SSL_OPPONENT_FILES})
  endif()
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} "-DENTRIES=${entries}" ${opponents}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_params.cmake
    DEPENDS ${depends}
    COMMENT "Embedding the parameter files of ${module}"
    VERBATIM)
  target_sources(ssl_${module} PRIVATE ${out})
  target_include_directories(ssl_${module} PRIVATE ${root})
endfunction()

add_subdirectory(protocol/proto)  # ssl_proto: the league's protobuf messages, for lib/protocol only

# simdjson parses the JSON Lines batches (core/simdjson_view.hpp), privately here and in formats and
# predict: no public header includes it.
ssl_module(core
  SOURCES error.cpp angles.cpp field.cpp bounds.cpp json_text.cpp text_file.cpp param_section.cpp field_params.cpp
          atomic_file.cpp world_state.cpp world_state_json.cpp json_string.cpp detection_json.cpp
  LINK Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt OpenMP::OpenMP_CXX
  PRIVATE_LINK simdjson::simdjson)
ssl_embed_params(core kFieldAJson=data/params/field-a.json kFieldBJson=data/params/field-b.json)

# JSON Lines in and out, CSV out: the one reader and writer of each, for every subcommand (simdjson
# checks the lines' UTF-8).
ssl_module(formats SOURCES text_input.cpp text_output.cpp json_lines.cpp csv_writer.cpp USES core
  PRIVATE_LINK simdjson::simdjson)
ssl_module(model SOURCES ball_params.cpp robot_params.cpp ball_model.cpp robot_motion_1d.cpp robot_motion_2d.cpp
  USES core)
ssl_embed_params(model kBallParamsJson=data/params/ball.json kRobotParamsJson=data/params/robot.json)
ssl_module(plot SOURCES figure.cpp png_encoder.cpp USES core PRIVATE_LINK PkgConfig::CAIRO ZLIB::ZLIB)
ssl_module(predict
  SOURCES pursuit_params.cpp possession_params.cpp pursuit.cpp possession.cpp scenario_json.cpp
          possession_json.cpp possession_timeline.cpp possession_figure.cpp
  USES model plot formats PRIVATE_LINK simdjson::simdjson)
ssl_embed_params(predict kPursuitParamsJson=data/params/pursuit.json
                 kPossessionParamsJson=data/params/possession.json OPPONENTS)
# The pass, shot and dribble point fields' cells, context and direct check (issue #18); compute runs
# them on its backends.
ssl_module(pass SOURCES pass_params.cpp pass_context.cpp direct_kick.cpp USES model)
ssl_embed_params(pass kPassParamsJson=data/params/pass.json)
ssl_module(compute SOURCES backends.cpp grid.cpp heatmap.cpp heatmap_files.cpp pass_field.cpp pass_best_points.cpp
  pass_planner.cpp USES predict pass)
target_compile_definitions(ssl_compute PRIVATE SSL_VERSION="${PROJECT_VERSION}")  # build info of --version
ssl_module(dribbler SOURCES dribbler_params.cpp contact_model.cpp sweep.cpp USES core)
ssl_embed_params(dribbler kDribblerParamsJson=data/params/dribbler.json)
# The trackline experiment runs the firmware's own angle planner and velocity PID (host-built).
ssl_module(imu SOURCES trackline_params.cpp yaw_calibration.cpp trackline_sim.cpp imu_csv.cpp USES core formats
  PRIVATE_LINK ssl_firmware)
ssl_embed_params(imu kTracklineParamsJson=data/params/trackline.json)
# The geometry packet carries the ball model's parameters (model/ball_params.hpp).
ssl_module(protocol SOURCES league_packets.cpp simulator_packets.cpp USES model PRIVATE_LINK ssl_proto)
ssl_module(net SOURCES udp.cpp USES core)
# log record writes what net receives into a log file.
ssl_module(logfile SOURCES ssl_log.cpp log_summary.cpp log_record.cpp USES protocol net PRIVATE_LINK ZLIB::ZLIB)
ssl_module(world SOURCES tracker_params.cpp robot_filter.cpp ball_filter.cpp tracker.cpp USES model)
ssl_embed_params(world kTrackerParamsJson=data/params/tracker.json)
# The physics runs on Box2D (sim/physics.cpp), privately: no public header includes it.
ssl_module(sim SOURCES camera_model.cpp sim_params.cpp physics.cpp referee_params.cpp referee.cpp simulation.cpp
  sim_script_json.cpp sim_figure.cpp wheel_kinematics.cpp sim_server.cpp
  USES model protocol net plot PRIVATE_LINK box2d::box2d)
ssl_embed_params(sim kSimParamsJson=data/params/sim.json kRefereeParamsJson=data/params/referee.json)
ssl_module(pipeline SOURCES log_world.cpp capture_steps.cpp capture_time_check.cpp USES logfile net protocol world sim)
ssl_module(synth SOURCES scripted_scene.cpp sample_log.cpp USES model imu sim protocol logfile)
# The strategy (issue #19): the ssltool AI in the paper's layers, the baselines, the role matching.
ssl_module(strategy SOURCES assignment.cpp role_assignment.cpp baseline_ai.cpp strategy_params.cpp game_state.cpp
  motion.cpp roles.cpp skills.cpp ssltool_ai.cpp USES model pass)
ssl_embed_params(strategy kStrategyParamsJson=data/params/strategy.json)
# A team's AI as a Lua 5.4 play calling the skills of strategy (issue #19), on the Lua C API, privately:
# strategy, and the fuzz build, stay free of Lua.
ssl_module(play SOURCES lua_play.cpp USES strategy pass PRIVATE_LINK PkgConfig::LUA)
# A match on the built-in simulator: the simulation, a tracker a team, the teams' AIs.
ssl_module(match SOURCES match.cpp match_series.cpp match_figure.cpp USES sim world strategy protocol predict plot)
# The host side of flashing (issue #21): so far the keys and signatures, on libsodium.
ssl_module(flash SOURCES signing.cpp USES core PRIVATE_LINK PkgConfig::SODIUM)
# The composition root of the parameters: Params, made of the sections the modules declare.
ssl_module(params SOURCES params.cpp USES model predict pass dribbler imu world sim strategy)

if(SSL_HAVE_CUDA)
  # The heatmap and pass field kernels run the SSL_HD headers of core/, model/, predict/, pass/ and compute/ on the
  # device (C++20, set at the top level): nvcc must let device code call the constexpr std::
  # functions they use (std::max, std::clamp, std::numeric_limits...), and must not contract a*b+c
  # into FMAs, so that device arithmetic rounds like the host's (g++ on x86-64 contracts nothing)
  # and the CUDA map matches the CPU one.
  target_sources(ssl_compute PRIVATE compute/cuda_device.cu compute/cuda_heatmap.cu compute/cuda_pass.cu)
  target_compile_options(ssl_compute PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr --fmad=false>)
  target_compile_definitions(ssl_compute PRIVATE SSL_HAVE_CUDA=1)
  target_link_libraries(ssl_compute PRIVATE CUDA::cudart)
  set_target_properties(ssl_compute PROPERTIES CUDA_SEPARABLE_COMPILATION OFF)
endif()

# The shared library: named after the project (OpenSSL owns libssl). bin/ssltool finds it as
# $ORIGIN/../lib, in the build tree and once installed (cmake --install: bin/ and lib/ under the
# prefix); the library's own RUNPATH names only dependencies outside the build tree (CUDA's).
get_property(SSL_MODULE_TARGETS GLOBAL PROPERTY SSL_MODULE_TARGETS)
add_library(ssltool_lib SHARED)
add_library(ssltool::ssltool ALIAS ssltool_lib)
target_link_libraries(ssltool_lib PUBLIC ${SSL_MODULE_TARGETS})
set_target_properties(ssltool_lib PROPERTIES OUTPUT_NAME ssltool
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LINKER_LANGUAGE CXX INSTALL_RPATH_USE_LINK_PATH ON)
target_link_libraries(ssltool_lib PRIVATE ssl_warnings)
install(TARGETS ssltool_lib LIBRARY DESTINATION lib)
