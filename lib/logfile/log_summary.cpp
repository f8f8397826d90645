#include "ssltool/logfile/log_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/protocol/league_packets.hpp"

namespace ssl {
namespace {

struct CameraSpan {
  std::uint64_t frames = 0;
  double first_capture_s = std::numeric_limits<double>::infinity();
  double last_capture_s = -std::numeric_limits<double>::infinity();
};

// Accumulates one log's messages into a summary.
class Summarizer {
 public:
  explicit Summarizer(LogSummary& summary) : s_(summary) {}

  void add(const LogMessage& m) {
    if (s_.messages == 0) {
      s_.first_timestamp_ns = m.timestamp_ns;
      earliest_ns_ = latest_ns_ = m.timestamp_ns;
    } else if (m.timestamp_ns < s_.last_timestamp_ns) {
      ++s_.backward_jumps;
    }
    s_.last_timestamp_ns = m.timestamp_ns;
    earliest_ns_ = std::min(earliest_ns_, m.timestamp_ns);
    latest_ns_ = std::max(latest_ns_, m.timestamp_ns);
    ++s_.messages;
    const std::string type_name(logMessageTypeName(m.type));
    ++s_.messages_by_type[type_name];
    bool decoded = true;
    switch (static_cast<LogMessageType>(m.type)) {
      case LogMessageType::kVision2014: decoded = addVision(m.payload); break;
      case LogMessageType::kReferee: decoded = addReferee(m.payload); break;
      case LogMessageType::kTracker: decoded = addTracker(m.payload); break;
      default: break;  // blank, unknown, legacy vision: counted, not decoded
    }
    if (!decoded) ++s_.skipped_by_type[type_name];
  }

  void finish() {
    s_.duration_s = s_.messages == 0 ? 0.0 : secondsBetween(earliest_ns_, latest_ns_);
    for (const auto& [id, span] : cameras_) {
      LogCamera c;
      c.id = id;
      c.frames = span.frames;
      const double seconds = span.last_capture_s - span.first_capture_s;
      c.frame_rate_hz = span.frames >= 2 && seconds > 0 ? static_cast<double>(span.frames - 1) / seconds : 0.0;
      s_.cameras.push_back(c);
    }
  }

 private:
  bool addVision(const std::string& payload) {
    if (!digester_.vision(payload, vision_)) return false;
    if (vision_.has_detection) {
      CameraSpan& span = cameras_[vision_.camera_id];
      ++span.frames;
      if (std::isfinite(vision_.t_capture)) {
        span.first_capture_s = std::min(span.first_capture_s, vision_.t_capture);
        span.last_capture_s = std::max(span.last_capture_s, vision_.t_capture);
      }
      s_.yellow_robot_ids.insert(vision_.yellow_ids.begin(), vision_.yellow_ids.end());
      s_.blue_robot_ids.insert(vision_.blue_ids.begin(), vision_.blue_ids.end());
    }
    if (vision_.geometry) {
      s_.geometry = *vision_.geometry;
      s_.calibrated_camera_ids.insert(vision_.geometry->calibrated_camera_ids.begin(),
                                      vision_.geometry->calibrated_camera_ids.end());
    }
    return true;
  }

  bool addReferee(const std::string& payload) {
    if (!digester_.referee(payload, referee_)) return false;
    if (referee_.stage != last_stage_) {
      ++s_.stages[referee_.stage];
      last_stage_ = referee_.stage;
    }
    if (!last_command_counter_ || *last_command_counter_ != referee_.command_counter) {
      ++s_.commands[referee_.command];
      last_command_counter_ = referee_.command_counter;
    }
    s_.yellow_team_name = referee_.yellow_name;
    s_.blue_team_name = referee_.blue_name;
    return true;
  }

  bool addTracker(const std::string& payload) {
    if (!digester_.tracker(payload, tracker_)) return false;
    s_.yellow_robot_ids.insert(tracker_.yellow_ids.begin(), tracker_.yellow_ids.end());
    s_.blue_robot_ids.insert(tracker_.blue_ids.begin(), tracker_.blue_ids.end());
    return true;
  }

