// The tracker: from the camera frames of up to 8 overlapping cameras to one world state with
// velocities (issue #8). Input: CameraFrames (core/detection.hpp) in any camera order and in
// arrival order; output: WorldStates (core/world_state.hpp), predicted to any requested time.
//
// Time base: every time in and out is the cameras' t_capture clock [s] (ssl-vision's camera
// computer, or a simulator's clock); WorldState::t is in it. To compensate latency, ask for
// worldState(t) at the capture-clock time the state is needed for (e.g. newest capture + latency).
//
// Frames: per camera, a frame not later (t_capture) than the camera's last accepted one is out of
// order or repeated and dropped; a frame captured more than max_frame_lag before the newest accepted
// frame of any camera is stale and dropped, and one captured more than clock_reset before it means
// the clock restarted (vision restarted, a log of two sessions): the tracker starts over from it.
// Frames of different cameras interleave freely: a detection a little older than its track
// (≤ max_frame_lag) is applied as a late measurement (world/cv_covariance.hpp), so one object seen
// by two cameras is one track fed by both: no duplicate, no jump when it crosses between views.
//
// Robots are tracked by team and id (world/robot_filter.hpp): of several detections of one id in
// a frame the one nearest the prediction is taken; one outside the gate is rejected; a robot unseen
// for robot_timeout is dropped and comes back with a fresh filter. Balls (world/ball_filter.hpp):
// each detection goes to the nearest track whose gate holds it (greedy by distance); one within no
// gate starts a candidate track; the ball reported is the most-confirmed (most detections) among
// the confirmed tracks seen within ball_stale_time, or among all confirmed ones when none is fresh.
//
// Deterministic: the same frames in the same order give the same states; no global state.
// Not handled: chipped balls (heights are ignored), robots swapping ids, per-camera calibration
// offsets (the filter averages them), a clock jumping forward (later frames of other cameras are
// then stale until they catch up), the orientation of a robot never seen with one (reported as 0).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "ssltool/core/world_state.hpp"
#include "ssltool/world/ball_filter.hpp"
#include "ssltool/core/detection.hpp"
#include "ssltool/world/robot_filter.hpp"
#include "ssltool/model/ball_params.hpp"
#include "ssltool/world/tracker_params.hpp"

namespace ssl {

/// What the tracker did with a frame.
enum class FrameVerdict {
  kAccepted,    ///< its detections were taken
  kOutOfOrder,  ///< not later than its camera's last accepted frame: dropped
  kStale,       ///< captured more than max_frame_lag before the newest accepted frame: dropped
};

/// Counters since construction or reset(), for reports and tests.
struct TrackerStats {
  std::uint64_t frames_accepted = 0;
  std::uint64_t frames_out_of_order = 0;
  std::uint64_t frames_stale = 0;
  std::uint64_t detections_low_confidence = 0;  ///< below min_confidence, ignored
  std::uint64_t robot_duplicates = 0;           ///< extra detections of one robot id in one frame
  std::uint64_t robot_rejected = 0;             ///< outside their track's gate
  std::uint64_t robot_tracks_started = 0;
  std::uint64_t robot_tracks_dropped = 0;
  std::uint64_t ball_duplicates = 0;  ///< within a gate but another detection was nearer
  std::uint64_t ball_tracks_started = 0;
  std::uint64_t ball_tracks_dropped = 0;
  std::uint64_t kicks = 0;         ///< kicks and collisions detected (filter restarts)
  std::uint64_t clock_resets = 0;  ///< frames that restarted the tracker (clock_reset)
};

/// One robot track, for inspection.
struct RobotTrackInfo {
  TeamColor team = TeamColor::kYellow;
  int id = 0;
  std::uint64_t track_id = 0;  ///< unique per tracker: a robot back after a drop has a new one
  std::uint64_t updates = 0;   ///< detections taken
  double first_seen = 0;       ///< [s]
  double last_seen = 0;        ///< [s]
};

/// One ball track, for inspection.
struct BallTrackInfo {
  std::uint64_t track_id = 0;
  std::uint64_t updates = 0;
  double first_seen = 0;    ///< [s]
  double last_seen = 0;     ///< [s]
  bool primary = false;     ///< the one reported as the ball
  Vec2 pos = Vec2::Zero();  ///< position at last_seen [m]
};

/// Checks a frame's fields: camera id in 0..kMaxCameraId, finite times, positions, heights and
/// orientations, confidences in [0, 1], robot ids in 0..kMaxRobotId.
/// @throws InputError naming the camera, the frame number, the field (with its index) and the value.
void validateFrame(const CameraFrame& frame);

/// Checks a ball model as a geometry packet gives it (acc_slide, acc_roll < 0, k_switch in [0, 1]).
/// @throws InputError naming the field and the value.
void validateBallModel(const BallParams& model);

class Tracker {
 public:
  /// @pre `params` and `ball_model` validated (validateParams).
  Tracker(const TrackerParams& params, const BallParams& ball_model);

