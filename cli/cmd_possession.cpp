// ssltool possession: which team gets the ball, per world state (the paper's "Ball Possession
// Prediction", Fig. 7): one state, JSON Lines of states, and (once the tracker lands) SSL logs.
//
// Every input becomes a list of Frames (world states with where each came from); runFrames does the
// rest for all of them alike: goalies, validation, the parallel prediction, the outputs, the
// timeline and the figures. The --log input only has to produce Frames from the tracker's states.
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/formats/json_lines.hpp"
#include "ssltool/formats/text_input.hpp"
#include "ssltool/pipeline/log_world.hpp"
#include "ssltool/plot/figure.hpp"
#include "ssltool/predict/possession_figure.hpp"
#include "ssltool/predict/possession_json.hpp"
#include "ssltool/predict/possession_timeline.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "ssltool/predict/possession.hpp"

namespace ssl::cli {
namespace {

using nlohmann::json;

struct Options {
  std::string state;             // --state FILE|-
  bool example = false;          // --example: the built-in state
  std::string input;             // --input FILE|-
  std::string output = "-";
  CLI::Option* output_option = nullptr;  // given: only with --input or --log
  std::string log;               // --log FILE: through the tracker (pipeline/log_world.hpp)
  bool keep_going = false;
  bool json = false;
  bool all_robots = false;
  std::string opponent = "default";
  std::vector<std::string> goalies;  // TEAM:ID
  std::string team;                  // ours: blue | yellow
  std::string method = "fast";
  int threads = 0;
  std::vector<std::string> frame_plot;  // T FILE
  std::string timeline;                 // FILE.csv
  std::string timeline_plot;            // FILE.png|.svg
};

constexpr const char* kFooter = R"(Inputs (one of):
  --state FILE|-     one world state (JSON); --example: the built-in one (a Fig. 7-like frame)
  --input FILE|-     JSON Lines of world states; one verdict a line to --output, same order
  --log FILE         an SSL log, through the tracker: one verdict per tracked frame (needs --team;
                     goalies from the referee's messages, else --goalie)
World state: {"t"?: s, "ours": "blue"|"yellow", "ball": {"pos": [x, y], "vel": [vx, vy]} (or null),
  "robots": [{"team", "id": 0..15, "pos", "vel", "orientation": rad, "angular_velocity"?, "goalie"?}],
  "referee"?: {"stage", "command", "yellow_goalkeeper", "blue_goalkeeper"}}
Verdicts: ours, theirs, contested (best times closer than possession.margin), ours-controlled,
  theirs-controlled (the ball at a robot's dribbler), none (no ball, or no robot to go for it).
JSON fields (--json, and one object a line with --input):
  possession         the verdict
  t                  the state's time [s]
  our_best           {team, id, time [s], method: pursuit|intercept, point [x, y] [m],
                      reaction_delay [s]} or null; their_best likewise (their profile's delay in time)
  holders            [{team, id}]: robots with the ball at their dribbler
  margin             possession.margin [s]
  robots             with --all-robots: every non-goalie robot: {team, id, pursuit: {time, point},
                     intercept: {time, point}, time, method}
  opponent           (--state) the opponent profile's name
  line, error        with --input --keep-going: a line that could not be read
Goalies: a robot's "goalie", else the referee's goalkeeper, else --goalie TEAM:ID; they are left out
  of the race for the ball (but hold it like anyone). Opponent profiles: built in (default, fast,
  slow-intercept) or a JSON file {"description", "robot": {"v_max", "a_max"}, "reaction_delay", "mode"}.
--timeline FILE.csv: t,verdict,our_id,our_time,their_id,their_time per frame, and a summary (share of
  time per verdict, possession changes) on stdout, or on stderr when the verdicts go to stdout.
Units: m, s, m/s, rad, field frame (origin at the centre, x along the length).)";

// A Fig. 7-like frame, 11 v 11 in Division A, blue ours: a ball passed through midfield, one robot of
// each team close to its path.
constexpr const char* kExampleState = R"({"t": 0, "ours": "blue",
  "ball": {"pos": [0.6, -1.2], "vel": [-1.4, 1.9]},
  "robots": [
    {"team": "blue", "id": 0, "pos": [-5.7, 0.1], "vel": [0, 0], "orientation": 0.0, "goalie": true},
    {"team": "blue", "id": 1, "pos": [-4.0, -1.6], "vel": [0.2, 0.0], "orientation": 0.3},
    {"team": "blue", "id": 2, "pos": [-4.1, 1.5], "vel": [0.1, -0.2], "orientation": -0.2},
    {"team": "blue", "id": 3, "pos": [-2.6, 0.1], "vel": [0.6, 0.4], "orientation": 0.5},
    {"team": "blue", "id": 4, "pos": [-1.5, 2.9], "vel": [0.5, -0.3], "orientation": -0.6},
    {"team": "blue", "id": 5, "pos": [-1.0, -2.8], "vel": [0.0, 0.5], "orientation": 1.2},
    {"team": "blue", "id": 6, "pos": [0.9, 2.4], "vel": [-0.4, 0.0], "orientation": -2.0},
    {"team": "blue", "id": 7, "pos": [2.0, -3.4], "vel": [0.3, 0.3], "orientation": 2.2},
    {"team": "blue", "id": 8, "pos": [2.7, 0.9], "vel": [0.0, 0.0], "orientation": 3.0},
    {"team": "blue", "id": 9, "pos": [4.0, 2.6], "vel": [-0.2, -0.2], "orientation": -2.4},
    {"team": "blue", "id": 10, "pos": [4.4, -1.9], "vel": [0.0, 0.2], "orientation": 2.8},
    {"team": "yellow", "id": 0, "pos": [5.7, -0.2], "vel": [0, 0], "orientation": 3.14, "goalie": true},
    {"team": "yellow", "id": 1, "pos": [4.3, 1.2], "vel": [-0.2, 0.0], "orientation": 3.0},
    {"team": "yellow", "id": 2, "pos": [4.1, -1.0], "vel": [-0.1, 0.1], "orientation": 2.9},
    {"team": "yellow", "id": 3, "pos": [2.4, -1.6], "vel": [-0.5, 0.2], "orientation": 2.6},
    {"team": "yellow", "id": 4, "pos": [1.6, 3.3], "vel": [-0.3, -0.4], "orientation": -2.3},
    {"team": "yellow", "id": 5, "pos": [0.2, 1.4], "vel": [-0.8, 0.3], "orientation": 2.4},
    {"team": "yellow", "id": 6, "pos": [-0.6, -3.6], "vel": [0.0, 0.4], "orientation": 1.5},
    {"team": "yellow", "id": 7, "pos": [-2.3, -1.8], "vel": [0.2, 0.2], "orientation": 0.9},
    {"team": "yellow", "id": 8, "pos": [-3.0, 3.3], "vel": [0.0, 0.0], "orientation": -1.0},
    {"team": "yellow", "id": 9, "pos": [-4.5, -3.2], "vel": [0.1, 0.1], "orientation": 0.6},
    {"team": "yellow", "id": 10, "pos": [-3.5, 0.9], "vel": [0.0, -0.3], "orientation": -0.4}]})";

void setup(CLI::App& app, Options& o) {
  app.add_option("--state", o.state, "One world state (JSON), a file or - for stdin");
  app.add_flag("--example", o.example, "Use the built-in example state (a Fig. 7-like frame, 11 v 11)");
  CLI::Option* input =
      app.add_option("--input", o.input, "JSON Lines of world states, a file or - for stdin (batch mode)");
  o.output_option = app.add_option("--output", o.output, "With --input or --log: where the verdicts go, a file or - for stdout")
                        ->capture_default_str();
  app.add_option("--log", o.log, "An SSL log file, through the tracker (--team says which is ours)");
  app.add_flag("--keep-going", o.keep_going, "With --input: write {\"line\": N, \"error\": ...} for a bad line and go on")
      ->needs(input);
  app.add_flag("--json", o.json, "Print JSON instead of text");
  app.add_flag("--all-robots", o.all_robots, "Every robot's pursuit and interception times too");
  app.add_option("--opponent", o.opponent, "Opponent profile: a built-in name or a profile JSON file")
      ->capture_default_str();
  app.add_option("--goalie", o.goalies,
                 "TEAM:ID, e.g. blue:0, where neither the state nor the referee names one; once a team");
  app.add_option("--team", o.team, "Which team is ours (overrides the state's \"ours\")")
      ->check(oneOf({"blue", "yellow"}));
  app.add_option("--method", o.method, "fast (bracket and refine) | scan (the paper's literal loop)")
      ->check(oneOf({"fast", "scan"}))
      ->capture_default_str();
  addThreadsOption(app, o.threads, "Batch: OpenMP threads (0: all cores)");
  app.add_option("--frame-plot", o.frame_plot, "T FILE.png|.svg: the figure of the frame nearest to time T [s]")
      ->expected(2);
  app.add_option("--timeline", o.timeline, "Batch: FILE.csv of the verdict per frame; prints a summary");
  app.add_option("--timeline-plot", o.timeline_plot, "Batch: FILE.png|.svg, the verdicts over time and both best times");
  app.footer(std::string(kFooter) + "\n" + boundsHelpText());
}

/// The states of one run, in input order, and the lines that could not be read (--keep-going).
struct Frames {
  std::vector<WorldState> states;
  std::vector<std::pair<std::size_t, std::string>> errors;  // (line, message), --keep-going
  std::vector<int> order;  // per output line: index into states, or −1 − index into errors
  bool batch = false;
};

GoalieIds parseGoalies(const std::vector<std::string>& specs) {
  GoalieIds ids;
  const std::string* blue_spec = nullptr;  // the --goalie that named each team's, for a message
  const std::string* yellow_spec = nullptr;
  for (const std::string& spec : specs) {
    const std::size_t colon = spec.find(':');
    const std::optional<TeamColor> team =
        colon == std::string::npos ? std::nullopt : teamFromString(std::string_view(spec).substr(0, colon));
    int id = -1;
    if (team) {
      const auto v = parseNumbers(std::string_view(spec).substr(colon + 1), ',', 1);
      if (v && (*v)[0] >= 0 && (*v)[0] <= kMaxRobotId && std::floor((*v)[0]) == (*v)[0]) id = static_cast<int>((*v)[0]);
    }
    if (!team || id < 0) {
      throw InputError(fmt::format("--goalie: expected TEAM:ID with TEAM blue or yellow and ID 0..{}, got {}",
                                   kMaxRobotId, quotedValue(spec)));
    }
    const std::string*& first = *team == TeamColor::kBlue ? blue_spec : yellow_spec;
    if (first != nullptr) {
      throw InputError(fmt::format("--goalie: two goalies for {}, {} and {}: give one a team", toString(*team),
                                   quotedValue(*first), quotedValue(spec)));
    }
    first = &spec;
    (*team == TeamColor::kBlue ? ids.blue : ids.yellow) = id;
  }
  return ids;
}

// Applies --team and the goalies, then validates: what every input goes through.
void prepare(WorldState& state, const Options& o, const GoalieIds& goalies, const FieldGeometry& field,
             std::string_view label) {
  if (!o.team.empty()) state.ours = teamFromString(o.team);
  markGoalies(state, goalies);
  validatePossessionState(state, field, label);
}

// Frames from states another reader made: the log input passes the tracker's WorldStates here
// (batch, labels "--log FILE: frame N: "), as --state passes its one state.
Frames framesFromStates(std::vector<WorldState> states, const Options& o, const GoalieIds& goalies,
                        const FieldGeometry& field, std::string_view source, bool batch) {
  Frames f;
  f.batch = batch;
  for (std::size_t i = 0; i < states.size(); ++i) {
    prepare(states[i], o, goalies, field, batch ? fmt::format("{}frame {}: ", source, i + 1) : std::string(source));
    f.order.push_back(static_cast<int>(i));
  }
  f.states = std::move(states);
  return f;
}

Frames readState(const Options& o, const GoalieIds& goalies, const FieldGeometry& field) {
  const std::string label = o.example ? "--example: " : fmt::format("--state {}: ", o.state);
  std::vector<WorldState> states;
  states.push_back(parseWorldState(o.example ? std::string(kExampleState) : readTextInput("--state", o.state), label));
  return framesFromStates(std::move(states), o, goalies, field, label, /*batch=*/false);
}

// Batch: every line read and validated first, so that a bad line refuses the run before anything
// is written (or, with --keep-going, becomes an error line).
Frames readLines(const Options& o, const GoalieIds& goalies, const FieldGeometry& field) {
  Frames f;
  f.batch = true;
  readJsonLines("--input", o.input, [&](const JsonLine& line) {
    try {
      WorldState s = parseWorldState(line.text, line.label);
      prepare(s, o, goalies, field, line.label);
      f.order.push_back(static_cast<int>(f.states.size()));
      f.states.push_back(std::move(s));
    } catch (const InputError& e) {
      if (!o.keep_going) throw;
      f.order.push_back(-1 - static_cast<int>(f.errors.size()));
      f.errors.emplace_back(line.number, e.what());
    }
  });
  return f;
}

std::string pointText(const Vec2& p) { return fmt::format("({:.3f}, {:.3f}) m", p.x(), p.y()); }

std::string bestLine(const char* what, const std::optional<RobotCatch>& c) {
  if (!c) return fmt::format("  {:<11} no robot that may go for the ball\n", what);
  std::string text = fmt::format("  {:<11} {} {}: {:.3f} s by {} at {}", what, toString(c->team), c->id, c->time,
                                 toString(c->result.mode), pointText(c->result.point));
  if (c->delay > 0) text += fmt::format(", reaction delay {:.3f} s included", c->delay);
  const bool rolling = c->scenario.ball_vel.norm() > 0;
  if (rolling && c->result.ball_stopped) text += " (where the ball stops)";
  if (rolling && c->result.out_of_field) text += " (the last point inside the field)";
  return text + "\n";
}

void printText(const PossessionResult& r, const WorldState& s, const OpponentProfile& opponent, bool all_robots) {
  const TeamColor ours = *s.ours;
  std::string text = fmt::format("possession: {} (ours: {}, theirs: {} as profile '{}')\n", toString(r.verdict),
                                 toString(ours), toString(opponentOf(ours)), opponent.name);
  if (!s.ball) text += "  no ball\n";
  for (const std::optional<RobotRef>& h : {r.our_holder, r.their_holder}) {
    if (h) text += fmt::format("  holder      {} {} has the ball at its dribbler\n", toString(h->team), h->id);
  }
  if (s.ball) {
    text += bestLine("our best", r.our_best);
    text += bestLine("their best", r.their_best);
    text += fmt::format("  margin      {:.3f} s (contested when the best times differ by less)\n", r.margin);
  }
  if (all_robots && !r.robots.empty()) {
    text += "  robots      team    id  pursuit [s]  intercept [s]  time [s]  method\n";
    for (const RobotTimes& t : r.robots) {
      text += fmt::format("              {:<6} {:3} {:12.3f} {:14.3f} {:9.3f}  {}\n", toString(t.chosen.team),
                          t.chosen.id, t.pursuit_time, t.intercept_time, t.chosen.time, toString(t.chosen.result.mode));
    }
  }
  fmt::print("{}", text);
}

std::size_t nearestFrame(const Frames& f, double t) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < f.states.size(); ++i) {
    if (std::abs(f.states[i].t - t) < std::abs(f.states[best].t - t)) best = i;
  }
  return best;
}

