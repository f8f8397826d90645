// ssltool sim: the built-in simulator offline: a placement and timed robot commands in, an SSL log
// (vision + referee, as a team's receiver would record it) and the truth out (lib/sim/simulation.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "cli/sim_file_sink.hpp"
#include "cli/stop_signal.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/atomic_file.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/plot/figure.hpp"
#include "ssltool/sim/sim_figure.hpp"
#include "ssltool/sim/sim_script_json.hpp"
#include "ssltool/sim/sim_server.hpp"
#include "ssltool/sim/simulation.hpp"

namespace ssl::cli {
namespace {

struct Options {
  std::string place;
  std::string commands;
  double duration = 10;
  CLI::Option* duration_option = nullptr;
  std::uint64_t seed = 1;
  std::string referee = "off";
  std::string log;
  std::string truth;
  std::string plot;
  bool json = false;
  // --serve
  bool serve = false;
  bool realtime = false;
  double speed = 1;
  std::string vision = "224.5.23.2:10020";
  std::string grsim_port = "20011";
  std::string status_ports = "30011,30012";
  std::string control_port = "10300";
  std::string blue_port = "10301";
  std::string yellow_port = "10302";
  std::vector<CLI::Option*> serve_only;
};

constexpr const char* kFooter = R"(The scene: --place FILE.json
  {"ball": {"pos": [x, y], "vel": [vx, vy]}, "robots": [{"team": "blue", "id": 0, "pos": [x, y], "orientation": rad}]}
  without it both teams in kick-off formation (11 a team on Division A's field, 6 on B's; ids 0..,
  0 the goalkeeper; blue defends -x) and the ball at the centre.
Commands: --commands FILE.jsonl, one a line, each holding until the next for that robot, times
  non-decreasing: {"t": s, "team": "blue", "id": 0, "vel_local": [forward, left, angular]} or
  "vel_global": [vx, vy, angular]; optional "kick": {"speed": m/s, "chip": bool}, "dribbler": bool.
Outputs (written whole or not at all):
  --log OUT.log[.gz]  vision (4 cameras, 2 x 2 at 75 Hz, the camera model's noise and faults; the
                      geometry with both ball models every 3 s) and, with --referee on, the built-in
                      referee's messages (every 0.1 s and at each command change); `ssltool log info`
                      and `log export` read it. Receive time stamps from 2024-07-03 09:46:40 UTC = t 0.
  --truth OUT.jsonl   the true state at every camera capture, in `log export`'s world-state schema
                      plus "z" in "ball" (its bottom's height, m) and "referee" with --referee on
  --plot OUT.png|svg  the field with the ball's and the robots' paths over the run
Serving (--serve): the same simulator for other software, on the league's ports, in real time
  (--realtime, the default) or at --speed X (0.001 to 10000), until Ctrl-C or SIGTERM (exit 0) or --duration;
  a robot without a command for sim.command_timeout (0.1 s) stops:
  grSim_Packet (commands, replacement) on --grsim-port 20011, Robots_Status back to the sender on
  --status-ports 30011,30012 (blue, yellow); the simulation protocol's SimulatorCommand on
  --control-port 10300 and RobotControl on --blue-port 10301 / --yellow-port 10302, answered to the
  sender; vision to --vision 224.5.23.2:10020 (grSim's; unicast too); with --referee on the built-in
  referee's messages to 224.5.23.1:10003, or --referee ADDR:PORT[@IFACE] to name the group. Ports take
  PORT or ADDR:PORT (the address to bind; default every local one). --log, --truth and --plot
  record what was served. Refused packets are noted on stderr (the first 20).
JSON fields (--json): duration [s], captures (camera frames taken), vision_messages (received),
  geometry_packets, referee_messages, commands (applied), referee (on: true), and with the referee
  score {yellow, blue}, fouls {yellow, blue}, stage, command (at the end); serving, also served
  {grsim_packets, control_packets, robot_control_packets, malformed_packets, refused_items, replies,
  expired_commands (robots stopped by sim.command_timeout), send_errors, max_late_s, dropped_s (simulated
  time skipped where the simulation could not keep up with --speed)}.
The same inputs and --seed give the same bytes. Units: m, s, rad, field frame.)";

std::string summaryText(const SimulationSummary& s) {
  std::string text = fmt::format(
      "simulated {:.3f} s: {} camera frames ({} received, {} with geometry), {} commands applied", s.duration,
      s.captures, s.vision_messages, s.geometry_packets, s.commands);
  if (s.referee) {
    text += fmt::format("\nreferee: {} messages; score yellow {} : {} blue; fouls yellow {}, blue {}; ends in {} {}",
                        s.referee_messages, s.yellow_score, s.blue_score, s.yellow_fouls, s.blue_fouls, s.stage,
                        s.command);
  } else {
    text += "\nreferee: off";
  }
  return text;
}

nlohmann::json summaryJson(const SimulationSummary& s) {
  nlohmann::json j;
  j["duration"] = s.duration;
  j["captures"] = s.captures;
  j["vision_messages"] = s.vision_messages;
  j["geometry_packets"] = s.geometry_packets;
  j["referee_messages"] = s.referee_messages;
  j["commands"] = s.commands;
  j["referee"] = s.referee;
  if (s.referee) {
    j["score"] = {{"yellow", s.yellow_score}, {"blue", s.blue_score}};
    j["fouls"] = {{"yellow", s.yellow_fouls}, {"blue", s.blue_fouls}};
    j["stage"] = s.stage;
    j["command"] = s.command;
  }
  return j;
}


/// The port options: PORT or ADDR:PORT to bind.
UdpEndpoint listenEndpoint(const std::string& text, std::uint16_t port, const char* option) {
  return parseEndpoint(text, UdpEndpoint{"", port, ""}, option);
}

std::pair<std::uint16_t, std::uint16_t> statusPorts(const std::string& text) {
  const std::optional<std::vector<double>> ports = parseNumbers(text, ',', 2);
  auto isPort = [](double p) { return p >= 1 && p <= 65535 && p == std::floor(p); };
  if (!ports || !isPort((*ports)[0]) || !isPort((*ports)[1])) {
    throw InputError(fmt::format("--status-ports: expected two ports BLUE,YELLOW in 1..65535, got '{}'", text));
  }
  return {static_cast<std::uint16_t>((*ports)[0]), static_cast<std::uint16_t>((*ports)[1])};
}

nlohmann::json servedJson(const SimServerStats& s) {
  return {{"grsim_packets", s.grsim_packets},
          {"control_packets", s.control_packets},
          {"robot_control_packets", s.robot_control_packets},
          {"malformed_packets", s.malformed_packets},
          {"refused_items", s.refused_items},
          {"replies", s.replies},
          {"expired_commands", s.expired_commands},
          {"send_errors", s.send_errors},
          {"max_late_s", s.max_late_s},
          {"dropped_s", s.dropped_s}};
}

void run(const Options& o, const Context& ctx) {
  const Params& params = ctx.params;
  if (!o.serve) {
    for (const CLI::Option* option : o.serve_only) {
      if (given(option)) throw InputError(fmt::format("{}: only with --serve", option->get_name()));
    }
    if (o.referee != "on" && o.referee != "off") {
      throw InputError(fmt::format("--referee: expected on or off (an address only with --serve), got \"{}\"", o.referee));
    }
  } else if (!o.commands.empty()) {
    throw InputError("--commands: not with --serve (the robots take their commands from the network)");
  }
  SimPlacement placement = o.place.empty() ? kickoffPlacement(params.field, robotsPerTeam(params.field))
                                           : readPlacementFile(o.place);
  const std::vector<TimedCommand> commands = o.commands.empty() ? std::vector<TimedCommand>{}
                                                                : readCommandsFile(o.commands);
  SimulationConfig config;
  config.sim = params.sim;
  config.robot = params.robot;
  config.ball = params.ball;
  config.field = params.field;
  config.cameras = simCameraConfig(params.field, o.seed);
  if (o.referee != "off") config.referee = params.referee;
  config.duration = o.duration;

  if (!o.plot.empty() && !figureFormatOf(o.plot)) {
    throw InputError(fmt::format("--plot {}: expected a .png or .svg file name", o.plot));
  }
  // The figure's paths: a state every 50 ms, and no more than SimFileSink::kMaxKeptStates of them on long runs.
  constexpr double kPlotInterval_s = 0.05;
  SimFileSink sink(o.log, o.truth, !o.plot.empty(),
                std::max(kPlotInterval_s, o.duration / static_cast<double>(SimFileSink::kMaxKeptStates)));
  ProgressLine progress(ProgressLine::Finish::kErase, {std::chrono::milliseconds(500), std::chrono::milliseconds(100)});
  SimulationSummary summary;
  std::optional<SimServerStats> served;
  if (o.serve) {
    SimServerConfig server;
    server.simulation = config;
    server.speed = o.speed;
    if (given(o.duration_option)) server.duration = o.duration;
    server.ports.grsim = listenEndpoint(o.grsim_port, kGrSimCommandPort, "--grsim-port");
    std::tie(server.ports.grsim_blue_status_port, server.ports.grsim_yellow_status_port) = statusPorts(o.status_ports);
    server.ports.control = listenEndpoint(o.control_port, kSimControlPort, "--control-port");
    server.ports.blue = listenEndpoint(o.blue_port, kSimBluePort, "--blue-port");
    server.ports.yellow = listenEndpoint(o.yellow_port, kSimYellowPort, "--yellow-port");
    server.ports.vision = parseEndpoint(o.vision, kGrSimVisionEndpoint, "--vision");
    if (o.referee != "on" && o.referee != "off") server.ports.referee = parseEndpoint(o.referee, kRefereeEndpoint, "--referee");
    SimServerHooks hooks;
    hooks.also = &sink;
    hooks.on_ready = [&] {
      fmt::print(stderr, "sim: serving: grSim {}, simulation control {}, blue {}, yellow {}; vision to {}{}; {}\n",
                 toString(server.ports.grsim), toString(server.ports.control), toString(server.ports.blue),
                 toString(server.ports.yellow), toString(server.ports.vision),
                 config.referee ? ", referee to " + toString(server.ports.referee) : std::string(),
                 server.duration ? fmt::format("for {} s", *server.duration) : std::string("until Ctrl-C"));
    };
    hooks.on_note = [&](std::string_view note) {
      progress.finish();
      fmt::print(stderr, "ssltool sim: note: {}\n", note);
    };
    hooks.progress = [&](double t) {
      if (progress.due()) progress.draw(fmt::format("sim: serving, {:.1f} s simulated", t));
    };
    StopOnSignal stop;
    served = serveSimulation(server, placement, stop.flag(), hooks);
    summary = served->simulation;
  } else {
    summary = runSimulation(config, placement, commands, sink, [&](double t) {
      if (progress.due()) progress.draw(fmt::format("sim: {:.1f} / {:.1f} s", t, o.duration));
    });
  }
  progress.finish();
  if (!o.plot.empty() && !sink.states().empty()) {
    writeSimPathsFigure(params.field, sink.states(), fmt::format("ssltool sim: {:.1f} s, seed {}", summary.duration, o.seed),
                        o.plot);
  }
  sink.commit();
  if (o.json) {
    nlohmann::json j = summaryJson(summary);
    if (served) j["served"] = servedJson(*served);
    fmt::print("{}\n", j.dump());
  } else {
    fmt::print("{}\n", summaryText(summary));
    if (served) {
      fmt::print("served: {} grSim packets, {} simulator control, {} robot control; {} malformed, {} items refused; "
                 "{} replies; {} commands timed out; messages at most {:.1f} ms late{}\n",
                 served->grsim_packets, served->control_packets, served->robot_control_packets,
                 served->malformed_packets, served->refused_items, served->replies, served->expired_commands,
                 1e3 * served->max_late_s,
                 served->dropped_s > 0 ? fmt::format(", {:.1f} s skipped to keep up", served->dropped_s) : "");
    }
  }
}

}  // namespace

Runner attachSim(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("--place", o->place, "Where the ball and the robots start (JSON); default: kick-off formation");
  app.add_option("--commands", o->commands, "Timed robot commands (JSON Lines)");
  // Its range, (0, 3600] s, is runSimulation's to check (lib/sim/simulation.hpp).
  o->duration_option = app.add_option("--duration", o->duration, "Seconds to simulate, in (0, 3600]; serving: until Ctrl-C unless given")
      ->transform(numberIn<double>(kAnyNumber))
      ->capture_default_str();
  app.add_option("--seed", o->seed, "The camera model's seed")
      ->transform(numberIn<std::uint64_t>(kAnyNumber))
      ->capture_default_str();
  app.add_option("--referee", o->referee,
                 "on: the built-in referee (rules, referee messages) | off: physics only | serving: ADDR:PORT[@IFACE], on, sending there")
      ->capture_default_str();
  app.add_option("--log", o->log, "The SSL log to write (gzip when it ends in .gz)");
  app.add_option("--truth", o->truth, "The true states to write (JSON Lines)");
  app.add_option("--plot", o->plot, "A figure of the ball's and the robots' paths (.png or .svg)");
  app.add_flag("--json", o->json, "Print the summary as JSON");
  app.add_flag("--serve", o->serve, "Serve the league's simulator protocols (grSim, simulation protocol) until Ctrl-C");
  CLI::Option* realtime = app.add_flag("--realtime", o->realtime, "Serving: simulated time runs with the wall clock (the default)");
  o->serve_only.push_back(realtime);
  o->serve_only.push_back(app.add_option("--speed", o->speed, "Serving: simulated seconds per wall second")
                              ->transform(numberIn<double>(kAnyNumber))
                              ->excludes(realtime)
                              ->capture_default_str());
  o->serve_only.push_back(app.add_option("--vision", o->vision, "Serving: where vision goes, ADDR:PORT[@IFACE]")->capture_default_str());
  o->serve_only.push_back(app.add_option("--grsim-port", o->grsim_port, "Serving: grSim commands, [ADDR:]PORT")->capture_default_str());
  o->serve_only.push_back(app.add_option("--status-ports", o->status_ports, "Serving: grSim robot status, BLUE,YELLOW")->capture_default_str());
  o->serve_only.push_back(app.add_option("--control-port", o->control_port, "Serving: SimulatorCommand, [ADDR:]PORT")->capture_default_str());
  o->serve_only.push_back(app.add_option("--blue-port", o->blue_port, "Serving: blue RobotControl, [ADDR:]PORT")->capture_default_str());
  o->serve_only.push_back(app.add_option("--yellow-port", o->yellow_port, "Serving: yellow RobotControl, [ADDR:]PORT")->capture_default_str());
  app.footer(kFooter);
  return [o](const Context& ctx) { run(*o, ctx); };
}

}  // namespace ssl::cli
