// ssltool run-ai: a match on the built-in simulator with its referee (lib/match/match.hpp), each
// team an AI: the ssltool strategy (lib/strategy/ssltool_ai.hpp), the baselines chaser and idle
// (lib/strategy/baseline_ai.hpp) or a Lua play (lib/play/lua_play.hpp); the report, its series and
// the match figure (lib/match/match_figure.hpp). The league's UDP comes with issue #20.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "cli/sim_file_sink.hpp"
#include "ssltool/core/atomic_file.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/match/match.hpp"
#include "ssltool/match/match_series.hpp"
#include "ssltool/match/match_figure.hpp"
#include "ssltool/play/lua_play.hpp"
#include "ssltool/plot/figure.hpp"
#include "ssltool/strategy/baseline_ai.hpp"
#include "ssltool/strategy/ssltool_ai.hpp"

namespace ssl::cli {
namespace {

/// The match figure's paths keep one truth state every this much simulated time [s].
constexpr double kPlotInterval_s = 0.05;

struct Options {
  std::string blue = "ssltool";
  std::string yellow = "chaser";
  double duration = 300;
  std::uint64_t seed = 1;
  std::string record;
  std::string report;
  std::string plot;
  bool json = false;
  int matches = 1;
  int jobs = 0;
};

constexpr const char* kFooter = R"(Teams (--blue, --yellow): ssltool (the paper's strategy), chaser (every robot drives at the
  ball and kicks it at the opponent goal), idle (every robot stands still), or FILE.lua: a Lua 5.4
  play (data/plays/pass.lua), named after the file's stem. Blue defends -x, yellow +x; yellow kicks
  off. The built-in referee runs the match (fouls counted, placement by teleport).
Lua plays: each frame the global play(world) gives orders through the skills of the table ssl:
  move_to(id, x, y [, heading]), kick_to(id, x, y, speed), pass(id, receiver_id), shoot(id),
  receive(id [, x, y]), goalie(id), stop(id) (the last call for an id in a frame wins; a robot
  without an order stops). world: t, phase (halt, stop, our_kickoff, their_kickoff, our_restart,
  their_restart, play), command, color, ball {x, y, vx, vy} or nil, us and them (robots {id, x, y,
  vx, vy, theta, goalie}), goal_ours and goal_theirs {x, y}, field {length, width, ...}; SI units,
  the field frame. The rules hold whatever the play asks: HALT; the STOP speed; the ball's distance
  in STOP and at their restarts (robots without an order too); no kick or dribbler but in play and
  at our restarts; our defence area; the ball kicked at most max_kick_speed. The sandbox: base (no
  files, text chunks only), math, string (no patterns), table; 10^7 instructions a call, 64 MiB.
  A file that cannot be read or compiled, or lacks play, exits 2 (FILE:LINE); an error in play()
  during the match exits 1.
Outputs (written whole or not at all):
  --record OUT.log[.gz]  vision and referee as a team's receiver logs them (`ssltool log`, `possession
                         --log` read it)
  --report OUT.json      the match report (the --json fields)
  --plot OUT.png|svg     the field with the ball's and the robots' paths, each pass (dashed, the
                         kicker's colour) and shot (red; a goal's ends in a cross)
JSON fields: score {blue, yellow}, winner (blue, yellow or draw), teams {blue, yellow} (their names),
  duration_s, seed, fouls {blue, yellow} (each {stop_speed, stop_ball_distance, free_kick_distance,
  defender_in_defense_area, ball_speed, crash, total}), frame_ms {blue, yellow} (each AI's time per
  vision frame: {p50, p99, max, frames}), stage and command (the referee's at the end), wall_s,
  possession {blue, yellow} (the share of 10 Hz samples of blue's tracked world that the possession
  prediction gives each team; the rest contested or nobody's), passes and shots {blue, yellow} (each
  {attempted, completed}, as the kicker's AI named its kicks: a pass completes when a team-mate is the
  next to touch the ball, a shot when it gives a goal before anyone else touches it).
Series (--matches N --jobs J): N matches of seeds seed .. seed+N-1, J at once (0: a job a core); the
  report then holds each match's report under "matches" and "summary" {wins, draws, losses,
  goals_for, goals_against, win_rate, win_rate_ci95} (blue's; the interval Wilson's at 95 %).)";

std::unique_ptr<TeamAi> makeTeam(const std::string& name, const TeamSide& side, const Params& params, const char* option) {
  if (name == "chaser") return makeChaserAi(side, params.field, params.robot);
  if (name == "idle") return makeIdleAi(side);
  if (name == "ssltool") return makeSsltoolAi(side, params.field, params.robot, params.strategy, params.pass);
  if (name.size() > 4 && name.ends_with(".lua")) {
    try {
      return makeLuaPlayAi(name, side, params.field, params.robot, params.strategy, params.pass);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", option, e.what()));
    }
  }
  throw InputError(fmt::format("{}: expected ssltool, chaser, idle or a FILE.lua, got '{}'", option, name));
}

nlohmann::json foulsJson(const TeamReport& t, TeamColor team) {
  nlohmann::json j;
  for (int k = 0; k < kFoulKindCount; ++k) {
    const auto kind = static_cast<FoulKind>(k);
    j[std::string(toString(kind))] = t.fouls.count(team, kind);
  }
  j["total"] = t.fouls_total;
  return j;
}

std::string_view toString(KickIntent intent) {
  switch (intent) {
    case KickIntent::kShot: return "shot";
    case KickIntent::kPass: return "pass";
    case KickIntent::kClear: return "clear";
  }
  return "shot";
}

nlohmann::json kickList(const std::vector<MatchKick>& kicks) {
  nlohmann::json list = nlohmann::json::array();
  for (const MatchKick& k : kicks) {
    list.push_back({{"team", k.team == TeamColor::kBlue ? "blue" : "yellow"},
                    {"id", k.id},
                    {"t", k.t},
                    {"from", {k.from.x(), k.from.y()}},
                    {"intent", toString(k.intent)},
                    {"completed", k.completed}});
  }
  return list;
}

nlohmann::json reportJson(const MatchReport& r, std::uint64_t seed) {
  auto frames = [](const FrameTimes& f) {
    return nlohmann::json{{"p50", f.p50}, {"p99", f.p99}, {"max", f.max}, {"frames", f.frames}};
  };
  auto kicks = [](const KickCount& k) { return nlohmann::json{{"attempted", k.attempted}, {"completed", k.completed}}; };
  return {{"score", {{"blue", r.blue.score}, {"yellow", r.yellow.score}}},
          {"winner", r.winner},
          {"teams", {{"blue", r.blue.name}, {"yellow", r.yellow.name}}},
          {"duration_s", r.duration_s},
          {"seed", seed},
          {"possession", {{"blue", r.blue.possession}, {"yellow", r.yellow.possession}}},
          {"passes", {{"blue", kicks(r.blue.passes)}, {"yellow", kicks(r.yellow.passes)}}},
          {"shots", {{"blue", kicks(r.blue.shots)}, {"yellow", kicks(r.yellow.shots)}}},
          {"fouls", {{"blue", foulsJson(r.blue, TeamColor::kBlue)}, {"yellow", foulsJson(r.yellow, TeamColor::kYellow)}}},
          {"frame_ms", {{"blue", frames(r.blue.frame_ms)}, {"yellow", frames(r.yellow.frame_ms)}}},
          {"stage", r.stage},
          {"command", r.command},
          {"wall_s", r.wall_s},
          {"kicks", kickList(r.kicks)}};
}

nlohmann::json summaryJson(const SeriesSummary& s) {
  return {{"wins", s.wins},
          {"draws", s.draws},
          {"losses", s.losses},
          {"goals_for", s.goals_for},
          {"goals_against", s.goals_against},
          {"win_rate", s.win_rate},
          {"win_rate_ci95", {s.win_rate_ci95[0], s.win_rate_ci95[1]}}};
}

void writeReport(const std::string& path, const nlohmann::json& j) {
  if (path.empty()) return;
  AtomicFile file(path);
  file.write(j.dump(2) + "\n");
  file.commit();
}

void run(const Options& o, const Context& ctx) {
  const Params& params = ctx.params;
  auto blue = makeTeam(o.blue, TeamSide{TeamColor::kBlue, 1}, params, "--blue");
  auto yellow = makeTeam(o.yellow, TeamSide{TeamColor::kYellow, -1}, params, "--yellow");
  if (o.matches > 1 && !o.record.empty()) throw InputError("--record: one match only (not with --matches)");
  if (o.matches > 1 && !o.plot.empty()) throw InputError("--plot: one match only (not with --matches)");
  if (!o.plot.empty() && !figureFormatOf(o.plot)) {
    throw InputError(fmt::format("--plot {}: expected a .png or .svg file name", o.plot));
  }
  MatchConfig config;
  config.simulation.sim = params.sim;
  config.simulation.robot = params.robot;
  config.simulation.ball = params.ball;
  config.simulation.field = params.field;
  config.simulation.cameras = simCameraConfig(params.field, o.seed);
  config.simulation.referee = params.referee;
  config.simulation.referee_setup.blue_name = std::string(blue->name());
  config.simulation.referee_setup.yellow_name = std::string(yellow->name());
  config.simulation.duration = o.duration;
  config.tracker = params.tracker;
  config.possession = MatchPossession{params, params.possession};
  const SimPlacement placement = kickoffPlacement(params.field, robotsPerTeam(params.field));
  if (o.matches > 1) {
    const std::vector<MatchReport> reports = playSeries(
        config, placement, o.seed, o.matches, o.jobs,
        [&] { return makeTeam(o.blue, TeamSide{TeamColor::kBlue, 1}, params, "--blue"); },
        [&] { return makeTeam(o.yellow, TeamSide{TeamColor::kYellow, -1}, params, "--yellow"); });
    const SeriesSummary summary = summariseSeries(reports);
    nlohmann::json j;
    j["matches"] = nlohmann::json::array();
    for (std::size_t k = 0; k < reports.size(); ++k) j["matches"].push_back(reportJson(reports[k], o.seed + k));
    j["summary"] = summaryJson(summary);
    writeReport(o.report, j);
    if (o.json) {
      fmt::print("{}\n", j.dump());
    } else {
      fmt::print("{} (blue) against {} (yellow), {} matches of {:.0f} s: {} wins, {} draws, {} losses; goals {} : {}; "
                 "win rate {:.2f} [{:.2f}, {:.2f}]\n",
                 blue->name(), yellow->name(), reports.size(), o.duration, summary.wins, summary.draws, summary.losses,
                 summary.goals_for, summary.goals_against, summary.win_rate, summary.win_rate_ci95[0],
                 summary.win_rate_ci95[1]);
    }
    return;
  }
  SimFileSink record(o.record, "", !o.plot.empty(), kPlotInterval_s);
  ProgressLine progress(ProgressLine::Finish::kErase, {std::chrono::milliseconds(500), std::chrono::milliseconds(100)});
  const MatchReport report =
      playMatch(config, placement, *blue, *yellow,
                o.record.empty() && o.plot.empty() ? nullptr : &record, [&](double t) {
                  if (progress.due()) progress.draw(fmt::format("run-ai: {:.1f} / {:.1f} s", t, o.duration));
                });
  progress.finish();
  record.commit();
  if (!o.plot.empty() && !record.states().empty()) writeMatchFigure(params.field, record.states(), report, o.plot);
  const nlohmann::json j = reportJson(report, o.seed);
  writeReport(o.report, j);
  if (o.json) {
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("{} (blue) {} : {} {} (yellow) after {:.0f} s: {}\n", report.blue.name, report.blue.score,
             report.yellow.score, report.yellow.name, report.duration_s,
             report.winner == "draw" ? std::string("a draw") : report.winner + " wins");
  fmt::print("possession: blue {:.0f} %, yellow {:.0f} %; passes completed/attempted: blue {}/{}, yellow {}/{}; "
             "shots scored/attempted: blue {}/{}, yellow {}/{}\n",
             100 * report.blue.possession, 100 * report.yellow.possession, report.blue.passes.completed,
             report.blue.passes.attempted, report.yellow.passes.completed, report.yellow.passes.attempted,
             report.blue.shots.completed, report.blue.shots.attempted, report.yellow.shots.completed,
             report.yellow.shots.attempted);
  fmt::print("fouls: blue {}, yellow {}; AI frame p50/p99/max: blue {:.3f}/{:.3f}/{:.3f} ms, yellow {:.3f}/{:.3f}/{:.3f} ms; "
             "{:.1f} s wall\n",
             report.blue.fouls_total, report.yellow.fouls_total, report.blue.frame_ms.p50, report.blue.frame_ms.p99,
             report.blue.frame_ms.max, report.yellow.frame_ms.p50, report.yellow.frame_ms.p99,
             report.yellow.frame_ms.max, report.wall_s);
}

}  // namespace

Runner attachRunAi(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("--blue", o->blue, "Blue's AI: ssltool | chaser | idle | FILE.lua (a Lua play)")->capture_default_str();
  app.add_option("--yellow", o->yellow, "Yellow's AI: ssltool | chaser | idle | FILE.lua (a Lua play)")->capture_default_str();
  app.add_option("--duration", o->duration, "Seconds of play, in (0, 3600]; default one half")
      ->transform(numberIn<double>(kAnyNumber))
      ->capture_default_str();
  app.add_option("--seed", o->seed, "The camera model's seed")
      ->transform(numberIn<std::uint64_t>(kAnyNumber))
      ->capture_default_str();
  app.add_option("--record", o->record, "The SSL log to write (gzip when it ends in .gz)");
  app.add_option("--report", o->report, "The match report to write (JSON)");
  app.add_option("--plot", o->plot, "A figure of the match (.png or .svg): paths, passes, shots, goals");
  app.add_flag("--json", o->json, "Print the match report as JSON");
  app.add_option("--matches", o->matches, "Matches to play, seeds --seed and on")
      ->transform(numberIn<int>(NumberRange{1, kMaxMatches}))
      ->capture_default_str();
  app.add_option("--jobs", o->jobs, "Matches played at once (0: one a core)")
      ->transform(numberIn<int>({0, kMaxThreads}))
      ->capture_default_str();
  app.footer(kFooter);
  return [o](const Context& ctx) { run(*o, ctx); };
}

}  // namespace ssl::cli