double parseTime(const std::string& text) {
  const auto v = parseNumbers(text, ',', 1);
  if (!v) throw InputError(fmt::format("--frame-plot: expected a time T [s] and a file, got T = {}", quotedValue(text)));
  return (*v)[0];
}

// A figure file must be one the figure writers take (plot/figure.hpp); checked before anything is written.
void checkFigurePath(std::string_view option, const std::string& path) {
  if (!figureFormatOf(path)) throw InputError(fmt::format("{} {}: expected a .png or .svg file", option, path));
}

// The frames, whichever input they came from: predict, then write what was asked for.
void runFrames(const Options& o, const Context& ctx, const OpponentProfile& opponent, const Frames& f) {
  PossessionOptions options;
  options.all_robots = o.all_robots;
  options.method = o.method == "scan" ? SearchMethod::kScan : SearchMethod::kFast;
  // Everything that can refuse input is checked before anything is computed or written.
  const double plot_t = o.frame_plot.empty() ? 0.0 : parseTime(o.frame_plot[0]);
  if (!o.frame_plot.empty()) checkFigurePath("--frame-plot", o.frame_plot[1]);
  if (!o.timeline_plot.empty()) checkFigurePath("--timeline-plot", o.timeline_plot);
  if (!f.batch && (!o.timeline.empty() || !o.timeline_plot.empty())) {
    throw InputError("--timeline and --timeline-plot need a sequence of states: --input (or --log)");
  }
  if (!o.frame_plot.empty() && f.states.empty()) throw InputError("--frame-plot: no state was read");
  const std::vector<PossessionResult> results =
      predictPossessionBatch(ctx.params, ctx.params.possession, opponent, f.states, options, o.threads);

  std::vector<TimelineSample> samples;
  std::optional<TimelineSummary> summary;
  if (!o.timeline.empty() || !o.timeline_plot.empty()) {
    for (std::size_t i = 0; i < f.states.size(); ++i) samples.push_back(timelineSample(f.states[i].t, results[i]));
    summary = summarizeTimeline(samples);
  }

  if (!f.batch) {
    const PossessionResult& r = results.front();
    if (o.json) {
      json out = toJson(r, f.states.front().t, o.all_robots);
      out["opponent"] = opponent.name;
      fmt::print("{}\n", out.dump());
    } else {
      printText(r, f.states.front(), opponent, o.all_robots);
    }
  } else {
    JsonLinesWriter out(o.output);
    for (int k : f.order) {
      if (k >= 0) {
        const auto i = static_cast<std::size_t>(k);
        out.write(toJson(results[i], f.states[i].t, o.all_robots));
      } else {
        const auto& [line, message] = f.errors[static_cast<std::size_t>(-1 - k)];
        out.write(json{{"line", line}, {"error", message}});
      }
    }
    out.commit();
  }
  if (!o.timeline.empty()) writeTimelineCsv(o.timeline, samples);
  if (!o.timeline_plot.empty()) writePossessionTimelineFigure(samples, o.timeline_plot);
  if (summary) {
    const std::string text = o.json ? toJson(*summary).dump() + "\n" : summaryText(*summary);
    std::FILE* stream = f.batch && o.output == "-" ? stderr : stdout;
    std::fputs(text.c_str(), stream);
    std::fflush(stream);
  }
  if (!o.frame_plot.empty()) {
    const std::size_t i = nearestFrame(f, plot_t);
    writePossessionFrameFigure(ctx.params, opponent, f.states[i], results[i], o.frame_plot[1]);
  }
  if (!f.errors.empty()) {
    fmt::print(stderr, "ssltool {}: warning: {} of {} lines could not be read (see their \"error\")\n", ctx.name,
               f.errors.size(), f.order.size());
  }
}

