// Tests of the log summary (lib/logfile/log_summary.hpp): cameras calibrated counted once by id
// over every geometry packet (grSim sends one camera's calibration a packet), and the duration of a
// log whose receive time goes back: latest − earliest timestamp, never negative, the jumps counted.
#include "ssltool/logfile/log_summary.hpp"

#include <catch2/catch.hpp>
#include <cstdint>
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

#include "proto/ssl_vision_wrapper.pb.h"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/protocol/league_packets.hpp"
#include "support/grsim_log.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {

constexpr std::int64_t kT0_ns = 1'700'000'000'000'000'000;

// A vision message at `t_ns` whose geometry packet calibrates `cameras` (our encoder sends no
// calibrations, so they are added on the wire).
LogMessage geometryMessage(std::int64_t t_ns, std::initializer_list<std::uint32_t> cameras) {
  VisionGeometry g;
  g.field.length = 12.0;
  g.field.width = 9.0;
  CameraFrame frame;
  SSL_WrapperPacket wrapper;
  REQUIRE(wrapper.ParseFromString(encodeVisionPacket(frame, &g)));
  wrapper.clear_detection();
  for (std::uint32_t id : cameras) {
    SSL_GeometryCameraCalibration& c = *wrapper.mutable_geometry()->add_calib();
    c.set_camera_id(id);
    for (auto set : {&SSL_GeometryCameraCalibration::set_focal_length, &SSL_GeometryCameraCalibration::set_principal_point_x,
                     &SSL_GeometryCameraCalibration::set_principal_point_y, &SSL_GeometryCameraCalibration::set_distortion,
                     &SSL_GeometryCameraCalibration::set_q0, &SSL_GeometryCameraCalibration::set_q1,
                     &SSL_GeometryCameraCalibration::set_q2, &SSL_GeometryCameraCalibration::set_q3,
                     &SSL_GeometryCameraCalibration::set_tx, &SSL_GeometryCameraCalibration::set_ty,
                     &SSL_GeometryCameraCalibration::set_tz}) {
      (c.*set)(1.0f);
    }
  }
  LogMessage m;
  m.timestamp_ns = t_ns;
  m.type = static_cast<std::int32_t>(LogMessageType::kVision2014);
  REQUIRE(wrapper.SerializeToString(&m.payload));
  return m;
}

LogMessage blankAt(std::int64_t t_ns) {
  LogMessage m;
  m.timestamp_ns = t_ns;
  m.type = static_cast<std::int32_t>(LogMessageType::kBlank);
  return m;
}

TEST_CASE("cameras calibrated are counted once by id over every geometry packet", "[logfile]") {
  const test::TempDir tmp("log_summary_calib");
  const std::string path = tmp.string() + "/calib.log";
  {
    LogWriter writer(path);
    // grSim: one camera a packet, each packet again and again; ssl-vision: all in one packet.
    for (int round = 0; round < 3; ++round) {
      for (std::uint32_t cam = 0; cam < 3; ++cam) writer.write(geometryMessage(kT0_ns + round * 1'000'000 + cam, {cam}));
    }
    writer.write(geometryMessage(kT0_ns + 5'000'000, {0, 2, 5}));
    writer.close();
  }
  const LogSummary s = summarizeLog(path);
  CHECK(s.calibrated_camera_ids == std::set<std::uint32_t>{0, 1, 2, 5});
  REQUIRE(s.geometry);
  CHECK(s.geometry->calibrated_camera_ids == std::vector<std::uint32_t>{0, 2, 5});  // the last packet's
  const nlohmann::json j = toJson(s);
  CHECK(j["geometry"]["cameras_calibrated"] == 4);
  CHECK(j["geometry"]["calibrated_camera_ids"] == nlohmann::json::array({0, 1, 2, 5}));
}

TEST_CASE("a log lasts from its earliest to its latest receive timestamp, whatever their order", "[logfile]") {
  const test::TempDir tmp("log_summary_time");
  auto summaryOf = [&](const std::string& name, std::initializer_list<double> seconds) {
    const std::string path = tmp.string() + "/" + name;
    LogWriter writer(path);
    for (double t : seconds) writer.write(blankAt(kT0_ns + static_cast<std::int64_t>(t * 1e9)));
    writer.close();
    return summarizeLog(path);
  };
  const LogSummary in_order = summaryOf("in_order.log", {0.0, 0.25, 0.25, 1.5});
  CHECK(in_order.duration_s == 1.5);  // last − first; an equal timestamp is no jump
  CHECK(in_order.backward_jumps == 0);
  // Back twice (2 → 1.5 s, 2.5 → 0.5 s): 0 to 2.5 s, two jumps; last − first would be 0.5 s.
  const LogSummary twice = summaryOf("twice.log", {0.0, 1.0, 2.0, 1.5, 2.5, 0.5});
  CHECK(twice.duration_s == 2.5);
  CHECK(twice.backward_jumps == 2);
  CHECK(twice.first_timestamp_ns == kT0_ns);
  CHECK(twice.last_timestamp_ns == kT0_ns + 500'000'000);
  // Only backwards: last − first would be −4 s.
  const LogSummary backwards = summaryOf("backwards.log", {5.0, 3.0, 1.0});
  CHECK(backwards.duration_s == 4.0);
  CHECK(backwards.backward_jumps == 2);
  CHECK(toJson(backwards)["backward_jumps"] == 2);
}

TEST_CASE("the grSim recording has four cameras calibrated and time in order", "[logfile][grsim]") {
  const std::optional<std::string> log = test::grsimLog();
  if (!log) {
    WARN(test::grsimLogMissing());
    return;
  }
  const LogSummary s = summarizeLog(*log);
  CHECK(s.messages == test::kGrsimVisionPackets);
  CHECK(s.calibrated_camera_ids == std::set<std::uint32_t>{0, 1, 2, 3});
  REQUIRE(s.geometry);
  CHECK(s.geometry->calibrated_camera_ids.size() == 1);  // each packet one camera's: the count was 1
  CHECK(s.backward_jumps == 0);
  CHECK(s.duration_s == Approx(19.97).margin(0.01));  // 20 s recorded (README)
  REQUIRE(s.cameras.size() == test::kGrsimCameras);
}

}  // namespace
}  // namespace ssl
