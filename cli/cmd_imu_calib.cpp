// ssltool imu-calib: IMU-to-vision yaw calibration from logs (the paper's eq. (3)) and target-yaw
// conversion, the trackline experiment (Fig. 5), and generated logs with known truth.
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "ssltool/core/angles.hpp"
#include "ssltool/core/atomic_file.hpp"
#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/core/json_text.hpp"
#include "ssltool/formats/text_input.hpp"
#include "ssltool/synth/synthetic_imu_log.hpp"
#include "ssltool/imu/trackline_sim.hpp"
#include "ssltool/imu/yaw_calibration.hpp"
#include "ssltool/plot/figure.hpp"
#include "ssltool/imu/imu_csv.hpp"

namespace ssl::cli {
namespace {

using nlohmann::json;

struct Options {
  std::string input;
  std::string imu, vision;
  double vision_latency = 0.0;
  bool estimate_latency = false;
  double max_latency = 0.2;
  bool json = false;
  std::string write_params;
  std::string plot;
  double convert_target = 0.0;
  CLI::Option* convert_option = nullptr;
  int robot = -1;
  std::string calib;
  bool trackline = false;
  std::string generate_log;
  unsigned seed = 1;
};

constexpr const char* kFooter = R"(Δθ = θ_IMU − θ_SSL at each vision update (the paper's eq. (3)), per robot: a robust line
Δθ(t) = offset + drift·(t − t_first) with vision misdetections and 180° flips rejected.
Inputs: --input CSV with the header t,robot_id,imu_yaw,vision_yaw (s, rad; vision_yaw empty where
vision did not see the robot), or --imu CSV (t,robot_id,imu_yaw) with --vision CSV
(t,robot_id,vision_yaw), matched at the vision times minus --vision-latency or the latency found by
--estimate-latency (the lag that best correlates the two yaw rates).
JSON (--json): {"robots": [ {robot_id, status (ok | too_few_samples), offset_rad (at the first
time), offset_end_rad (at the last), offset_deg, drift_rad_per_s, rms_rad, samples, outliers,
t_first_s, t_last_s, latency_s (when estimated)} ]}.
--write-params FILE writes {"imu_calibration": {"robots": [ {robot_id, offset_rad, drift_rad_per_s,
t_s} ]}} with each robot's latest Δθ, for flash. --convert-target THETA --robot ID --calib FILE
prints θ_t_IMU = wrap(θ_t_SSL + Δθ) with that robot's latest Δθ (JSON: {"theta_imu": ...}).
--trackline-sim: the paper's Fig. 5 experiment, parameters in the trackline section of data/params:
case A plans the yaw rate in software from 74 Hz vision with its latency; case B on the robot
from the 1 kHz IMU yaw corrected by Δθ, with the firmware's own angle planner and velocity PID.
Reports the maximum lateral offset from the line after first reaching it (JSON: {"vision":
{"max_offset_m"}, "imu": {"max_offset_m"}}); --plot draws both paths.
--generate-log FILE writes a synthetic combined log (3 robots, 60 s, noise, flips, misdetections,
dropouts, a gap; offsets 0.3, pi - 0.02 and -pi + 0.05 rad) and prints its truth.
One mode a run: the calibration, --convert-target, --trackline-sim or --generate-log; an option of
another mode is refused, naming both.)";

// The options of the four modes; an option of one mode given with another's is refused (CLI11's
// excludes and needs, which name both).
void setup(CLI::App& app, Options& o) {
  CLI::Option* input = app.add_option("--input", o.input, "Combined CSV log, a file or - for stdin");
  CLI::Option* imu = app.add_option("--imu", o.imu, "IMU stream CSV (with --vision)")->excludes(input);
  CLI::Option* vision = app.add_option("--vision", o.vision, "Vision stream CSV (with --imu)")->excludes(input);
  CLI::Option* estimate = app.add_flag("--estimate-latency", o.estimate_latency, "Find the vision latency from the yaw rates")
                              ->needs(imu);
  CLI::Option* latency = app.add_option("--vision-latency", o.vision_latency, "Vision latency [s] for --imu/--vision")
                             ->transform(numberIn<double>(atLeast(0.0, "s")))
                             ->capture_default_str()
                             ->needs(imu)
                             ->excludes(estimate);
  CLI::Option* max_latency = app.add_option("--max-latency", o.max_latency, "Largest latency tried [s] by --estimate-latency")
                                 ->transform(numberIn<double>(positive("s")))
                                 ->capture_default_str()
                                 ->needs(estimate);
  CLI::Option* json_flag = app.add_flag("--json", o.json, "Print JSON");
  CLI::Option* write_params =
      app.add_option("--write-params", o.write_params, "Write the per-robot calibration for flash (JSON)");
  CLI::Option* plot = app.add_option(
      "--plot", o.plot, "Figure FILE.png or FILE.svg: Δθ over time per robot, the fit, the rejected samples");
  const std::array calibration = {input, imu, vision, estimate, latency, max_latency, write_params};
  o.convert_option = app.add_option("--convert-target", o.convert_target, "Target yaw in the vision frame [rad]")
                         ->transform(numberIn<double>(kAnyNumber));
  app.add_option("--robot", o.robot, "Robot id for --convert-target")
      ->transform(numberIn<int>({0.0, static_cast<double>(kMaxRobotId)}))
      ->needs(o.convert_option);
  app.add_option("--calib", o.calib, "Calibration JSON (from --write-params or --json) for --convert-target")
      ->needs(o.convert_option);
  CLI::Option* trackline = app.add_flag("--trackline-sim", o.trackline, "Run the trackline experiment (the paper's Fig. 5)");
  CLI::Option* generate = app.add_option("--generate-log", o.generate_log, "Write a synthetic log with known truth to FILE");
  app.add_option("--seed", o.seed, "Seed of --generate-log")
      ->transform(numberIn<unsigned>(kAnyNumber))
      ->capture_default_str()
      ->needs(generate);
  for (CLI::Option* option : calibration) {
    option->excludes(o.convert_option)->excludes(trackline)->excludes(generate);
  }
  o.convert_option->excludes(trackline)->excludes(generate)->excludes(plot);
  trackline->excludes(generate);
  generate->excludes(plot)->excludes(json_flag);
  app.footer(std::string(kFooter) + "\n" + boundsHelpText());
}

json calibrationJson(const YawCalibration& c) {
  auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  json j{{"robot_id", c.robot_id},
         {"status", c.status == YawCalibrationStatus::ok ? "ok" : "too_few_samples"},
         {"offset_rad", num(c.offset_rad)},
         {"offset_end_rad", num(c.offset_end_rad)},
         {"offset_deg", num(c.offset_deg)},
         {"drift_rad_per_s", num(c.drift_rad_per_s)},
         {"rms_rad", num(c.rms_rad)},
         {"samples", c.samples},
         {"outliers", c.outliers},
         {"t_first_s", num(c.t_first_s)},
         {"t_last_s", num(c.t_last_s)}};
  if (c.has_latency) j["latency_s"] = c.latency_s;
  return j;
}

// Δθ over time per robot [deg]: the accepted samples as dots, the fitted line, the rejected ones.
void writePlot(const std::string& path, const std::vector<YawCalibration>& calibrations) {
  LinePlotFigure fig;
  fig.title = "IMU yaw offset: delta = theta_IMU - theta_SSL";
  fig.x_label = "t [s]";
  fig.y_label = "delta [deg]";
  constexpr double kGap = std::numeric_limits<double>::quiet_NaN();  // isolates points into dots
  for (const YawCalibration& c : calibrations) {
    if (c.status != YawCalibrationStatus::ok) continue;
    LineSeries kept{fmt::format("robot {} samples", c.robot_id), {}, {}};
    LineSeries rejected{fmt::format("robot {} rejected", c.robot_id), {}, {}};
    for (const YawFitPoint& p : c.points) {
      LineSeries& s = p.inlier ? kept : rejected;
      s.x.insert(s.x.end(), {p.t_s, kGap});
      s.y.insert(s.y.end(), {p.delta_rad * 180.0 / kPi, kGap});
    }
    const double a_deg = c.offset_rad * 180.0 / kPi;
    const double b_deg = a_deg + c.drift_rad_per_s * (c.t_last_s - c.t_first_s) * 180.0 / kPi;
    LineSeries fit{fmt::format("robot {} fit", c.robot_id), {c.t_first_s, c.t_last_s}, {a_deg, b_deg}};
    fig.series.push_back(std::move(kept));
    fig.series.push_back(std::move(fit));
    if (!rejected.x.empty()) fig.series.push_back(std::move(rejected));
  }
  writeLinePlotFigure(fig, path);
}

// θ_t^IMU = wrap(θ_t^SSL + Δθ) with the robot's latest Δθ from a calibration file.
void runConvert(const Options& o) {
  if (o.calib.empty()) throw InputError("--convert-target: needs --calib FILE");
  if (o.robot < 0) throw InputError("--convert-target: needs --robot ID");
  checkRange(o.convert_target, kAngleRange_rad, "rad", "", "--convert-target");
  json doc = parseJsonText(readTextInput("--calib", o.calib), fmt::format("--calib {}: ", o.calib));
  const json* robots = nullptr;
  if (doc.contains("imu_calibration") && doc["imu_calibration"].contains("robots")) robots = &doc["imu_calibration"]["robots"];
  if (doc.contains("robots")) robots = &doc["robots"];
  if (robots == nullptr || !robots->is_array()) throw InputError(fmt::format("--calib {}: no \"robots\" list", o.calib));
  for (const json& r : *robots) {
    if (!r.contains("robot_id") || r["robot_id"] != o.robot) continue;
    const char* key = r.contains("offset_end_rad") ? "offset_end_rad" : "offset_rad";
    if (!r.contains(key) || !r[key].is_number()) {
      throw InputError(fmt::format("--calib {}: robot {}: {}: expected a number", o.calib, o.robot, key));
    }
    checkRange(r[key].get<double>(), kAngleRange_rad, "rad", fmt::format("--calib {}: robot {}: ", o.calib, o.robot), key);
    const double theta_imu = wrapAngle(o.convert_target + r[key].get<double>());
    fmt::print("{}\n", json{{"theta_imu", theta_imu}}.dump());
    return;
  }
  throw InputError(fmt::format("--calib {}: no calibration for robot {}", o.calib, o.robot));
}

void runTrackline(const Options& o, const Context& ctx) {
  const TracklineComparison c = simulateTrackline(ctx.params.trackline);
  if (!o.plot.empty()) {
    LinePlotFigure fig;
    fig.title = "trackline: lateral offset from the line (the paper's Fig. 5)";
    fig.x_label = "x [m]";
    fig.y_label = "y [mm]";
    for (const auto& [name, run] : {std::pair{"A: vision, 74 Hz, software", &c.vision},
                                    std::pair{"B: IMU, 1 kHz, on the robot", &c.imu}}) {
      LineSeries s{name, run->x, {}};
      for (double y : run->y) s.y.push_back(y * 1e3);
      fig.series.push_back(std::move(s));
    }
    writeLinePlotFigure(fig, o.plot);
  }
  if (o.json) {
    fmt::print("{}\n", json{{"vision", {{"max_offset_m", c.vision.max_offset_m}}},
                            {"imu", {{"max_offset_m", c.imu.max_offset_m}}}}
                           .dump());
    return;
  }
  fmt::print("case A (vision, angle planned in software): max lateral offset {:.1f} mm\n", c.vision.max_offset_m * 1e3);
  fmt::print("case B (IMU, angle planned on the robot):   max lateral offset {:.1f} mm\n", c.imu.max_offset_m * 1e3);
}

void runGenerateLog(const Options& o) {
  std::mt19937_64 rng(o.seed);
  const std::vector<RobotTruth> robots = {randomRobot(0, 0.3, 0.001, rng), randomRobot(1, kPi - 0.02, 0.002, rng),
                                          randomRobot(2, -kPi + 0.05, -0.0015, rng)};
  const ImuLog log = generateImuLog(ImuLogConfig{}, robots, o.seed);
  writeYawCsv(o.generate_log, log.matched);
  for (const RobotTruth& r : robots) {
    fmt::print("robot {}: true offset {:.5f} rad at t = 0, drift {} rad/s, {} corrupted vision samples\n", r.robot_id,
               wrapAngle(r.offset_rad), r.drift_rad_per_s, log.corrupted.at(r.robot_id));
  }
}

void run(const Options& o, const Context& ctx) {
  if (o.convert_option->count() > 0) {
    runConvert(o);
    return;
  }
  if (o.trackline) {
    runTrackline(o, ctx);
    return;
  }
  if (!o.generate_log.empty()) {
    runGenerateLog(o);
    return;
  }
  const bool streams = !o.imu.empty() || !o.vision.empty();
  if (streams == !o.input.empty()) {
    throw InputError("expected either --input FILE or both --imu FILE and --vision FILE");
  }
  YawCalibrationOptions options;
  options.keep_points = !o.plot.empty();
  std::vector<YawCalibration> calibrations;
  if (!streams) {
    const std::vector<YawSample> samples = parseYawCsv(readTextInput("--input", o.input), "--input " + o.input);
    calibrations = calibrateYaw(samples, options);
  } else {
    if (o.imu.empty() || o.vision.empty()) throw InputError("--imu and --vision go together");
    checkRange(o.vision_latency, kDurationRange_s, "s", "", "--vision-latency");
    const std::vector<ImuSample> imu = parseImuCsv(readTextInput("--imu", o.imu), "--imu " + o.imu);
    const std::vector<VisionSample> vision = parseVisionCsv(readTextInput("--vision", o.vision), "--vision " + o.vision);
    if (o.estimate_latency) {
      calibrations = calibrateYawStreams(imu, vision, options, o.max_latency, 0.001);
    } else {
      calibrations = calibrateYaw(matchStreams(imu, vision, o.vision_latency), options);
    }
  }
  for (const YawCalibration& c : calibrations) {
    if (c.status != YawCalibrationStatus::ok) {
      fmt::print(stderr, "ssltool {}: warning: robot {}: too few usable vision samples ({} seen, {} rejected)\n",
                 ctx.name, c.robot_id, c.samples, c.outliers);
    }
  }
  if (!o.write_params.empty()) {
    json robots = json::array();
    for (const YawCalibration& c : calibrations) {
      if (c.status != YawCalibrationStatus::ok) continue;
      robots.push_back({{"robot_id", c.robot_id}, {"offset_rad", c.offset_end_rad},
                        {"drift_rad_per_s", c.drift_rad_per_s}, {"t_s", c.t_last_s}});
    }
    writeFileAtomic(o.write_params, json{{"imu_calibration", {{"robots", robots}}}}.dump(2) + "\n");
  }
  if (!o.plot.empty()) writePlot(o.plot, calibrations);
  if (o.json) {
    json robots = json::array();
    for (const YawCalibration& c : calibrations) robots.push_back(calibrationJson(c));
    fmt::print("{}\n", json{{"robots", robots}}.dump());
    return;
  }
  for (const YawCalibration& c : calibrations) {
    if (c.status != YawCalibrationStatus::ok) {
      fmt::print("robot {}: no calibration (too few usable vision samples)\n", c.robot_id);
      continue;
    }
    fmt::print("robot {}: offset {:.3f} deg ({:.5f} rad), {:.3f} deg at the end, drift {:.3g} rad/s, rms {:.3f} deg, "
               "{} samples, {} outliers{}\n",
               c.robot_id, c.offset_deg, c.offset_rad, c.offset_end_rad * 180.0 / kPi, c.drift_rad_per_s,
               c.rms_rad * 180.0 / kPi, c.samples, c.outliers,
               c.has_latency ? fmt::format(", latency {:.1f} ms", c.latency_s * 1e3) : "");
  }
}

}  // namespace

Runner attachImuCalib(CLI::App& app) {
  auto options = std::make_shared<Options>();
  setup(app, *options);
  return [options](const Context& ctx) { run(*options, ctx); };
}

}  // namespace ssl::cli