void run(const Options& o, const Context& ctx) {
  const int inputs = static_cast<int>(!o.state.empty()) + static_cast<int>(o.example) +
                     static_cast<int>(!o.input.empty()) + static_cast<int>(!o.log.empty());
  if (inputs != 1) {
    throw InputError("expected exactly one input: --state FILE, --example, --input FILE or --log FILE");
  }
  if (given(o.output_option) && o.input.empty() && o.log.empty()) {
    throw InputError("--output: only with --input or --log (one state's verdict goes to stdout)");
  }
  const GoalieIds goalies = parseGoalies(o.goalies);
  const OpponentProfile opponent = loadOpponentProfile(o.opponent);  // refused before the input is read
  if (!o.log.empty()) {
    if (o.team.empty()) throw InputError("--log: say which team is ours with --team blue|yellow");
    std::vector<WorldState> states;
    const LogWorldStats stats = forEachWorldState(o.log, ctx.params.tracker, ctx.params.ball, LogWorldOptions{},
                                                  [&](const WorldState& state) { states.push_back(state); });
    runFrames(o, ctx, opponent,
              framesFromStates(std::move(states), o, goalies, ctx.params.field, fmt::format("--log {}: ", o.log), true));
    // Damage after a valid start: the verdicts of the states before it are out; then exit 1.
    if (stats.damage) throw std::runtime_error(stats.damage->message);
    return;
  }
  const FieldGeometry& field = ctx.params.field;
  runFrames(o, ctx, opponent, o.input.empty() ? readState(o, goalies, field) : readLines(o, goalies, field));
}

}  // namespace

Runner attachPossession(CLI::App& app) {
  auto options = std::make_shared<Options>();
  setup(app, *options);
  return [options](const Context& ctx) { run(*options, ctx); };
}

}  // namespace ssl::cli
