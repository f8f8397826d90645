// A camera model: the detections that up to 8 ssl-vision cameras would send of a known truth, with
// their noise and faults, for the tracker's tests, its benchmark, the sample log and later the
// built-in simulator.
//
// Each camera sees an axis-aligned rectangle of the field frame F (views overlap, cameraGrid) and
// takes frames at its own rate (60–75 Hz in the league) from its own first capture time. Each
// object whose centre lies in a camera's rectangle is detected, unless it drops out, at its true
// position plus the camera's calibration offset plus Gaussian noise (x and y independent), robots
// with their orientation plus Gaussian noise (or none); a frame may add false balls (misdetections,
// Poisson count, uniform in the view) with the real balls' confidence. Packets: t_sent = t_capture
// + processing latency (+ jitter); t_receive = t_sent + network latency (+ jitter), a packet may be
// lost (the frame number still counts) or delayed by 1–2 frame periods, so that it arrives after
// later ones (out of order). All of it from one seed: the same config and truth give the same frames.
// Units: m, s, rad, Hz; the receive clock equals the capture clock (no offset).
// Not modelled: lens distortion, occlusion of the ball by robots, heights, pixel quantisation.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/core/detection.hpp"

namespace ssl {

/// One camera: what it sees and when.
struct CameraView {
  int id = 0;                  ///< 0..kMaxCameraId, unique
  Vec2 min = Vec2::Zero();     ///< lower corner of the rectangle it sees [m]
  Vec2 max = Vec2::Zero();     ///< upper corner [m], > min on both axes
  double frame_rate = 75;      ///< [Hz], > 0
  double first_capture = 0;    ///< time of its first frame [s], finite
  Vec2 offset = Vec2::Zero();  ///< calibration error added to each detection [m]

  bool sees(const Vec2& p_F) const {
    return p_F.x() >= min.x() && p_F.x() <= max.x() && p_F.y() >= min.y() && p_F.y() <= max.y();
  }
};

struct CameraModelConfig {
  std::vector<CameraView> cameras;    ///< at least one
  double position_noise = 0.002;      ///< σ of each position coordinate [m], ≥ 0
  double orientation_noise = 0.02;    ///< σ of robot orientations [rad], ≥ 0
  double ball_dropout = 0.02;         ///< probability a visible ball is not detected, in [0, 1]
  double robot_dropout = 0.02;        ///< probability a visible robot is not detected, in [0, 1]
  double orientation_missing = 0;     ///< probability a robot detection has no orientation, in [0, 1]
  double false_balls = 0.01;          ///< mean number of false balls per frame, ≥ 0
  double packet_loss = 0.01;          ///< probability a frame's packet is lost, in [0, 1]
  double reorder = 0.01;              ///< probability a packet is delayed by 1–2 frame periods, in [0, 1]
  double processing_latency = 0.004;  ///< t_sent − t_capture, least [s], ≥ 0
  double network_latency = 0.001;     ///< t_receive − t_sent, least [s], ≥ 0
  double latency_jitter = 0.002;      ///< uniform extra on each latency, [0, jitter) [s], ≥ 0
  std::uint64_t seed = 1;
};

/// Checks a config: the rules in its field comments. @throws InputError naming the field (with the
/// camera's index) and the value.
void validateCameraModel(const CameraModelConfig& config);

/// `columns` × `rows` cameras tiling the field and its boundary (field.boundary_width_*), each
/// rectangle widened by overlap/2 over every inner edge, ids row by row from 0, all at
/// `frame_rate` with first captures spread evenly over one frame period.
/// @pre columns, rows ≥ 1, columns·rows ≤ kMaxCameraId + 1, overlap ≥ 0, frame_rate > 0.
std::vector<CameraView> cameraGrid(const FieldGeometry& field, int columns, int rows, double overlap,
                                   double frame_rate);

/// The cameras in time: one frame after another, in capture order (the lowest id first on ties).
class CameraModel {
 public:
  /// @throws InputError (validateCameraModel).
  explicit CameraModel(CameraModelConfig config);

  /// The capture time of the next frame of any camera [s].
  double nextCaptureTime() const;

  /// Takes the next frame from `truth`, the scene at nextCaptureTime(); none when its packet is lost.
  std::optional<ReceivedFrame> captureNext(const WorldState& truth);

  const CameraModelConfig& config() const { return config_; }

 private:
  std::size_t nextCamera() const;

  CameraModelConfig config_;
  std::vector<std::uint32_t> frame_counts_;
  std::mt19937_64 rng_;
};

/// Every frame captured in [0, t_end] from `truth_at(t)`, in arrival order (t_receive; camera id and
/// frame number on ties): what a receiver would log. @throws InputError (validateCameraModel).
std::vector<ReceivedFrame> recordFrames(const CameraModelConfig& config,
                                        const std::function<WorldState(double)>& truth_at, double t_end);

}  // namespace ssl
