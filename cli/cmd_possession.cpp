// ssltool possession: which team gets the ball, per world state (the paper's "Ball Possession
// Prediction", Fig. 7): one state, JSON Lines of states, and SSL logs through the tracker.
//
// --state predicts one state; --input streams its lines a batch at a time (formats/json_lines.hpp:
// parsed, validated, predicted and written in parallel, the verdicts in input order); --log predicts
// the tracker's states. Every sequence of frames feeds the same FrameOutputs: the timeline (CSV,
// figure, summary) and the figure of one frame.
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
  NumberPrecision precision = NumberPrecision::kRounded;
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
Numbers: times to 1 us, points to 0.1 mm (--precision full: every digit).
--input streams a batch of lines at a time, in bounded memory. A bad line (not JSON, a key missing
  or wrong, not UTF-8, over 1 MiB) stops the run with exit 2 and its line number: an --output FILE
  is then not written at all (nor --timeline and the figures), but on stdout the verdicts of the
  lines before it are out already. --keep-going writes {"error", "line"} in its place and goes on.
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
  addPrecisionOption(app, o.precision);
  app.footer(std::string(kFooter) + "\n" + boundsHelpText());
}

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

double parseTime(const std::string& text) {
  const auto v = parseNumbers(text, ',', 1);
  if (!v) throw InputError(fmt::format("--frame-plot: expected a time T [s] and a file, got T = {}", quotedValue(text)));
  return (*v)[0];
}

// A figure file must be one the figure writers take (plot/figure.hpp); checked before anything is written.
void checkFigurePath(std::string_view option, const std::string& path) {
  if (!figureFormatOf(path)) throw InputError(fmt::format("{} {}: expected a .png or .svg file", option, path));
}

PossessionOptions possessionOptions(const Options& o) {
  PossessionOptions options;
  options.all_robots = o.all_robots;
  options.method = o.method == "scan" ? SearchMethod::kScan : SearchMethod::kFast;
  return options;
}

// The verdict's JSON line (--output, --json).
std::string verdictLine(const Options& o, const PossessionResult& r, double t, std::string_view opponent = {}) {
  std::string line;
  appendPossessionJson(line, r, t, {o.all_robots, opponent, o.precision});
  return line;
}

// What a sequence of frames writes besides the verdicts, fed one frame at a time in order: the
// timeline's samples (--timeline, --timeline-plot, the summary) and the frame nearest --frame-plot's
// time (the first of equally near ones). Its options are checked on construction, before anything
// is read, computed or written.
class FrameOutputs {
 public:
  FrameOutputs(const Options& o, bool sequence) : o_(o) {
    if (!o.frame_plot.empty()) {
      plot_t_ = parseTime(o.frame_plot[0]);
      checkFigurePath("--frame-plot", o.frame_plot[1]);
    }
    if (!o.timeline_plot.empty()) checkFigurePath("--timeline-plot", o.timeline_plot);
    if (!sequence && timeline()) {
      throw InputError("--timeline and --timeline-plot need a sequence of states: --input (or --log)");
    }
  }

  void add(const WorldState& state, const PossessionResult& result) {
    if (timeline()) samples_.push_back(timelineSample(state.t, result));
    if (!o_.frame_plot.empty() && (!frame_ || std::abs(state.t - plot_t_) < std::abs(frame_->first.t - plot_t_))) {
      frame_.emplace(state, result);
    }
  }

  /// After the last frame, before the verdicts are committed: what refuses the whole sequence
  /// (no frame for --frame-plot, samples out of time order for the timeline's summary).
  void endOfFrames() {
    if (!o_.frame_plot.empty() && !frame_) throw InputError("--frame-plot: no state was read");
    if (timeline()) summary_ = summarizeTimeline(samples_);
  }

  /// Writes the timeline, its figure, its summary (on stderr when the verdicts went to stdout) and
  /// the frame's figure. @pre endOfFrames() called.
  void finish(const Context& ctx, const OpponentProfile& opponent, bool verdicts_on_stdout) const {
    if (!o_.timeline.empty()) writeTimelineCsv(o_.timeline, samples_);
    if (!o_.timeline_plot.empty()) writePossessionTimelineFigure(samples_, o_.timeline_plot);
    if (summary_) {
      const std::string text = o_.json ? toJson(*summary_).dump() + "\n" : summaryText(*summary_);
      std::FILE* stream = verdicts_on_stdout ? stderr : stdout;
      std::fputs(text.c_str(), stream);
      std::fflush(stream);
    }
    if (frame_) writePossessionFrameFigure(ctx.params, opponent, frame_->first, frame_->second, o_.frame_plot[1]);
  }

 private:
  bool timeline() const { return !o_.timeline.empty() || !o_.timeline_plot.empty(); }

