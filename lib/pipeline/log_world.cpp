#include "ssltool/pipeline/log_world.hpp"

#include <cmath>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/protocol/league_packets.hpp"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/pipeline/capture_steps.hpp"
#include "ssltool/pipeline/capture_time_check.hpp"
#include "ssltool/world/tracker.hpp"

namespace ssl {
namespace {

// Reads the log in file order up to the window's end, decoding vision and referee payloads, and
// calls on_frame(frame, receive_ns, in_window) for each detection frame, on_referee for each
// referee message and on_geometry for each geometry packet. Damage ends the loop into stats.
template <typename OnFrame, typename OnReferee, typename OnGeometry>
void readLog(const std::string& path, const LogWorldOptions& options, LogWorldStats& stats, OnFrame&& on_frame,
             OnReferee&& on_referee, OnGeometry&& on_geometry) {
  validateLogWorldOptions(options);
  LogReader reader(path);  // InputError when not a log
  LogMessage message;
  std::optional<std::int64_t> first_ns;
  try {
    while (reader.next(message)) {
      if (!first_ns) first_ns = message.timestamp_ns;
      const double since_first_s = secondsBetween(*first_ns, message.timestamp_ns);
      if (since_first_s > options.to_s) break;
      ++stats.messages;
      // (a timestamp before the first message's, in a log out of time order, counts as 0)
      const bool in_window = since_first_s >= options.from_s || options.from_s <= 0;
      if (message.type == static_cast<std::int32_t>(LogMessageType::kVision2014)) {
        std::optional<VisionPacket> packet = decodeVisionPacket(message.payload);
        if (!packet) {
          ++stats.undecodable;
          continue;
        }
        ++stats.vision_packets;
        if (packet->geometry) {
          ++stats.geometry_packets;
          on_geometry(*packet->geometry);
        }
        if (packet->detection) on_frame(*packet->detection, message.timestamp_ns, in_window);
      } else if (message.type == static_cast<std::int32_t>(LogMessageType::kReferee)) {
        std::optional<RefereeMessage> referee = decodeReferee(message.payload);
        if (!referee) {
          ++stats.undecodable;
          continue;
        }
        ++stats.referee_messages;
        on_referee(*referee);
      }
    }
  } catch (const LogDamageError& e) {
    stats.damage = LogDamage{e.offset(), e.what()};
  }
}

// One in `every` of the window's items passes.
class Decimator {
 public:
  explicit Decimator(std::size_t every) : every_(every) {}
  bool take() { return count_++ % every_ == 0; }

 private:
  std::size_t every_;
  std::size_t count_ = 0;
};

}  // namespace

void validateLogWorldOptions(const LogWorldOptions& options) {
  if (options.every < 1) throw InputError(fmt::format("--every: expected a whole number >= 1, got {}", options.every));
  if (!std::isfinite(options.from_s) || options.from_s < 0) {
    throw InputError(fmt::format("--from: expected a number of seconds >= 0, got {}", options.from_s));
  }
  if (std::isnan(options.to_s) || options.to_s < options.from_s) {
    throw InputError(fmt::format("--to: expected a number of seconds >= --from {}, got {}", options.from_s, options.to_s));
  }
}

LogWorldStats forEachWorldState(const std::string& path, const TrackerParams& tracker_params,
                                const BallParams& ball_model, const LogWorldOptions& options,
                                const std::function<void(const WorldState&)>& on_state) {
  LogWorldStats stats;
  Tracker tracker(tracker_params, ball_model);
  CaptureTimeCheck times;
  CaptureSteps steps;
  std::optional<RefereeInfo> referee;
  // What the open step's state carries: whether its latest frame was in the window, and the referee
  // message read before that frame.
  bool step_in_window = false;
  std::optional<RefereeInfo> step_referee;
  Decimator decimator(options.every);
  auto handOn = [&] {
    steps.close();
    if (!step_in_window || !decimator.take()) return;
    WorldState state = tracker.worldState(steps.time());
    if (step_referee) {
      for (RobotState& r : state.robots) {
        r.goalie = r.id == (r.team == TeamColor::kYellow ? step_referee->yellow_goalkeeper : step_referee->blue_goalkeeper);
      }
      state.referee = step_referee;
    }
    ++stats.states;
    on_state(state);
  };
  readLog(
      path, options, stats,
      [&](const CameraFrame& frame, std::int64_t, bool in_window) {
        if (!times.plausible(frame.t_capture)) {
          ++stats.frames_bad_time;
          ++stats.frames_dropped;
          return;
        }
        try {
          validateFrame(frame);
        } catch (const InputError&) {
          ++stats.frames_dropped;
          return;
        }
        if (steps.closedBy(frame.t_capture)) handOn();  // before the tracker moves on
        if (tracker.addFrame(frame) != FrameVerdict::kAccepted) {
          ++stats.frames_dropped;
          return;
        }
        ++stats.frames_accepted;
        // A frame older than the newest capture (late) joins no step: it refines the next state.
        if (frame.t_capture != *tracker.newestCaptureTime()) return;
        step_in_window = in_window;
        step_referee = referee;
        if (steps.add(frame.camera_id, frame.t_capture)) handOn();
      },
      [&](const RefereeMessage& m) { referee = m.info; },
      [&](const VisionGeometry& g) {
        if (!g.ball_model) return;
        try {
          tracker.setBallModel(*g.ball_model);
        } catch (const InputError&) {
          ++stats.ball_models_refused;
        }
      });
  if (steps.open()) handOn();  // the last step: the log, its window or its undamaged part ends
  return stats;
}

LogWorldStats forEachRawFrame(const std::string& path, const LogWorldOptions& options,
                              const std::function<void(const CameraFrame&, std::int64_t receive_ns)>& on_frame) {
  LogWorldStats stats;
  Decimator decimator(options.every);
  readLog(
      path, options, stats,
      [&](const CameraFrame& frame, std::int64_t receive_ns, bool in_window) {
        ++stats.frames_accepted;
        if (!in_window || !decimator.take()) return;
        ++stats.states;
        on_frame(frame, receive_ns);
      },
      [](const RefereeMessage&) {}, [](const VisionGeometry&) {});
  return stats;
}

}  // namespace ssl
