// ssltool log: SSL log files — info, cut, index, record, export (through the tracker) and generate
// (the sample log).
//
// `log info` and `log export` exit 2 for a file that is not a log and 1 for damage after a valid
// start, their output (the report; the states before the damage) written first in the damaged case.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <limits>
#include <memory>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/logfile/log_record.hpp"
#include "ssltool/core/atomic_file.hpp"
#include "ssltool/logfile/log_summary.hpp"
#include "ssltool/pipeline/log_world.hpp"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "ssltool/synth/sample_log.hpp"

namespace ssl::cli {
namespace {

using nlohmann::json;

struct Options {
  std::string file;
  bool json = false;
  double from_s = 0;
  double to_s = 0;
  std::string out;
  CLI::App* info = nullptr;
  CLI::App* cut = nullptr;
  CLI::App* index = nullptr;
  CLI::App* record = nullptr;
  CLI::App* export_ = nullptr;
  CLI::App* generate = nullptr;
  bool jsonl = false;
  bool raw = false;
  std::string output = "-";
  std::size_t every = 1;
  double to_export_s = std::numeric_limits<double>::infinity();
  std::uint64_t seed = 1;
  double duration = 15;
  std::string vision = "224.5.23.2:10006";
  std::string referee = "224.5.23.1:10003";
  std::string tracker = "224.5.23.2:10010";
  std::string interface_name;
  bool no_tracker = false;
};

// The one process-wide flag of ssltool: a signal handler can only reach a global. SIGINT/SIGTERM
// set it; `log record` polls it.
std::atomic<bool> g_stop_recording{false};
extern "C" void onStopSignal(int) { g_stop_recording.store(true); }

constexpr const char* kInfoFooter = R"(JSON fields (--json):
  path, compressed, indexed   the file, whether gzip, whether it carries the trailing index
  messages                    messages in the file (the index not counted)
  duration_s                  last minus first receive timestamp [s]
  first_timestamp_ns, last_timestamp_ns   receive timestamps [ns since the Unix epoch]
  messages_by_type            {type name: count}: blank, unknown, vision_2010, referee,
                              vision_2014, tracker, index, type_<n>
  skipped_by_type             {type name: count} of payloads that do not decode as their type
  cameras                     [{id, frames, frame_rate_hz}] from the detection frames' t_capture
  robots                      {yellow: [ids], blue: [ids]} seen in detections or tracked frames
  teams                       {yellow, blue}: team names from the referee
  stages, commands            {name: times entered / times issued} from the referee
  geometry                    null, or the last geometry packet in m: field_length_m, field_width_m,
                              goal_width_m, goal_depth_m, boundary_width_m, penalty_area_depth_m,
                              penalty_area_width_m, center_circle_radius_m, cameras_calibrated,
                              ball_model {acc_slide, acc_roll, k_switch, damping_xy_first_hop,
                              damping_xy_other_hops, damping_z} (null where the packet has none)
  damage                      null, or {offset, message}: where the file breaks (exit code 1)
Exit codes: 0 a whole log, 1 damage after a valid start, 2 not a log.)";

constexpr const char* kExportFooter = R"(Output (--jsonl): one JSON object a line, in file order.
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
A progress line goes to stderr when it is a terminal; a summary line always.
Exit codes: 0 the whole log, 1 damage after a valid start (the states before it are written),
2 not a log or a bad option.)";

constexpr const char* kGenerateFooter = R"(The log: the scripted scene of issue #8 (22 robots driving, yellow 0 leaving every
camera's view and coming back, blue 0 switched off in [5, 6.5) s, the ball kicked at 0.5, 3.5, 6
and 9 s and stopping) seen by 4 cameras at 75 Hz (2 mm noise, dropouts, false balls, lost and
reordered packets), referee messages at 10 Hz (HALT, STOP, PREPARE_KICKOFF_YELLOW, NORMAL_START,
STOP, FORCE_START, HALT; goalkeepers yellow 1, blue 2) and a geometry packet with the ball model
every 3 s. t_capture is the scene's clock (0 at its start). The same seed and duration give the
same bytes; data/logs/sample.log.gz is `log generate data/logs/sample.log.gz` (scripts/make-sample-log).)";