  const Options& o_;
  double plot_t_ = 0;
  std::vector<TimelineSample> samples_;
  std::optional<TimelineSummary> summary_;
  std::optional<std::pair<WorldState, PossessionResult>> frame_;
};

void warnAboutErrors(const Context& ctx, std::size_t errors, std::size_t lines) {
  if (errors == 0) return;
  fmt::print(stderr, "ssltool {}: warning: {} of {} lines could not be read (see their \"error\")\n", ctx.name, errors,
             lines);
}

// --state, --example: one state, printed as text or JSON.
void runState(const Options& o, const Context& ctx, const OpponentProfile& opponent, const GoalieIds& goalies) {
  FrameOutputs outputs(o, /*sequence=*/false);
  const std::string label = o.example ? "--example: " : fmt::format("--state {}: ", o.state);
  WorldState state = parseWorldState(o.example ? std::string(kExampleState) : readTextInput("--state", o.state), label);
  prepare(state, o, goalies, ctx.params.field, label);
  const PossessionResult r = predictPossession(ctx.params, ctx.params.possession, opponent, state, possessionOptions(o));
  if (o.json) {
    fmt::print("{}\n", verdictLine(o, r, state.t, opponent.name));
  } else {
    printText(r, state, opponent, o.all_robots);
  }
  outputs.add(state, r);
  outputs.endOfFrames();
  outputs.finish(ctx, opponent, false);
}

// --input: the lines streamed a batch at a time, each parsed, prepared, predicted and formatted in
// parallel; verdicts and error records written in input order.
void runInput(const Options& o, const Context& ctx, const OpponentProfile& opponent, const GoalieIds& goalies) {
  FrameOutputs outputs(o, /*sequence=*/true);
  JsonLinesReader in("--input", o.input);
  JsonLinesWriter out(o.output);
  const PossessionOptions options = possessionOptions(o);
  struct Verdict {
    std::string line;
    WorldState state;
    PossessionResult result;
  };
  const JsonLinesRun run{o.threads, o.keep_going, /*lines_per_task=*/8};
  const JsonLinesCount count = convertJsonLines(
      in, out, run, [] { return WorldStateParser(); },
      [&](WorldStateParser& parser, const JsonLine& line) {
        Verdict v;
        v.state = parser.parse(line.text, "");
        prepare(v.state, o, goalies, ctx.params.field, "");
        v.result = predictPossession(ctx.params, ctx.params.possession, opponent, v.state, options);
        v.line = verdictLine(o, v.result, v.state.t);
        return v;
      },
      [&](const Verdict& v) {
        out.writeLine(v.line);
        outputs.add(v.state, v.result);
      });
  outputs.endOfFrames();
  out.commit();
  outputs.finish(ctx, opponent, o.output == "-");
  warnAboutErrors(ctx, count.errors, count.lines);
}

// --log: the tracker's states, every one prepared before anything is computed or written.
void runLog(const Options& o, const Context& ctx, const OpponentProfile& opponent, const GoalieIds& goalies) {
  if (o.team.empty()) throw InputError("--log: say which team is ours with --team blue|yellow");
  FrameOutputs outputs(o, /*sequence=*/true);
  std::vector<WorldState> states;
  const LogWorldStats stats = forEachWorldState(o.log, ctx.params.tracker, ctx.params.ball, LogWorldOptions{},
                                                [&](const WorldState& state) { states.push_back(state); });
  for (std::size_t i = 0; i < states.size(); ++i) prepare(states[i], o, goalies, ctx.params.field, fmt::format("--log {}: frame {}: ", o.log, i + 1));
  const std::vector<PossessionResult> results =
      predictPossessionBatch(ctx.params, ctx.params.possession, opponent, states, possessionOptions(o), o.threads);
  JsonLinesWriter out(o.output);
  for (std::size_t i = 0; i < states.size(); ++i) {
    out.writeLine(verdictLine(o, results[i], states[i].t));
    outputs.add(states[i], results[i]);
  }
  outputs.endOfFrames();
  out.commit();
  outputs.finish(ctx, opponent, o.output == "-");
  // Damage after a valid start: the verdicts of the states before it are out; then exit 1.
  if (stats.damage) throw std::runtime_error(stats.damage->message);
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
    runLog(o, ctx, opponent, goalies);
  } else if (!o.input.empty()) {
    runInput(o, ctx, opponent, goalies);
  } else {
    runState(o, ctx, opponent, goalies);
  }
}

}  // namespace

Runner attachPossession(CLI::App& app) {
  auto options = std::make_shared<Options>();
  setup(app, *options);
  return [options](const Context& ctx) { run(*options, ctx); };
}

}  // namespace ssl::cli
