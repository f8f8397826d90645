#include "io/log_summary.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/parse_message.hpp"
#include "io/ssl_log.hpp"
#include "proto/ssl_gc_referee_message.pb.h"
#include "proto/ssl_vision_wrapper.pb.h"
#include "proto/ssl_vision_wrapper_tracked.pb.h"

namespace ssl {
namespace {

constexpr double kMillimetre = 1e-3;  // the league's mm → m, at this protocol boundary only

struct CameraSpan {
  std::uint64_t frames = 0;
  double first_capture_s = std::numeric_limits<double>::infinity();
  double last_capture_s = -std::numeric_limits<double>::infinity();
};

LogGeometry geometryOf(const SSL_GeometryData& data) {
  LogGeometry g;
  const SSL_GeometryFieldSize& f = data.field();
  g.field_length_m = f.field_length() * kMillimetre;
  g.field_width_m = f.field_width() * kMillimetre;
  g.goal_width_m = f.goal_width() * kMillimetre;
  g.goal_depth_m = f.goal_depth() * kMillimetre;
  g.boundary_width_m = f.boundary_width() * kMillimetre;
  if (f.has_penalty_area_depth()) g.penalty_area_depth_m = f.penalty_area_depth() * kMillimetre;
  if (f.has_penalty_area_width()) g.penalty_area_width_m = f.penalty_area_width() * kMillimetre;
  if (f.has_center_circle_radius()) g.center_circle_radius_m = f.center_circle_radius() * kMillimetre;
  g.cameras_calibrated = static_cast<std::uint64_t>(data.calib_size());
  if (data.has_models()) {
    const SSL_GeometryModels& m = data.models();
    if (m.has_straight_two_phase()) {
      g.acc_slide = m.straight_two_phase().acc_slide();
      g.acc_roll = m.straight_two_phase().acc_roll();
      g.k_switch = m.straight_two_phase().k_switch();
    }
    if (m.has_chip_fixed_loss()) {
      g.damping_xy_first_hop = m.chip_fixed_loss().damping_xy_first_hop();
      g.damping_xy_other_hops = m.chip_fixed_loss().damping_xy_other_hops();
      g.damping_z = m.chip_fixed_loss().damping_z();
    }
  }
  return g;
}

// Accumulates one log's messages into a summary.
class Summarizer {
 public:
  explicit Summarizer(LogSummary& summary) : s_(summary) {}

  void add(const LogMessage& m) {
    if (s_.messages == 0) s_.first_timestamp_ns = m.timestamp_ns;
    s_.last_timestamp_ns = m.timestamp_ns;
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
    s_.duration_s = s_.messages == 0 ? 0.0 : secondsBetween(s_.first_timestamp_ns, s_.last_timestamp_ns);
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
    if (!parseWhole(wrapper_, payload)) return false;
    if (wrapper_.has_detection()) {
      const SSL_DetectionFrame& d = wrapper_.detection();
      CameraSpan& span = cameras_[d.camera_id()];
      ++span.frames;
      if (std::isfinite(d.t_capture())) {
        span.first_capture_s = std::min(span.first_capture_s, d.t_capture());
        span.last_capture_s = std::max(span.last_capture_s, d.t_capture());
      }
      for (const SSL_DetectionRobot& r : d.robots_yellow()) {
        if (r.has_robot_id()) s_.yellow_robot_ids.insert(r.robot_id());
      }
      for (const SSL_DetectionRobot& r : d.robots_blue()) {
        if (r.has_robot_id()) s_.blue_robot_ids.insert(r.robot_id());
      }
    }
    if (wrapper_.has_geometry()) s_.geometry = geometryOf(wrapper_.geometry());
    return true;
  }

  bool addReferee(const std::string& payload) {
    if (!parseWhole(referee_, payload)) return false;
    const std::string stage = Referee_Stage_Name(referee_.stage());
    if (stage != last_stage_) {
      ++s_.stages[stage.empty() ? fmt::format("stage_{}", static_cast<int>(referee_.stage())) : stage];
      last_stage_ = stage;
    }
    if (!last_command_counter_ || *last_command_counter_ != referee_.command_counter()) {
      const std::string command = Referee_Command_Name(referee_.command());
      ++s_.commands[command.empty() ? fmt::format("command_{}", static_cast<int>(referee_.command())) : command];
      last_command_counter_ = referee_.command_counter();
    }
    s_.yellow_team_name = referee_.yellow().name();
    s_.blue_team_name = referee_.blue().name();
    return true;
  }

  bool addTracker(const std::string& payload) {
    if (!parseWhole(tracker_, payload)) return false;
    if (tracker_.has_tracked_frame()) {
      for (const TrackedRobot& r : tracker_.tracked_frame().robots()) {
        if (r.robot_id().team() == ::YELLOW) s_.yellow_robot_ids.insert(r.robot_id().id());
        if (r.robot_id().team() == ::BLUE) s_.blue_robot_ids.insert(r.robot_id().id());
      }
    }
    return true;
  }

  LogSummary& s_;
  std::map<std::uint32_t, CameraSpan> cameras_;
  std::string last_stage_;
  std::optional<std::uint32_t> last_command_counter_;
  // Reused across messages: protobuf keeps their allocations.
  SSL_WrapperPacket wrapper_;
  Referee referee_;
  TrackerWrapperPacket tracker_;
};

nlohmann::json optionalJson(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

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
    const LogGeometry& g = *s.geometry;
    geometry = {{"field_length_m", g.field_length_m},
                {"field_width_m", g.field_width_m},
                {"goal_width_m", g.goal_width_m},
                {"goal_depth_m", g.goal_depth_m},
                {"boundary_width_m", g.boundary_width_m},
                {"penalty_area_depth_m", optionalJson(g.penalty_area_depth_m)},
                {"penalty_area_width_m", optionalJson(g.penalty_area_width_m)},
                {"center_circle_radius_m", optionalJson(g.center_circle_radius_m)},
                {"cameras_calibrated", g.cameras_calibrated},
                {"ball_model",
                 {{"acc_slide", optionalJson(g.acc_slide)},
                  {"acc_roll", optionalJson(g.acc_roll)},
                  {"k_switch", optionalJson(g.k_switch)},
                  {"damping_xy_first_hop", optionalJson(g.damping_xy_first_hop)},
                  {"damping_xy_other_hops", optionalJson(g.damping_xy_other_hops)},
                  {"damping_z", optionalJson(g.damping_z)}}}};
  }
  json damage = nullptr;
  if (s.damage) damage = {{"offset", s.damage->offset}, {"message", s.damage->message}};
  return {{"path", s.path},
          {"compressed", s.compressed},
          {"indexed", s.indexed},
          {"messages", s.messages},
          {"duration_s", s.duration_s},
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
