#include "ssltool/world/tracker.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ssltool/core/error.hpp"

namespace ssl {
namespace {

int robotSlot(TeamColor team, int id) { return (team == TeamColor::kYellow ? 0 : kMaxRobotId + 1) + id; }

TeamColor slotTeam(int slot) { return slot <= kMaxRobotId ? TeamColor::kYellow : TeamColor::kBlue; }

int slotId(int slot) { return slot % (kMaxRobotId + 1); }

}  // namespace

void validateFrame(const CameraFrame& frame) {
  const std::string where = fmt::format("camera frame (camera {}, frame {})", frame.camera_id, frame.frame_number);
  auto fail = [&](const std::string& field, const std::string& rule, const std::string& value) {
    throw InputError(fmt::format("{}: {}: expected {}, got {}", where, field, rule, value));
  };
  if (frame.camera_id < 0 || frame.camera_id > kMaxCameraId) {
    fail("camera_id", fmt::format("0..{}", kMaxCameraId), std::to_string(frame.camera_id));
  }
  if (!std::isfinite(frame.t_capture)) fail("t_capture", "a finite time", fmt::format("{}", frame.t_capture));
  if (!std::isfinite(frame.t_sent)) fail("t_sent", "a finite time", fmt::format("{}", frame.t_sent));
  auto checkConfidence = [&](const std::string& field, double c) {
    if (!(c >= 0 && c <= 1)) fail(field, "a number in [0, 1]", fmt::format("{}", c));
  };
  for (std::size_t i = 0; i < frame.balls.size(); ++i) {
    const BallDetection& b = frame.balls[i];
    if (!allFinite(b.pos)) fail(fmt::format("balls[{}].pos", i), "finite", fmt::format("({}, {})", b.pos.x(), b.pos.y()));
    if (!std::isfinite(b.z)) fail(fmt::format("balls[{}].z", i), "finite", fmt::format("{}", b.z));
    checkConfidence(fmt::format("balls[{}].confidence", i), b.confidence);
  }
  for (std::size_t i = 0; i < frame.robots.size(); ++i) {
    const RobotDetection& r = frame.robots[i];
    if (r.id < 0 || r.id > kMaxRobotId)
      fail(fmt::format("robots[{}].id", i), fmt::format("0..{}", kMaxRobotId), std::to_string(r.id));
    if (!allFinite(r.pos)) fail(fmt::format("robots[{}].pos", i), "finite", fmt::format("({}, {})", r.pos.x(), r.pos.y()));
    if (r.orientation && !std::isfinite(*r.orientation)) {
      fail(fmt::format("robots[{}].orientation", i), "finite", fmt::format("{}", *r.orientation));
    }
    checkConfidence(fmt::format("robots[{}].confidence", i), r.confidence);
  }
}

void validateBallModel(const BallParams& model) {
  auto fail = [](std::string_view field, std::string_view rule, double value) {
    throw InputError(fmt::format("ball model: {}: expected {}, got {}", field, rule, value));
  };
  if (!(std::isfinite(model.acc_slide) && model.acc_slide < 0)) fail("acc_slide", "a negative number", model.acc_slide);
  if (!(std::isfinite(model.acc_roll) && model.acc_roll < 0)) fail("acc_roll", "a negative number", model.acc_roll);
  if (!(model.k_switch >= 0 && model.k_switch <= 1)) fail("k_switch", "a number in [0, 1]", model.k_switch);
}

Tracker::Tracker(const TrackerParams& params, const BallParams& ball_model) : params_(params), ball_model_(ball_model) {
  SSL_DEMAND(params.max_frame_lag > 0 && params.ball_pos_noise > 0 && params.robot_pos_noise > 0 &&
             params.robot_angle_noise > 0 && params.ball_timeout > 0 && params.robot_timeout > 0);
  SSL_DEMAND(ball_model.acc_slide < 0 && ball_model.acc_roll < 0);
}

void Tracker::setBallModel(const BallParams& model) {
  validateBallModel(model);
  ball_model_ = model;
}

void Tracker::reset() {
  cameras_ = {};
  newest_capture_.reset();
  robots_ = {};
  balls_ = {};
  ball_count_ = 0;
  primary_ball_id_ = 0;
  next_track_id_ = 1;
  stats_ = {};
}

FrameVerdict Tracker::addFrame(const CameraFrame& frame) {
  validateFrame(frame);
  if (newest_capture_ && frame.t_capture < *newest_capture_ - params_.clock_reset) {
    // Case: the capture clock jumped back (vision restarted): start over with this frame.
    const TrackerStats kept = stats_;
    const std::uint64_t next_id = next_track_id_;
    reset();
    stats_ = kept;
    next_track_id_ = next_id;  // track ids stay unique over the reset
    ++stats_.clock_resets;
  }
  CameraClock& clock = cameras_[static_cast<std::size_t>(frame.camera_id)];
  if (clock.seen && frame.t_capture <= clock.last_capture) {
    ++stats_.frames_out_of_order;
    return FrameVerdict::kOutOfOrder;
  }
  if (newest_capture_ && frame.t_capture < *newest_capture_ - params_.max_frame_lag) {
    ++stats_.frames_stale;
    return FrameVerdict::kStale;
  }
  clock.seen = true;
  clock.last_capture = frame.t_capture;
  newest_capture_ = std::max(newest_capture_.value_or(frame.t_capture), frame.t_capture);
  ++stats_.frames_accepted;

  dropUnseen(*newest_capture_);
  trackRobots(frame);
  trackBalls(frame);
  choosePrimaryBall(*newest_capture_);
  return FrameVerdict::kAccepted;
}

void Tracker::dropUnseen(double t_now) {
  for (RobotTrack& track : robots_) {
    if (track.alive && t_now - track.last_seen > params_.robot_timeout) {
      track.alive = false;
      ++stats_.robot_tracks_dropped;
    }
  }
  int kept = 0;
  for (int i = 0; i < ball_count_; ++i) {
    if (t_now - balls_[static_cast<std::size_t>(i)].filter.lastSeen() > params_.ball_timeout) {
      ++stats_.ball_tracks_dropped;
      continue;
    }
    balls_[static_cast<std::size_t>(kept++)] = balls_[static_cast<std::size_t>(i)];
  }
  ball_count_ = kept;
}

void Tracker::trackRobots(const CameraFrame& frame) {
  const double t = frame.t_capture;
  // Per robot slot, the detection nearest the track's prediction (the most confident for a robot
  // without a track; the first on ties).
  std::array<int, kRobotSlots> best;
  std::array<double, kRobotSlots> best_score;
  best.fill(-1);
  for (std::size_t i = 0; i < frame.robots.size(); ++i) {
    const RobotDetection& d = frame.robots[i];
    if (d.confidence < params_.min_confidence) {
      ++stats_.detections_low_confidence;
      continue;
    }
    const auto slot = static_cast<std::size_t>(robotSlot(d.team, d.id));
    const RobotTrack& track = robots_[slot];
    const double score = track.alive ? (d.pos - track.filter.predictedPosition(t)).norm() : -d.confidence;
    if (best[slot] >= 0) {
      ++stats_.robot_duplicates;
      if (score >= best_score[slot]) continue;
    }
    best[slot] = static_cast<int>(i);
    best_score[slot] = score;
  }
  for (std::size_t slot = 0; slot < best.size(); ++slot) {
    if (best[slot] < 0) continue;
    const RobotDetection& d = frame.robots[static_cast<std::size_t>(best[slot])];
    RobotTrack& track = robots_[slot];
    if (!track.alive) {
      track = RobotTrack{true, RobotFilter(params_, t, d.pos, d.orientation), next_track_id_++, 1, t, t};
      ++stats_.robot_tracks_started;
      continue;
    }
    const double unseen = std::max(0.0, t - track.last_seen);
    const double gate = params_.robot_gate + 0.5 * params_.robot_gate_accel * unseen * unseen;
    if (best_score[slot] > gate) {
      ++stats_.robot_rejected;
      continue;
    }
    track.filter.update(params_, t, d.pos, d.orientation);
    ++track.updates;
    track.last_seen = std::max(track.last_seen, t);
  }
}

void Tracker::startBallTrack(double t, const Vec2& p_FB) {
  int slot = ball_count_;
  if (ball_count_ == kMaxBallTracks) {
    // Full: replace the candidate with the fewest detections (the least recently seen on ties),
    // never the reported ball.
    slot = -1;
    for (int i = 0; i < ball_count_; ++i) {
      if (balls_[static_cast<std::size_t>(i)].track_id == primary_ball_id_) continue;
      const BallTrack& b = balls_[static_cast<std::size_t>(i)];
      if (slot < 0) {
        slot = i;
        continue;
      }
      const BallTrack& w = balls_[static_cast<std::size_t>(slot)];
      if (b.updates < w.updates || (b.updates == w.updates && b.filter.lastSeen() < w.filter.lastSeen())) slot = i;
    }
    ++stats_.ball_tracks_dropped;
  } else {
    ++ball_count_;
  }
  balls_[static_cast<std::size_t>(slot)] = BallTrack{BallFilter(params_, t, p_FB), next_track_id_++, 1, t};
  ++stats_.ball_tracks_started;
}

void Tracker::trackBalls(const CameraFrame& frame) {
  const double t = frame.t_capture;
  const auto n = frame.balls.size();
  ball_pairs_.clear();
  ball_use_.assign(n, BallUse::kFree);
  for (std::size_t i = 0; i < n; ++i) {
    if (frame.balls[i].confidence < params_.min_confidence) {
      ++stats_.detections_low_confidence;
      ball_use_[i] = BallUse::kIgnored;
      continue;
    }
    for (int j = 0; j < ball_count_; ++j) {
      const BallFilter& f = balls_[static_cast<std::size_t>(j)].filter;
      const double distance = (frame.balls[i].pos - f.predictedPosition(ball_model_, t)).norm();
      if (distance <= f.gateRadius(params_, t)) ball_pairs_.push_back({distance, j, static_cast<int>(i)});
    }
  }
  std::sort(ball_pairs_.begin(), ball_pairs_.end(), [](const BallPair& a, const BallPair& b) {
    if (a.distance != b.distance) return a.distance < b.distance;
    if (a.track != b.track) return a.track < b.track;
    return a.detection < b.detection;
  });
  std::array<bool, kMaxBallTracks> track_taken{};
  for (const BallPair& pair : ball_pairs_) {
    const auto d = static_cast<std::size_t>(pair.detection);
    const auto j = static_cast<std::size_t>(pair.track);
    if (ball_use_[d] == BallUse::kAssigned) continue;
    if (track_taken[j]) {
      ball_use_[d] = BallUse::kShadowed;
      continue;
    }
    track_taken[j] = true;
    ball_use_[d] = BallUse::kAssigned;
    BallTrack& track = balls_[j];
    if (track.filter.update(params_, ball_model_, t, frame.balls[d].pos) == BallFilter::Outcome::kKickReset) {
      ++stats_.kicks;
    }
    ++track.updates;
  }
  std::array<Vec2, kMaxBallTracks> started_at;
  std::size_t started = 0;
  for (std::size_t i = 0; i < n; ++i) {
    // A detection in the gate of a track that took a nearer one is a duplicate (a second camera's
    // view in the same frame, or a misdetection beside the ball); one in no gate starts a candidate.
    if (ball_use_[i] == BallUse::kShadowed) ++stats_.ball_duplicates;
    if (ball_use_[i] != BallUse::kFree) continue;
    // Nor does one next to a candidate this frame started.
    bool near_new = false;
    for (std::size_t j = 0; j < started; ++j)
      near_new = near_new || (frame.balls[i].pos - started_at[j]).norm() <= params_.ball_gate;
    if (near_new) {
      ++stats_.ball_duplicates;
      continue;
    }
    startBallTrack(t, frame.balls[i].pos);
    if (started < started_at.size()) started_at[started++] = frame.balls[i].pos;
  }
}

void Tracker::choosePrimaryBall(double t_now) {
  const auto confirm = static_cast<std::uint64_t>(params_.ball_confirm_updates);
  bool any_fresh = false;
  for (int i = 0; i < ball_count_; ++i) {
    const BallTrack& b = balls_[static_cast<std::size_t>(i)];
    any_fresh = any_fresh || (b.updates >= confirm && t_now - b.filter.lastSeen() <= params_.ball_stale_time);
  }
  const BallTrack* primary = nullptr;
  for (int i = 0; i < ball_count_; ++i) {
    const BallTrack& b = balls_[static_cast<std::size_t>(i)];
    if (b.updates < confirm) continue;
    if (any_fresh && t_now - b.filter.lastSeen() > params_.ball_stale_time) continue;
    if (primary == nullptr || b.updates > primary->updates ||
        (b.updates == primary->updates && b.track_id < primary->track_id)) {
      primary = &b;
    }
  }
  primary_ball_id_ = primary == nullptr ? 0 : primary->track_id;
}

WorldState Tracker::worldState(double t) const {
  WorldState state;
  state.t = t;
  const auto confirm = static_cast<std::uint64_t>(params_.robot_confirm_updates);
  for (std::size_t slot = 0; slot < robots_.size(); ++slot) {
    const RobotTrack& track = robots_[slot];
    if (!track.alive || track.updates < confirm || t - track.last_seen > params_.robot_timeout) continue;
    RobotState r = track.filter.stateAt(t);
    r.team = slotTeam(static_cast<int>(slot));
    r.id = slotId(static_cast<int>(slot));
    state.robots.push_back(r);
  }
  for (int i = 0; i < ball_count_; ++i) {
    const BallTrack& b = balls_[static_cast<std::size_t>(i)];
    if (b.track_id != primary_ball_id_) continue;
    if (t - b.filter.lastSeen() <= params_.ball_timeout) state.ball = b.filter.stateAt(ball_model_, t);
  }
  return state;
}

std::vector<RobotTrackInfo> Tracker::robotTracks() const {
  std::vector<RobotTrackInfo> out;
  for (std::size_t slot = 0; slot < robots_.size(); ++slot) {
    const RobotTrack& t = robots_[slot];
    if (!t.alive) continue;
    out.push_back({slotTeam(static_cast<int>(slot)), slotId(static_cast<int>(slot)), t.track_id, t.updates,
                   t.first_seen, t.last_seen});
  }
  return out;
}

std::vector<BallTrackInfo> Tracker::ballTracks() const {
  std::vector<BallTrackInfo> out;
  for (int i = 0; i < ball_count_; ++i) {
    const BallTrack& b = balls_[static_cast<std::size_t>(i)];
    out.push_back({b.track_id, b.updates, b.first_seen, b.filter.lastSeen(), b.track_id == primary_ball_id_,
                   b.filter.stateAt(ball_model_, b.filter.lastSeen()).pos});
  }
  return out;
}

}  // namespace ssl
