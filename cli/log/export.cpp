// ssltool log export: a log's detections tracked into world states (or raw frames), as JSON Lines.
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "cli/log/verbs.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "ssltool/core/detection_json.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "ssltool/formats/json_lines.hpp"
#include "ssltool/formats/pipelined_lines.hpp"
#include "ssltool/pipeline/log_world.hpp"

namespace ssl::cli {
namespace {

struct Options {
  std::string file;
  bool jsonl = false;
  std::string output = "-";
  std::size_t every = 1;
  double from_s = 0;                                     ///< [s] after the log's first message
  double to_s = std::numeric_limits<double>::infinity();  ///< [s] after the log's first message
  bool raw = false;
  NumberPrecision precision = NumberPrecision::kRounded;
};

constexpr const char* kFooter = R"(Output (--jsonl): one JSON object a line, in file order.
Tracked (default): one world state per accepted detection frame that advances the newest capture
time (strictly increasing t), in the schema `possession --state` and `--input` read:
  t                           time of the state [s], the cameras' t_capture clock
  ball                        null (no ball confirmed), or {pos: [x, y] m, vel: [vx, vy] m/s}
  robots                      [{team: "yellow"|"blue", id: 0..15, pos: [x, y] m, vel: [vx, vy] m/s,
                              orientation: rad in (-pi, pi], angular_velocity: rad/s,
                              goalie: bool (the referee's goalkeeper id of its team)}], yellow then
                              blue, by id: the robots seen within the tracker's robot_timeout
  referee                     only once the log had a referee message: {stage, command,
                              yellow_goalkeeper, blue_goalkeeper} of the latest one (-1: unknown)
Raw (--raw): one object per detection frame, as decoded, untracked:
  camera_id, frame_number     the camera and its frame counter
  t_capture, t_sent           [s], the camera computer's clock
  t_receive                   the message's receive timestamp [s since the Unix epoch]
  balls                       [{pos: [x, y] m, z: m (0 when not estimated), confidence: 0..1}]
  robots                      [{team, id, pos: [x, y] m, orientation: rad or null, confidence}]
--from/--to select by receive time (seconds after the log's first message, as `log cut`); the
tracker still sees every frame from the start, so a state is the same with or without them.
--every N keeps the 1st, N+1st, ... state (or raw frame) of that window.
Numbers are rounded to what the league's vision can tell apart: positions to 0.1 mm, speeds to
1 mm/s (and 1 mrad/s), angles to 1 mrad, times to 1 us, confidences to 0.001; --precision full
writes every digit of the doubles instead (what reads back to the very same numbers).
A progress line goes to stderr when it is a terminal; a summary line always.
Exit codes: 0 the whole log, 1 damage after a valid start (the states before it are written),
2 not a log or a bad option.)";

/// A detection frame with its message's receive time, as forEachRawFrame hands it on.
struct RawFrame {
  CameraFrame frame;
  std::int64_t receive_ns = 0;  ///< [ns since the Unix epoch]
};

// States (or raw frames) between two redraws of the progress line.
constexpr std::uint64_t kProgressEvery = 512;

void run(const Options& o, const Params& params) {
  LogWorldOptions options;
  options.every = o.every;
  options.from_s = o.from_s;
  options.to_s = o.to_s;
  validateLogWorldOptions(options);
  JsonLinesWriter out(o.output);
  ProgressLine progress(ProgressLine::Finish::kNewlineIfDrawn);
  std::uint64_t n = 0;
  auto tick = [&](double t) {
    ++n;
    if (progress.enabled() && n % kProgressEvery == 0) {
      progress.draw(fmt::format("log export: {} {}, t {:.1f} s", n, o.raw ? "frames" : "states", t));
    }
  };
  // Tracking here, formatting and writing on a second thread (formats/pipelined_lines.hpp).
  LogWorldStats stats;
  if (o.raw) {
    PipelinedLines<RawFrame> lines(out, [precision = o.precision](std::string& text, const RawFrame& r) {
      appendCameraFrameJson(text, r.frame, r.receive_ns, precision);
    });
    RawFrame raw;
    stats = forEachRawFrame(o.file, options, [&](const CameraFrame& f, std::int64_t receive_ns) {
      raw.frame = f;
      raw.receive_ns = receive_ns;
      lines.push(raw);
      tick(f.t_capture);
    });
    lines.finish();
  } else {
    PipelinedLines<WorldState> lines(out, [precision = o.precision](std::string& text, const WorldState& w) {
      appendWorldStateJson(text, w, precision);
    });
    stats = forEachWorldState(o.file, params.tracker, params.ball, options, [&](const WorldState& w) {
      lines.push(w);
      tick(w.t);
    });
    lines.finish();
  }
  out.commit();
  progress.finish();
  fmt::print(stderr, "{}: {} {} written from {} messages ({} vision packets, {} frames {}{}, {} undecodable)\n",
             o.output == "-" ? "log export" : o.output, stats.states, o.raw ? "raw frames" : "states",
             stats.messages, stats.vision_packets, stats.frames_accepted, o.raw ? "read" : "tracked",
             o.raw ? "" : fmt::format(", {} dropped", stats.frames_dropped), stats.undecodable);
  if (stats.damage) throw std::runtime_error(stats.damage->message);
}

}  // namespace

Runner attachLogExport(CLI::App& verb) {
  auto o = std::make_shared<Options>();
  verb.add_option("FILE", o->file, "The log (plain or gzip)")->required();
  verb.add_flag("--jsonl", o->jsonl, "JSON Lines output (the one format, required)")->required();
  verb.add_option("--output", o->output, "Where the lines go, a file (written atomically) or - for stdout")
      ->capture_default_str();
  verb.add_option("--every", o->every, "Keep one state (or raw frame) in N")
      ->transform(numberIn<std::size_t>(atLeast(1)))
      ->capture_default_str();
  verb.add_option("--from", o->from_s, "Start, seconds after the log's first message")
      ->transform(numberIn<double>(atLeast(0.0, "s")))
      ->capture_default_str();
  verb.add_option("--to", o->to_s, "End, seconds after the log's first message (default: the end; >= --from)")
      ->transform(numberIn<double>(atLeast(0.0, "s")));
  verb.add_flag("--raw", o->raw, "Export the detection frames untracked");
  addPrecisionOption(verb, o->precision);
  verb.footer(kFooter);
  return [o](const Context& ctx) { run(*o, ctx.params); };
}

}  // namespace ssl::cli
