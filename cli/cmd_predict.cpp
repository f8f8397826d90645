// ssltool predict: ball pursuit and interception prediction (the paper's Algorithm 1), single or batch.
#include <array>
#include <string>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/json_text.hpp"
#include "ssltool/formats/json_lines.hpp"
#include "ssltool/predict/scenario_json.hpp"
#include "ssltool/predict/pursuit.hpp"

namespace ssl::cli {
namespace {

struct Options {
  std::string ball_pos = "0,0";
  std::string ball_vel = "0,1.5";
  std::string robot_pos = "1,-1";
  std::string robot_vel = "0,0";
  std::string mode = "pursuit";
  std::string method = "fast";
  bool json = false;
  bool trajectory = false;
  std::string input;
  std::string output = "-";
  bool keep_going = false;
  int threads = 0;
  NumberPrecision precision = NumberPrecision::kRounded;
};

constexpr const char* kFooter = R"(JSON fields (--json, and one object a line with --input):
  time               predicted time to get the ball [s]: the later of the robot's arrival
                     (robot_motion_time + detour_cost) and the ball's
  point              [x, y] where [m]
  ball_velocity      [vx, vy] the ball's velocity at the point [m/s]
  robot_velocity     [vx, vy] the robot's arrival velocity [m/s]
  detour_cost        eq. (4)'s part of time [s]
  robot_motion_time  the robot's travel time to the point [s]
  mode               pursuit or intercept (the method that gave the result)
  method             scan or fast
  ball_stopped       the ball stops before it can be caught (point = stop point)
  out_of_field       the ball leaves the field first (point = last point inside)
  iterations         full evaluations of the robot's time T(t) (fast: not counting the
                     cheap lower bound it brackets with)
  trajectory         with --trajectory: [[t, x, y, vx, vy], ...] every 10 ms to the arrival
  line, error        with --input --keep-going: a line that could not be read
Numbers: positions to 0.1 mm, speeds to 1 mm/s, times to 1 us (--precision full: every digit).
--input streams a batch of lines at a time, in bounded memory. A bad line (not JSON, a key missing
  or wrong, not UTF-8, over 1 MiB) stops the run with exit 2 and its line number: an --output FILE
  is then not written at all, but on stdout the results of the lines before it are out already.
  --keep-going writes {"error", "line"} in its place and goes on.
Input lines (--input): {"ball_pos": [x, y], "ball_vel": [vx, vy], "robot_pos": [x, y], "robot_vel": [vx, vy]}
Units: m, s, m/s, field frame (origin at the centre, x along the length).)";

void setup(CLI::App& app, Options& o) {
  const std::array scenario = {
      app.add_option("--ball-pos", o.ball_pos, "Ball position X,Y [m]")->capture_default_str(),
      app.add_option("--ball-vel", o.ball_vel, "Ball velocity VX,VY [m/s]")->capture_default_str(),
      app.add_option("--robot-pos", o.robot_pos, "Robot position X,Y [m]")->capture_default_str(),
      app.add_option("--robot-vel", o.robot_vel, "Robot velocity VX,VY [m/s]")->capture_default_str()};
  app.add_option("--mode", o.mode, "pursuit | intercept | best (the smaller time)")
      ->check(oneOf({"pursuit", "intercept", "best"}))
      ->capture_default_str();
  app.add_option("--method", o.method, "fast (bracket and refine) | scan (the paper's literal loop)")
      ->check(oneOf({"fast", "scan"}))
      ->capture_default_str();
  app.add_flag("--json", o.json, "Print JSON instead of text");
  app.add_flag("--trajectory", o.trajectory, "Add the robot's planned motion (samples every 10 ms)");
  CLI::Option* input = app.add_option("--input", o.input, "JSON Lines of scenarios, a file or - for stdin (batch mode)");
  for (CLI::Option* option : scenario) option->excludes(input);  // one scenario from options, or many from lines
  app.add_option("--output", o.output, "Batch: where the results go, a file or - for stdout")
      ->capture_default_str()
      ->needs(input);
  app.add_flag("--keep-going", o.keep_going, "Batch: write {\"line\": N, \"error\": ...} for a bad line and go on")
      ->needs(input);
  addThreadsOption(app, o.threads, "Batch: OpenMP threads (0: all cores)")->needs(input);
  addPrecisionOption(app, o.precision);
  app.footer(std::string(kFooter) + "\n" + boundsHelpText());
}

