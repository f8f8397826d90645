#include "ssltool/synth/sample_log.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/protocol/league_packets.hpp"
#include "ssltool/logfile/ssl_log.hpp"

namespace ssl {
namespace {

std::int64_t receiveNs(double t) { return kSampleLogStart_ns + static_cast<std::int64_t>(std::llround(t * 1e9)); }

struct Pending {
  std::int64_t timestamp_ns;
  int order;  // referee (0) before vision (1) on ties, then the order of creation
  std::size_t sequence;
  LogMessage message;
};

}  // namespace

std::vector<SampleRefereeStep> sampleRefereeSchedule() {
  return {{0.0, "NORMAL_FIRST_HALF_PRE", "HALT"},
          {0.15, "NORMAL_FIRST_HALF_PRE", "STOP"},
          {0.3, "NORMAL_FIRST_HALF_PRE", "PREPARE_KICKOFF_YELLOW"},
          {0.45, "NORMAL_FIRST_HALF", "NORMAL_START"},
          {7.5, "NORMAL_FIRST_HALF", "STOP"},
          {8.5, "NORMAL_FIRST_HALF", "FORCE_START"},
          {14.0, "NORMAL_FIRST_HALF", "HALT"}};
}

ScriptedScene sampleScene(const FieldGeometry& field, const BallParams& ball_model) {
  return ScriptedScene(standardScene(field), ball_model);
}

CameraModelConfig sampleCameraConfig(const FieldGeometry& field, std::uint64_t seed) {
  return simCameraConfig(field, seed);
}

std::uint64_t writeSampleLog(const std::string& path, const FieldGeometry& field, const BallParams& ball_model,
                             const SampleLogOptions& options) {
  if (!(std::isfinite(options.duration) && options.duration > 0 && options.duration <= 3600)) {
    throw InputError(fmt::format("--duration: expected seconds in (0, 3600], got {}", options.duration));
  }
  const ScriptedScene scene = sampleScene(field, ball_model);
  const std::vector<ReceivedFrame> frames = recordFrames(
      sampleCameraConfig(field, options.seed), [&](double t) { return scene.at(t); }, options.duration);

  std::vector<Pending> pending;
  pending.reserve(frames.size() + static_cast<std::size_t>(options.duration / kSampleRefereePeriod) + 16);

  // Referee: periodic, and at each step of the schedule.
  const std::vector<SampleRefereeStep> schedule = sampleRefereeSchedule();
  std::vector<double> referee_times;
  for (long k = 0; static_cast<double>(k) * kSampleRefereePeriod <= options.duration; ++k) {
    referee_times.push_back(static_cast<double>(k) * kSampleRefereePeriod);
  }
  for (const SampleRefereeStep& step : schedule) {
    if (step.t <= options.duration) referee_times.push_back(step.t);
  }
  std::sort(referee_times.begin(), referee_times.end());
  referee_times.erase(std::unique(referee_times.begin(), referee_times.end(),
                                  [](double a, double b) { return std::abs(a - b) < 1e-9; }),
                      referee_times.end());
  for (double t : referee_times) {
    std::size_t step = 0;
    while (step + 1 < schedule.size() && schedule[step + 1].t <= t + 1e-9) ++step;
    RefereeMessage r;
    r.info = {schedule[step].stage, schedule[step].command, kSampleYellowGoalkeeper, kSampleBlueGoalkeeper};
    r.command_counter = static_cast<std::uint32_t>(step);
    r.packet_timestamp_us = static_cast<std::uint64_t>(receiveNs(t) / 1000);
    r.yellow_name = "Sample Yellow";
    r.blue_name = "Sample Blue";
    r.blue_team_on_positive_half = true;
    LogMessage m;
    m.timestamp_ns = receiveNs(t);
    m.type = static_cast<std::int32_t>(LogMessageType::kReferee);
    m.payload = encodeReferee(r);
    pending.push_back({m.timestamp_ns, 0, pending.size(), std::move(m)});
  }

  // Vision, with the geometry on camera 0's first frame at or after each geometry period.
  VisionGeometry geometry;
  geometry.field = field;
  geometry.ball_model = ball_model;
  double next_geometry_t = 0;
  for (const ReceivedFrame& rf : frames) {
    bool with_geometry = false;
    if (rf.frame.camera_id == 0 && rf.frame.t_capture >= next_geometry_t) {
      with_geometry = true;
      while (next_geometry_t <= rf.frame.t_capture) next_geometry_t += kSampleGeometryPeriod;
    }
    LogMessage m;
    m.timestamp_ns = receiveNs(rf.t_receive);
    m.type = static_cast<std::int32_t>(LogMessageType::kVision2014);
    m.payload = encodeVisionPacket(rf.frame, with_geometry ? &geometry : nullptr);
    pending.push_back({m.timestamp_ns, 1, pending.size(), std::move(m)});
  }

  std::sort(pending.begin(), pending.end(), [](const Pending& a, const Pending& b) {
    if (a.timestamp_ns != b.timestamp_ns) return a.timestamp_ns < b.timestamp_ns;
    if (a.order != b.order) return a.order < b.order;
    return a.sequence < b.sequence;
  });
  LogWriter writer(path, LogWriteMode::kAtomic);
  for (const Pending& p : pending) writer.write(p.message);
  const std::uint64_t written = writer.messagesWritten();
  writer.close();
  return written;
}

}  // namespace ssl
