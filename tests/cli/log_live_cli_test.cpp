// ssltool log export, log info and possession --log end to end on live data: the grSim recording
// (../shared/data/logs, support/grsim_log.hpp; skipped with a message without it), whose four
// cameras share each t_capture, and a log with capture times that are not plausible.
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/grsim_log.hpp"
#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/protocol/league_packets.hpp"

namespace ssl {
namespace {

using nlohmann::json;

std::vector<json> jsonLines(const std::string& text) {
  std::vector<json> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(json::parse(line));
  return lines;
}

// Whether `j` holds a number that is neither 0 nor of a sane size (grSim's resting ball read x =
// 8.75e-283 before the filters met exact detections, world/cv_covariance.hpp).
bool hasTinyNumber(const json& j) {
  if (j.is_number_float()) return j.get<double>() != 0.0 && std::abs(j.get<double>()) < 1e-200;
  bool tiny = false;
  if (j.is_structured()) {
    for (const json& item : j) tiny = tiny || hasTinyNumber(item);
  }
  return tiny;
}

TEST_CASE("log export of the grSim recording: one state per distinct capture time, increasing, clean", "[grsim]") {
  const std::optional<std::string> log = test::grsimLog();
  if (!log) {
    WARN(test::grsimLogMissing());
    return;
  }
  const test::RunResult raw = test::runSsltool("log export --jsonl --raw '" + *log + "'");
  REQUIRE(raw.exit_code == 0);
  std::set<double> capture_times;
  for (const json& f : jsonLines(raw.out)) capture_times.insert(f["t_capture"].get<double>());
  REQUIRE(capture_times.size() == test::kGrsimCaptureTimes);

  const test::RunResult r = test::runSsltool("log export --jsonl '" + *log + "'");
  REQUIRE(r.exit_code == 0);
  const std::vector<json> states = jsonLines(r.out);
  // 4,704 states at 1,176 distinct t before: one per camera frame, four at each time.
  REQUIRE(states.size() == capture_times.size());
  CHECK(r.err.find("1176 states") != std::string::npos);
  auto time = capture_times.begin();
  for (std::size_t i = 0; i < states.size(); ++i, ++time) {
    CAPTURE(i);
    const double t = states[i]["t"].get<double>();
    if (i > 0) REQUIRE(t > states[i - 1]["t"].get<double>());
    REQUIRE(std::abs(t - *time) <= 1e-6);  // the capture time (to a µs, should the output round)
    REQUIRE_FALSE(hasTinyNumber(states[i]));
  }
  // The resting ball (README: it comes to rest near (0, 0.83) m) reads x = 0 and no speed.
  const json& ball = states.back()["ball"];
  REQUIRE(ball.is_object());
  CHECK(ball["pos"][0].get<double>() == 0.0);
  CHECK(ball["vel"][0].get<double>() == 0.0);
  CHECK(ball["vel"][1].get<double>() == 0.0);
}

TEST_CASE("log info of the grSim recording counts its four calibrated cameras once each", "[grsim]") {
  const std::optional<std::string> log = test::grsimLog();
  if (!log) {
    WARN(test::grsimLogMissing());
    return;
  }
  const test::RunResult text = test::runSsltool("log info '" + *log + "'");
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("4 cameras calibrated (0 1 2 3)") != std::string::npos);  // "1 camera calibrations" before
  CHECK(text.out.find("goes back") == std::string::npos);
  const test::RunResult r = test::runSsltool("log info --json '" + *log + "'");
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  CHECK(j["geometry"]["cameras_calibrated"] == test::kGrsimCameras);
  CHECK(j["geometry"]["calibrated_camera_ids"] == json::array({0, 1, 2, 3}));
  CHECK(j["backward_jumps"] == 0);
  CHECK(j["duration_s"].get<double>() == Approx(19.97).margin(0.01));
}

// The recording's two teams stand mirrored: yellow 3 and blue 3 are 0.791 and 0.793 s from the
// resting ball, contested under the default profile for the whole log. Against the fast opponent
// profile the ball is contested until it is kicked (README: at 5 s, to (0, 0.83) m), then theirs:
// one verdict change. Before, the first capture time made four states, three of them from some
// cameras only: a zero-length "ours" among them counted as a possession change (ours to theirs).
TEST_CASE("possession --log on the grSim recording: one sample per capture time and the kick's change", "[grsim]") {
  const std::optional<std::string> log = test::grsimLog();
  if (!log) {
    WARN(test::grsimLogMissing());
    return;
  }
  const test::TempDir tmp("live_possession");
  const std::string csv = tmp.string() + "/timeline.csv";
  const test::RunResult r = test::runSsltool("possession --log '" + *log + "' --team yellow --opponent fast --json --timeline '" +
                                             csv + "' --output '" + tmp.string() + "/verdicts.jsonl'");
  REQUIRE(r.exit_code == 0);
  const json summary = json::parse(r.out);
  CHECK(summary["samples"] == test::kGrsimCaptureTimes);
  CHECK(summary["verdict_changes"] == 1);
  CHECK(summary["possession_changes"] == 0);
  CHECK(summary["time"]["ours"] == 0.0);
  CHECK(summary["time"]["theirs"].get<double>() > 13.0);  // from the kick (5.4 s in) to the end
  std::istringstream rows(test::readFile(csv));
  std::string header, first;
  std::getline(rows, header);
  std::getline(rows, first);
  CHECK(first.find(",contested,") != std::string::npos);  // all four cameras in the first sample
}

TEST_CASE("log export skips frames with implausible capture times and its t keeps increasing") {
  const test::TempDir tmp("live_bad_time");
  const std::string path = tmp.string() + "/wild.log";
  const double wild[] = {1e308, -1.0, 1700000000.0};  // the last a day and more from 100 s
  {
    LogWriter writer(path);
    for (int k = 0; k < 20; ++k) {
      CameraFrame f;
      f.t_capture = 100.0 + k / 60.0;
      f.t_sent = f.t_capture;
      f.frame_number = static_cast<std::uint32_t>(k);
      f.robots.push_back({TeamColor::kBlue, 4, Vec2(0.5, -1.0), 0.0, 0.9});
      f.balls.push_back({Vec2(0.01 * k, 0.0), 0.0, 0.9});
      LogMessage m;
      m.timestamp_ns = 1'700'000'000'000'000'000 + static_cast<std::int64_t>(k) * 16'666'667;
      m.type = static_cast<std::int32_t>(LogMessageType::kVision2014);
      m.payload = encodeVisionPacket(f);
      writer.write(m);
      if (k % 6 == 3) {
        f.camera_id = 1;
        f.t_capture = wild[k / 6];
        m.timestamp_ns += 1'000'000;
        m.payload = encodeVisionPacket(f);
        writer.write(m);
      }
    }
    writer.close();
  }
  const test::RunResult r = test::runSsltool("log export --jsonl '" + path + "'");
  REQUIRE(r.exit_code == 0);
  const std::vector<json> states = jsonLines(r.out);
  REQUIRE(states.size() == 20);
  for (std::size_t i = 0; i < states.size(); ++i) {
    CAPTURE(i);
    REQUIRE(std::abs(states[i]["t"].get<double>() - (100.0 + static_cast<double>(i) / 60.0)) <= 1e-6);
    if (i > 0) REQUIRE(states[i]["t"].get<double>() > states[i - 1]["t"].get<double>());
  }
  CHECK(r.err.find("3 dropped") != std::string::npos);
}

}  // namespace
}  // namespace ssl
