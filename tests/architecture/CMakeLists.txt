# The build enforces the arrows of docs/ARCHITECTURE.md: a module's include path reaches only the
# modules it uses. Each check compiles one include with one module's include path
# (cmake/check_include.cmake); every forbidden include has an allowed one beside it, so a check
# cannot pass because the include path is broken.
function(ssl_check_include module header expect)
  string(MAKE_C_IDENTIFIER "${module}_${header}" name)
  # What the module's compiler sees of lib/: its include root and those of the modules it uses,
  # transitively (the target's interface include directories).
  set(includes "$<JOIN:$<TARGET_PROPERTY:ssl_${module},INTERFACE_INCLUDE_DIRECTORIES>,|>")
  add_test(NAME architecture:${module}_${expect}_${name}
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
            "-DINCLUDES=${includes}"
            -DHEADER=${header} -DEXPECT=${expect} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work_${name}
            -P ${PROJECT_SOURCE_DIR}/cmake/check_include.cmake
    WORKING_DIRECTORY ${SSL_TEST_TMPDIR})
  set_tests_properties(architecture:${module}_${expect}_${name} PROPERTIES ${SSL_TEST_PROPERTIES})
endfunction()

ssl_check_include(core ssltool/core/vec2.hpp compiles)
ssl_check_include(core ssltool/model/ball_model.hpp fails)
ssl_check_include(formats ssltool/formats/csv_writer.hpp compiles)
ssl_check_include(formats ssltool/model/ball_model.hpp fails)
ssl_check_include(model ssltool/model/ball_model.hpp compiles)
ssl_check_include(model ssltool/predict/pursuit.hpp fails)
ssl_check_include(predict ssltool/predict/pursuit.hpp compiles)
ssl_check_include(predict ssltool/world/tracker.hpp fails)
ssl_check_include(plot ssltool/plot/figure.hpp compiles)
ssl_check_include(plot ssltool/predict/possession.hpp fails)
ssl_check_include(protocol ssltool/protocol/league_packets.hpp compiles)
ssl_check_include(protocol ssltool/world/tracker.hpp fails)
ssl_check_include(logfile ssltool/logfile/log_summary.hpp compiles)
ssl_check_include(logfile proto/ssl_vision_wrapper.pb.h fails)
ssl_check_include(logfile ssltool/pipeline/log_world.hpp fails)
ssl_check_include(world ssltool/world/tracker.hpp compiles)
ssl_check_include(world ssltool/protocol/league_packets.hpp fails)
ssl_check_include(sim ssltool/sim/camera_model.hpp compiles)
ssl_check_include(sim ssltool/world/tracker.hpp fails)
ssl_check_include(pipeline ssltool/pipeline/log_world.hpp compiles)
ssl_check_include(pipeline ssltool/predict/possession.hpp fails)
ssl_check_include(dribbler ssltool/dribbler/sweep.hpp compiles)
ssl_check_include(dribbler ssltool/plot/figure.hpp fails)
ssl_check_include(imu ssltool/imu/trackline_sim.hpp compiles)
ssl_check_include(imu ssltool/logfile/ssl_log.hpp fails)
ssl_check_include(compute ssltool/compute/heatmap.hpp compiles)
ssl_check_include(compute ssltool/net/udp.hpp fails)
# The Lua plays use strategy; strategy (and so match, params and the fuzzers) does not see them.
ssl_check_include(play ssltool/play/lua_play.hpp compiles)
ssl_check_include(play ssltool/match/match.hpp fails)
ssl_check_include(strategy ssltool/play/lua_play.hpp fails)
# Params composes the sections of the modules below it; no module below sees it, so each takes
# only its own sections.
ssl_check_include(params ssltool/params/params.hpp compiles)
ssl_check_include(params ssltool/pipeline/log_world.hpp fails)
ssl_check_include(predict ssltool/params/params.hpp fails)
ssl_check_include(world ssltool/params/params.hpp fails)
ssl_check_include(compute ssltool/params/params.hpp fails)
ssl_check_include(dribbler ssltool/model/ball_params.hpp fails)
ssl_check_include(protocol ssltool/model/ball_params.hpp compiles)
