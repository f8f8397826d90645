// From an SSL log to world states: the one pipeline of `ssltool log export` and `possession --log`.
//
// forEachWorldState reads a log streaming (logfile/ssl_log.hpp), decodes its vision 2014 packets
// (protocol/league_packets.hpp) and feeds each detection frame to a Tracker (world/tracker.hpp) in
// file order. The frames of one capture time are one step (pipeline/capture_steps.hpp: one frame
// from ssl-vision, whose cameras each have their own t_capture; all cameras' frames from grSim,
// which stamps them with one), and each step makes one state, at its capture time, once the tracker
// has taken the step's frames: one state per distinct capture time, at strictly increasing times
// (a clock reset of the tracker starts over). A frame accepted late (older than another camera's
// newest frame) refines the tracks and so the next state; it makes no state of its own. A frame
// whose capture time is not plausible (not finite, negative, more than a day from the clock:
// pipeline/capture_time_check.hpp) is skipped and counted before the tracker sees it.
//
// Time bases: WorldState::t is the cameras' t_capture clock [s] (the tracker's); the window
// [from_s, to_s] is in receive time, seconds after the log's first message (`log cut`'s). The
// tracker sees every frame from the log's start whatever the window, so a state is the same with
// or without --from (the filters are warm at from_s).
//
// Referee: every state carries the latest Referee message read before its step's latest frame
// (stage, command, goalkeeper ids; none before the first), and RobotState::goalie is set for the
// robots whose ids are their team's goalkeeper. Geometry: a packet's straight two-phase ball model replaces the
// tracker's (a model the tracker refuses is ignored and counted).
//
// Faults of a log from the wild are counted, never fatal: a payload that does not decode, a frame
// with an implausible capture time, one that validateFrame refuses (a camera id out of range, a
// NaN...), a frame out of order or stale. The window's last step holds the frames received in it.
// Damage to the file after a valid start ends the stream: the states before it have been handed
// on, and LogWorldStats::damage says where (the CLI exits 1). A file that is not a log at all is an
// InputError, thrown before any state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "ssltool/core/world_state.hpp"
#include "ssltool/logfile/log_summary.hpp"  // LogDamage
#include "ssltool/core/detection.hpp"
#include "ssltool/model/ball_params.hpp"
#include "ssltool/world/tracker_params.hpp"

namespace ssl {

struct LogWorldOptions {
  std::size_t every = 1;  ///< hand on one state (or raw frame) in N: the 1st, the N+1st... of the window, ≥ 1
  double from_s = 0;      ///< window start, seconds after the log's first message (receive time), ≥ 0
  double to_s = std::numeric_limits<double>::infinity();  ///< window end (inclusive), ≥ from_s
};

/// Checks the options. @throws InputError naming --every, --from or --to and the value.
void validateLogWorldOptions(const LogWorldOptions& options);

struct LogWorldStats {
  std::uint64_t messages = 0;         ///< messages read (up to the window's end or the damage)
  std::uint64_t vision_packets = 0;   ///< vision 2014 messages that decoded
  std::uint64_t referee_messages = 0; ///< referee messages that decoded
  std::uint64_t geometry_packets = 0; ///< vision packets with geometry
  std::uint64_t frames_accepted = 0;  ///< detection frames the tracker took (forEachRawFrame: all frames)
  std::uint64_t frames_dropped = 0;   ///< implausible time, out of order, stale, or refused by validateFrame
  std::uint64_t frames_bad_time = 0;  ///< of frames_dropped: capture time not plausible (capture_time_check.hpp)
  std::uint64_t ball_models_refused = 0;  ///< geometry ball models validateBallModel refused
  std::uint64_t undecodable = 0;      ///< vision or referee payloads that did not decode
  std::uint64_t states = 0;           ///< states (raw frames) handed on
  std::optional<LogDamage> damage;    ///< where the file breaks, if it does within the window
};

/// Tracks the log at `path` and calls `on_state` for each state of the window (see the top).
/// `tracker` and `ball_model` (the model before any geometry packet) validated.
/// @throws InputError when `path` is not a log or the options are bad; whatever on_state throws.
LogWorldStats forEachWorldState(const std::string& path, const TrackerParams& tracker, const BallParams& ball_model,
                                const LogWorldOptions& options,
                                const std::function<void(const WorldState&)>& on_state);

/// The detection frames of the window untracked, as decoded (m, s), in file order, with their
/// message's receive timestamp [ns since the Unix epoch]; `every` counts frames.
/// @throws as forEachWorldState.
LogWorldStats forEachRawFrame(const std::string& path, const LogWorldOptions& options,
                              const std::function<void(const CameraFrame&, std::int64_t receive_ns)>& on_frame);

}  // namespace ssl