std::string countsText(const std::map<std::string, std::uint64_t>& counts) {
  std::string text;
  for (const auto& [name, count] : counts) text += fmt::format("{}{} {}", text.empty() ? "" : ", ", name, count);
  return text.empty() ? "none" : text;
}

std::string idsText(const std::set<std::uint32_t>& ids) {
  if (ids.empty()) return "none";
  std::string text;
  for (std::uint32_t id : ids) text += fmt::format("{}{}", text.empty() ? "" : " ", id);
  return text;
}

void printSummary(const LogSummary& s) {
  fmt::print("{}: SSL log{}{}, {} messages over {:.3f} s\n", s.path, s.compressed ? " (gzip)" : "",
             s.indexed ? " (indexed)" : "", s.messages, s.duration_s);
  fmt::print("  by type         {}\n", countsText(s.messages_by_type));
  if (!s.skipped_by_type.empty()) fmt::print("  skipped         {}\n", countsText(s.skipped_by_type));
  for (const LogCamera& c : s.cameras) {
    fmt::print("  camera {:<8} {} frame{}, {:.1f} Hz\n", c.id, c.frames, c.frames == 1 ? "" : "s", c.frame_rate_hz);
  }
  fmt::print("  yellow robots   {}{}\n", idsText(s.yellow_robot_ids),
             s.yellow_team_name.empty() ? "" : fmt::format(" ({})", s.yellow_team_name));
  fmt::print("  blue robots     {}{}\n", idsText(s.blue_robot_ids),
             s.blue_team_name.empty() ? "" : fmt::format(" ({})", s.blue_team_name));
  fmt::print("  stages          {}\n", countsText(s.stages));
  fmt::print("  commands        {}\n", countsText(s.commands));
  if (s.geometry) {
    const VisionGeometry& g = *s.geometry;
    fmt::print("  field           {:.3f} x {:.3f} m, goal {:.3f} m, boundary {:.3f} m, {} camera calibrations\n",
               g.field.length, g.field.width, g.field.goal_width, g.field.boundary_width_touch, g.cameras_calibrated);
    if (g.ball_model) {
      fmt::print("  ball model      two-phase: acc_slide {} m/s², acc_roll {} m/s², k_switch {}\n",
                 g.ball_model->acc_slide, g.ball_model->acc_roll, g.ball_model->k_switch);
    }
  } else {
    fmt::print("  field           no geometry packet\n");
  }
  if (s.damage) fmt::print("  damage          {}\n", s.damage->message);
}

void runInfo(const Options& o) {
  const LogSummary summary = summarizeLog(o.file);
  if (o.json) {
    fmt::print("{}\n", toJson(summary).dump());
  } else {
    printSummary(summary);
  }
  std::fflush(stdout);
  if (summary.damage) throw std::runtime_error(summary.damage->message);
}

void runCut(const Options& o) {
  const std::uint64_t written = cutLog(o.file, o.out, o.from_s, o.to_s);
  fmt::print(stderr, "{}: {} messages from {} s to {} s written\n", o.out, written, o.from_s, o.to_s);
}

void runIndex(const Options& o) {
  const std::string out = o.out.empty() ? o.file : o.out;
  writeIndexedLog(o.file, out);
  fmt::print(stderr, "{}: indexed\n", out);
}

void runRecord(const Options& o) {
  std::vector<RecordSource> sources;
  auto add = [&](LogMessageType type, const std::string& text, const UdpEndpoint& defaults, const char* option) {
    UdpEndpoint endpoint = parseEndpoint(text, defaults, option);
    if (!o.interface_name.empty() && endpoint.interface_address.empty()) endpoint.interface_address = o.interface_name;
    sources.push_back({type, endpoint});
  };
  add(LogMessageType::kVision2014, o.vision, kVisionEndpoint, "--vision");
  add(LogMessageType::kReferee, o.referee, kRefereeEndpoint, "--referee");
  if (!o.no_tracker) add(LogMessageType::kTracker, o.tracker, kTrackerEndpoint, "--tracker");

  LogWriter writer(o.file);
  g_stop_recording.store(false);
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  const bool progress = ::isatty(STDERR_FILENO) != 0;
  fmt::print(stderr, "{}: recording", o.file);
  for (const RecordSource& s : sources) fmt::print(stderr, " {} {}", logMessageTypeName(static_cast<std::int32_t>(s.type)), toString(s.endpoint));
  fmt::print(stderr, " until Ctrl-C\n");
  const RecordStats stats = recordLog(sources, writer, g_stop_recording, [&](const RecordStats& so_far) {
    if (progress) fmt::print(stderr, "\r{} packets received, {} written", so_far.received, so_far.written);
  });
  writer.close();
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  if (progress) fmt::print(stderr, "\n");
  std::string by_source;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    by_source += fmt::format("{}{} {}", i == 0 ? "" : ", ", logMessageTypeName(static_cast<std::int32_t>(sources[i].type)),
                             stats.received_by_source[i]);
  }
  fmt::print("{}: {} packets received, {} written ({})\n", o.file, stats.received, stats.written, by_source);
}