  LogSummary& s_;
  // The span of the receive timestamps so far [ns since the Unix epoch].
  std::int64_t earliest_ns_ = 0, latest_ns_ = 0;
  std::map<std::uint32_t, CameraSpan> cameras_;
  std::string last_stage_;
  std::optional<std::uint32_t> last_command_counter_;
  // Reused across messages: the digester keeps its protobuf messages' allocations.
  PacketDigester digester_;
  VisionDigest vision_;
  RefereeDigest referee_;
  TrackerDigest tracker_;
};

nlohmann::json optionalJson(bool has, double v) { return has ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

LogSummary summarizeLog(const std::string& path) {
  LogSummary summary;
  summary.path = path;
  LogReader reader(path);
  summary.compressed = reader.compressed();
  summary.indexed = reader.index().has_value();
  Summarizer summarizer(summary);
  LogMessage message;
  try {
    while (reader.next(message)) summarizer.add(message);
  } catch (const LogDamageError& e) {
    summary.damage = LogDamage{e.offset(), e.what()};
  }
  summarizer.finish();
  return summary;
}

nlohmann::json toJson(const LogSummary& s) {
  using nlohmann::json;
  json cameras = json::array();
  for (const LogCamera& c : s.cameras) {
    cameras.push_back({{"id", c.id}, {"frames", c.frames}, {"frame_rate_hz", c.frame_rate_hz}});
  }
  json geometry = nullptr;
  if (s.geometry) {
    const VisionGeometry& g = *s.geometry;
    const BallParams straight = g.ball_model.value_or(BallParams{});
    const ChipBallDamping chip = g.chip_model.value_or(ChipBallDamping{});
    geometry = {{"field_length_m", g.field.length},
                {"field_width_m", g.field.width},
                {"goal_width_m", g.field.goal_width},
                {"goal_depth_m", g.field.goal_depth},
                {"boundary_width_m", g.field.boundary_width_touch},
                {"penalty_area_depth_m", optionalJson(g.has_defense_depth, g.field.defense_depth)},
                {"penalty_area_width_m", optionalJson(g.has_defense_width, g.field.defense_width)},
                {"center_circle_radius_m", optionalJson(g.has_center_circle_radius, g.field.center_circle_radius)},
                {"cameras_calibrated", s.calibrated_camera_ids.size()},
                {"calibrated_camera_ids", s.calibrated_camera_ids},
                {"ball_model",
                 {{"acc_slide", optionalJson(g.ball_model.has_value(), straight.acc_slide)},
                  {"acc_roll", optionalJson(g.ball_model.has_value(), straight.acc_roll)},
                  {"k_switch", optionalJson(g.ball_model.has_value(), straight.k_switch)},
                  {"damping_xy_first_hop", optionalJson(g.chip_model.has_value(), chip.xy_first_hop)},
                  {"damping_xy_other_hops", optionalJson(g.chip_model.has_value(), chip.xy_other_hops)},
                  {"damping_z", optionalJson(g.chip_model.has_value(), chip.z)}}}};
  }
  json damage = nullptr;
  if (s.damage) damage = {{"offset", s.damage->offset}, {"message", s.damage->message}};
  return {{"path", s.path},
          {"compressed", s.compressed},
          {"indexed", s.indexed},
          {"messages", s.messages},
          {"duration_s", s.duration_s},
          {"backward_jumps", s.backward_jumps},
          {"first_timestamp_ns", s.first_timestamp_ns},
          {"last_timestamp_ns", s.last_timestamp_ns},
          {"messages_by_type", s.messages_by_type},
          {"skipped_by_type", s.skipped_by_type},
          {"cameras", cameras},
          {"robots", {{"yellow", s.yellow_robot_ids}, {"blue", s.blue_robot_ids}}},
          {"teams", {{"yellow", s.yellow_team_name}, {"blue", s.blue_team_name}}},
          {"stages", s.stages},
          {"commands", s.commands},
          {"geometry", geometry},
          {"damage", damage}};
}

std::uint64_t cutLog(const std::string& in_path, const std::string& out_path, double from_s, double to_s) {
  if (!std::isfinite(from_s) || !std::isfinite(to_s) || from_s < 0 || to_s < from_s) {
    throw InputError(fmt::format("log cut: expected 0 <= --from <= --to, got --from {} --to {}", from_s, to_s));
  }
  LogReader reader(in_path);
  LogMessage message;
  LogWriter writer(out_path, LogWriteMode::kAtomic);  // appears on close(), whole, or not at all
  std::uint64_t written = 0;
  std::optional<std::int64_t> first_ns;
  while (reader.next(message)) {
    if (!first_ns) first_ns = message.timestamp_ns;
    const double since_first_s = secondsBetween(*first_ns, message.timestamp_ns);
    if (since_first_s < from_s) continue;
    if (since_first_s > to_s) break;
    writer.write(message);
    ++written;
  }
  writer.close();
  return written;
}

}  // namespace ssl
