// ssltool sim: the built-in simulator offline: a placement and timed robot commands in, an SSL log
// (vision + referee, as a team's receiver would record it) and the truth out (lib/sim/simulation.hpp).
#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/atomic_file.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/plot/figure.hpp"
#include "ssltool/sim/sim_figure.hpp"
#include "ssltool/sim/sim_script_json.hpp"
#include "ssltool/sim/simulation.hpp"

namespace ssl::cli {
namespace {

struct Options {
  std::string place;
  std::string commands;
  double duration = 10;
  std::uint64_t seed = 1;
  std::string referee = "off";
  std::string log;
  std::string truth;
  std::string plot;
  bool json = false;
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
JSON fields (--json): duration [s], captures (camera frames taken), vision_messages (received),
  geometry_packets, referee_messages, commands (applied), referee (on: true), and with the referee
  score {yellow, blue}, fouls {yellow, blue}, stage, command (at the end).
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

/// Writes the log and the truth file as the simulation hands them out.
class FileSink final : public SimulationSink {
 public:
  /// keep_states: the states for --plot, one every `keep_interval_s` of simulated time at most.
  FileSink(const std::string& log_path, const std::string& truth_path, bool keep_states, double keep_interval_s)
      : keep_states_(keep_states), keep_interval_s_(keep_interval_s) {
    if (!log_path.empty()) log_.emplace(log_path, LogWriteMode::kAtomic);
    if (!truth_path.empty()) truth_ = std::make_unique<AtomicFile>(truth_path);
  }
  void message(const SimMessage& m) override {
    if (!log_) return;
    LogMessage out;
    out.timestamp_ns = kSimEpoch_ns + static_cast<std::int64_t>(std::llround(m.t_receive * 1e9));
    out.type = static_cast<std::int32_t>(m.type == SimMessage::Type::kReferee ? LogMessageType::kReferee
                                                                               : LogMessageType::kVision2014);
    out.payload = m.payload;
    log_->write(out);
  }
  void truth(const SimTruth& t) override {
    if (keep_states_ && (states_.empty() || t.state.t >= states_.back().t + keep_interval_s_)) states_.push_back(t.state);
    if (!truth_) return;
    nlohmann::json j = toJson(t.state);
    if (j.contains("ball") && j["ball"].is_object()) j["ball"]["z"] = t.ball.z;
    line_ = j.dump();
    line_ += '\n';
    truth_->write(line_);
  }
  void commit() {
    if (log_) log_->close();
    if (truth_) truth_->commit();
  }
  const std::vector<WorldState>& states() const { return states_; }

 private:
  std::optional<LogWriter> log_;
  std::unique_ptr<AtomicFile> truth_;
  std::string line_;
  bool keep_states_ = false;
  double keep_interval_s_ = 0;
  std::vector<WorldState> states_;
};

void run(const Options& o, const Context& ctx) {
  const Params& params = ctx.params;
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
  if (o.referee == "on") config.referee = params.referee;
  config.duration = o.duration;

  if (!o.plot.empty() && !figureFormatOf(o.plot)) {
    throw InputError(fmt::format("--plot {}: expected a .png or .svg file name", o.plot));
  }
  // The figure's paths: a state every 50 ms, and no more than kMaxPlottedStates of them on long runs.
  constexpr double kPlotInterval_s = 0.05;
  constexpr double kMaxPlottedStates = 4000;
  FileSink sink(o.log, o.truth, !o.plot.empty(), std::max(kPlotInterval_s, o.duration / kMaxPlottedStates));
  ProgressLine progress(ProgressLine::Finish::kErase, {std::chrono::milliseconds(500), std::chrono::milliseconds(100)});
  const SimulationSummary summary = runSimulation(config, placement, commands, sink, [&](double t) {
    if (progress.due()) progress.draw(fmt::format("sim: {:.1f} / {:.1f} s", t, o.duration));
  });
  progress.finish();
  if (!o.plot.empty() && !sink.states().empty()) {
    writeSimPathsFigure(params.field, sink.states(), fmt::format("ssltool sim: {:.1f} s, seed {}", o.duration, o.seed),
                        o.plot);
  }
  sink.commit();
  if (o.json) {
    fmt::print("{}\n", summaryJson(summary).dump());
  } else {
    fmt::print("{}\n", summaryText(summary));
  }
}

}  // namespace

Runner attachSim(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("--place", o->place, "Where the ball and the robots start (JSON); default: kick-off formation");
  app.add_option("--commands", o->commands, "Timed robot commands (JSON Lines)");
  // Its range, (0, 3600] s, is runSimulation's to check (lib/sim/simulation.hpp).
  app.add_option("--duration", o->duration, "Seconds to simulate, in (0, 3600]")
      ->transform(numberIn<double>(kAnyNumber))
      ->capture_default_str();
  app.add_option("--seed", o->seed, "The camera model's seed")
      ->transform(numberIn<std::uint64_t>(kAnyNumber))
      ->capture_default_str();
  app.add_option("--referee", o->referee, "on: the built-in referee (rules, referee messages) | off: physics only")
      ->check(oneOf({"on", "off"}))
      ->capture_default_str();
  app.add_option("--log", o->log, "The SSL log to write (gzip when it ends in .gz)");
  app.add_option("--truth", o->truth, "The true states to write (JSON Lines)");
  app.add_option("--plot", o->plot, "A figure of the ball's and the robots' paths (.png or .svg)");
  app.add_flag("--json", o->json, "Print the summary as JSON");
  app.footer(kFooter);
  return [o](const Context& ctx) { run(*o, ctx); };
}

}  // namespace ssl::cli