// Where export lines go: a file written atomically (appears on commit), or stdout.
class LineSink {
 public:
  explicit LineSink(const std::string& output) {
    if (output != "-") file_ = std::make_unique<AtomicFile>(output);
  }
  void add(const std::string& line) {
    buffer_ += line;
    buffer_ += '\n';
    if (buffer_.size() >= (1U << 16)) flush();
  }
  void flush() {
    if (file_) {
      file_->write(buffer_);
    } else if (std::fwrite(buffer_.data(), 1, buffer_.size(), stdout) != buffer_.size()) {
      throw std::runtime_error("log export: cannot write to stdout");
    }
    buffer_.clear();
  }
  void commit() {
    flush();
    if (file_) {
      file_->commit();
    } else {
      std::fflush(stdout);
    }
  }

 private:
  std::unique_ptr<AtomicFile> file_;
  std::string buffer_;
};

json rawFrameJson(const CameraFrame& f, std::int64_t receive_ns) {
  json balls = json::array();
  for (const BallDetection& b : f.balls) {
    balls.push_back({{"pos", {b.pos.x(), b.pos.y()}}, {"z", b.z}, {"confidence", b.confidence}});
  }
  json robots = json::array();
  for (const RobotDetection& r : f.robots) {
    robots.push_back({{"team", toString(r.team)},
                      {"id", r.id},
                      {"pos", {r.pos.x(), r.pos.y()}},
                      {"orientation", r.orientation ? json(*r.orientation) : json(nullptr)},
                      {"confidence", r.confidence}});
  }
  return {{"camera_id", f.camera_id},
          {"frame_number", f.frame_number},
          {"t_capture", f.t_capture},
          {"t_sent", f.t_sent},
          {"t_receive", static_cast<double>(receive_ns) * 1e-9},
          {"balls", balls},
          {"robots", robots}};
}

void runExport(const Options& o, const Params& params) {
  LogWorldOptions options;
  options.every = o.every;
  options.from_s = o.from_s;
  options.to_s = o.to_export_s;
  validateLogWorldOptions(options);
  LineSink sink(o.output);
  const bool progress = ::isatty(STDERR_FILENO) != 0;
  std::uint64_t n = 0;
  auto tick = [&](double t) {
    ++n;
    if (progress && n % 512 == 0) fmt::print(stderr, "\rlog export: {} {}, t {:.1f} s", n, o.raw ? "frames" : "states", t);
  };
  LogWorldStats stats;
  if (o.raw) {
    stats = forEachRawFrame(o.file, options, [&](const CameraFrame& f, std::int64_t receive_ns) {
      sink.add(rawFrameJson(f, receive_ns).dump());
      tick(f.t_capture);
    });
  } else {
    stats = forEachWorldState(o.file, params.tracker, params.ball, options, [&](const WorldState& w) {
      sink.add(toJson(w).dump());
      tick(w.t);
    });
  }
  sink.commit();
  if (progress && n >= 512) fmt::print(stderr, "\n");
  fmt::print(stderr, "{}: {} {} written from {} messages ({} vision packets, {} frames {}{}, {} undecodable)\n",
             o.output == "-" ? "log export" : o.output, stats.states, o.raw ? "raw frames" : "states",
             stats.messages, stats.vision_packets, stats.frames_accepted, o.raw ? "read" : "tracked",
             o.raw ? "" : fmt::format(", {} dropped", stats.frames_dropped), stats.undecodable);
  if (stats.damage) throw std::runtime_error(stats.damage->message);
}