  /// Replaces the ball model, e.g. by the geometry packet's SSL_BallModelStraightTwoPhase; tracks
  /// keep their state. @throws InputError (validateBallModel); the model is unchanged then.
  void setBallModel(const BallParams& model);
  const BallParams& ballModel() const { return ball_model_; }
  const TrackerParams& params() const { return params_; }

  /// Takes one camera frame. @throws InputError when validateFrame refuses it (tracker unchanged).
  FrameVerdict addFrame(const CameraFrame& frame);

  /// The world state predicted to `t` [s, t_capture time base]: the robots present (confirmed and
  /// seen within robot_timeout of `t`), sorted yellow then blue by id, and the ball when one is
  /// confirmed. States are extrapolated from each track's last update (the ball by the two-phase
  /// model, robots at constant velocity); `ours` and `referee` are left empty.
  WorldState worldState(double t) const;

  /// The state at the newest accepted capture time (an empty state at t = 0 before any frame).
  WorldState worldState() const { return worldState(newest_capture_.value_or(0.0)); }

  /// The newest accepted t_capture [s]; none before the first frame.
  std::optional<double> newestCaptureTime() const { return newest_capture_; }

  const TrackerStats& stats() const { return stats_; }
  std::vector<RobotTrackInfo> robotTracks() const;
  std::vector<BallTrackInfo> ballTracks() const;

  /// Forgets every track, camera clock and counter (keeps the parameters and the ball model).
  void reset();

  static constexpr int kMaxBallTracks = 8;  ///< candidate balls kept at once

 private:
  struct RobotTrack {
    bool alive = false;
    RobotFilter filter;
    std::uint64_t track_id = 0;
    std::uint64_t updates = 0;
    double first_seen = 0;
    double last_seen = 0;
  };
  struct BallTrack {
    BallFilter filter;
    std::uint64_t track_id = 0;
    std::uint64_t updates = 0;
    double first_seen = 0;
  };
  struct CameraClock {
    bool seen = false;
    double last_capture = 0;
  };
  struct BallPair {
    double distance;
    int track;
    int detection;
  };
  static constexpr int kRobotSlots = 2 * (kMaxRobotId + 1);

  void dropUnseen(double t_now);
  void trackRobots(const CameraFrame& frame);
  void trackBalls(const CameraFrame& frame);
  void startBallTrack(double t, const Vec2& p_FB);
  void choosePrimaryBall(double t_now);

  TrackerParams params_;
  BallParams ball_model_;
  std::array<CameraClock, kMaxCameraId + 1> cameras_{};
  std::optional<double> newest_capture_;
  std::array<RobotTrack, kRobotSlots> robots_{};
  std::array<BallTrack, kMaxBallTracks> balls_{};
  int ball_count_ = 0;
  std::uint64_t primary_ball_id_ = 0;  // track_id of the reported ball; 0 for none
  std::uint64_t next_track_id_ = 1;
  TrackerStats stats_;
  // Scratch of trackBalls, kept to reuse its capacity (no allocation per frame once warm).
  std::vector<BallPair> ball_pairs_;
  enum class BallUse : unsigned char { kFree, kIgnored, kAssigned, kShadowed };
  std::vector<BallUse> ball_use_;
};

}  // namespace ssl