PredictMode parseMode(const std::string& s) {
  return s == "intercept" ? PredictMode::kIntercept : s == "best" ? PredictMode::kBest : PredictMode::kPursuit;
}
SearchMethod parseMethod(const std::string& s) { return s == "scan" ? SearchMethod::kScan : SearchMethod::kFast; }

// The result's JSON line, with the trajectory when asked for.
void appendResult(std::string& out, const Options& o, const Params& params, const PursuitScenario& sc,
                  const PursuitResult& r) {
  if (o.trajectory) {
    const std::vector<TrajectorySample> trajectory = robotTrajectory(params, sc, r);
    appendResultJson(out, r, o.precision, &trajectory);
  } else {
    appendResultJson(out, r, o.precision);
  }
}

std::string flagsText(const PursuitResult& r) {
  if (r.ball_stopped) return "\n  note            the ball stops first: the point is its stop point";
  if (r.out_of_field) return "\n  note            the ball leaves the field first: the point is the last one inside";
  return "";
}

void runSingle(const Options& o, const Context& ctx) {
  PursuitScenario sc;
  sc.ball_pos = parseVec2("--ball-pos", o.ball_pos);
  sc.ball_vel = parseVec2("--ball-vel", o.ball_vel);
  sc.robot_pos = parseVec2("--robot-pos", o.robot_pos);
  sc.robot_vel = parseVec2("--robot-vel", o.robot_vel);
  validateScenario(sc, ctx.params.field, "", ScenarioNames::kOptions);
  const PursuitResult r = predict(ctx.params, sc, parseMode(o.mode), parseMethod(o.method));
  if (o.json) {
    std::string line;
    appendResult(line, o, ctx.params, sc, r);
    fmt::print("{}\n", line);
    return;
  }
  fmt::print(
      "{} ({}): the robot gets the ball after {:.3f} s at ({:.3f}, {:.3f}) m\n"
      "  ball velocity   ({:.3f}, {:.3f}) m/s\n"
      "  robot velocity  ({:.3f}, {:.3f}) m/s\n"
      "  detour cost     {:.3f} s\n"
      "  iterations      {}{}\n",
      toString(r.mode), toString(r.method), r.time, r.point.x(), r.point.y(), r.ball_velocity.x(),
      r.ball_velocity.y(), r.robot_velocity.x(), r.robot_velocity.y(), r.detour_cost, r.iterations, flagsText(r));
  if (o.trajectory) {
    fmt::print("  trajectory      t [s], x [m], y [m], vx [m/s], vy [m/s]\n");
    for (const TrajectorySample& s : robotTrajectory(ctx.params, sc, r)) {
      fmt::print("    {:.3f} {:8.4f} {:8.4f} {:8.4f} {:8.4f}\n", s.t, s.x, s.y, s.vx, s.vy);
    }
  }
}

// Batch: a batch of lines at a time, each parsed, validated, predicted and written in parallel, the
// lines written in input order (formats/json_lines.hpp).
void runBatch(const Options& o, const Context& ctx) {
  JsonLinesReader in("--input", o.input);
  JsonLinesWriter out(o.output);
  const PredictMode mode = parseMode(o.mode);
  const SearchMethod method = parseMethod(o.method);
  const JsonLinesRun run{o.threads, o.keep_going, /*lines_per_task=*/64};
  const JsonLinesCount count = convertJsonLines(
      in, out, run, [] { return ScenarioParser(); },
      [&](ScenarioParser& parser, const JsonLine& line) {
        const PursuitScenario sc = parser.parse(line.text, "");
        validateScenario(sc, ctx.params.field, "");
        std::string text;
        appendResult(text, o, ctx.params, sc, predict(ctx.params, sc, mode, method));
        return text;
      },
      [&](const std::string& text) { out.writeLine(text); });
  out.commit();
  if (count.errors > 0) {
    fmt::print(stderr, "ssltool {}: warning: {} of {} lines could not be read (see their \"error\")\n", ctx.name,
               count.errors, count.lines);
  }
}

void run(const Options& o, const Context& ctx) {
  if (o.input.empty()) {
    runSingle(o, ctx);
  } else {
    runBatch(o, ctx);
  }
}

}  // namespace

Runner attachPredict(CLI::App& app) {
  auto options = std::make_shared<Options>();
  setup(app, *options);
  return [options](const Context& ctx) { run(*options, ctx); };
}

}  // namespace ssl::cli