void runGenerate(const Options& o, const Params& params) {
  SampleLogOptions options;
  options.seed = o.seed;
  options.duration = o.duration;
  const std::uint64_t written = writeSampleLog(o.out, params.field, params.ball, options);
  fmt::print(stderr, "{}: sample log of {} s (seed {}): {} messages written\n", o.out, o.duration, o.seed, written);
}

}  // namespace

Runner attachLog(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.require_subcommand(1, 1);
  o->info = app.add_subcommand("info", "What a log holds: messages, cameras, robots, referee, geometry");
  o->info->add_option("FILE", o->file, "The log (plain or gzip)")->required();
  o->info->add_flag("--json", o->json, "Print JSON instead of text");
  o->info->footer(kInfoFooter);

  o->cut = app.add_subcommand("cut", "Copy the messages between two times into a new log");
  o->cut->add_option("FILE", o->file, "The log to cut")->required();
  o->cut->add_option("OUT", o->out, "The new log (gzip when it ends in .gz)")->required();
  o->cut->add_option("--from", o->from_s, "Start, seconds after the log's first message")->required();
  o->cut->add_option("--to", o->to_s, "End, seconds after the log's first message")->required();

  o->index = app.add_subcommand("index", "Append the trailing index that lets players seek (plain output)");
  o->index->add_option("FILE", o->file, "The log to index")->required();
  o->index->add_option("--output", o->out, "Write the indexed log here instead of replacing FILE");

  o->record = app.add_subcommand("record", "Record vision, referee and tracker multicast into a log until Ctrl-C");
  o->record->add_option("FILE", o->file, "The log to write (gzip when it ends in .gz)")->required();
  o->record->add_option("--vision", o->vision, "Vision group ADDR:PORT[@IFACE]")->capture_default_str();
  o->record->add_option("--referee", o->referee, "Referee group ADDR:PORT[@IFACE]")->capture_default_str();
  o->record->add_option("--tracker", o->tracker, "Tracker group ADDR:PORT[@IFACE]")->capture_default_str();
  o->record->add_flag("--no-tracker", o->no_tracker, "Do not join the tracker group");
  o->record->add_option("--interface", o->interface_name, "Network interface (name or IPv4 address) for all groups");

  o->export_ = app.add_subcommand("export", "Track a log's detections into world states, as JSON Lines");
  o->export_->add_option("FILE", o->file, "The log (plain or gzip)")->required();
  o->export_->add_flag("--jsonl", o->jsonl, "JSON Lines output (the one format, required)")->required();
  o->export_->add_option("--output", o->output, "Where the lines go, a file (written atomically) or - for stdout")
      ->capture_default_str();
  o->export_->add_option("--every", o->every, "Keep one state (or raw frame) in N")->capture_default_str();
  o->export_->add_option("--from", o->from_s, "Start, seconds after the log's first message")->capture_default_str();
  o->export_->add_option("--to", o->to_export_s, "End, seconds after the log's first message (default: the end)");
  o->export_->add_flag("--raw", o->raw, "Export the detection frames untracked");
  o->export_->footer(kExportFooter);

  o->generate = app.add_subcommand("generate", "Write the sample log: a scripted scene through the camera model");
  o->generate->add_option("OUT", o->out, "The log to write (gzip when it ends in .gz)")->required();
  o->generate->add_option("--seed", o->seed, "The camera model's seed")->capture_default_str();
  o->generate->add_option("--duration", o->duration, "Seconds of scene, in (0, 3600]")->capture_default_str();
  o->generate->footer(kGenerateFooter);

  return [o](const Context& ctx) {
    if (o->export_->parsed()) runExport(*o, ctx.params);
    if (o->generate->parsed()) runGenerate(*o, ctx.params);
    if (o->record->parsed()) runRecord(*o);
    if (o->info->parsed()) runInfo(*o);
    if (o->cut->parsed()) runCut(*o);
    if (o->index->parsed()) runIndex(*o);
  };
}

}  // namespace ssl::cli
