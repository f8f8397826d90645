// IMU yaw calibration against vision: the offset Δθ of the paper's eq. (3), its drift, and the
// vision latency.
//
// The IMU's yaw frame is fixed at power-on, so θ^IMU = θ^SSL + Δθ (eq. (3)): Δθ = θ^IMU − θ^SSL.
// From a log of matched samples this header fits, per robot, Δθ(t) = a + b·(t − t_first) robustly
// (vision misdetections and 180° flips are rejected as outliers) in the circular sense, so an
// offset near ±π and a drift that crosses ±π are handled. It also estimates the vision latency L
// (the vision yaw stamped t is the true yaw at t − L) from the yaw rates of the two streams, and
// matches the two streams at that latency. Angles in rad, times in s, all yaw in the field frame
// of its own sensor. Not handled: roll/pitch (the IMU is mounted level), a drift that is not
// linear in time, a latency that changes during the log.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "ssltool/core/angles.hpp"

namespace ssl {

/// One matched pair of yaw readings of one robot. `vision_yaw_rad` is meaningful only when
/// `vision_seen` (NaN otherwise, as the parsers and matchStreams() leave it).
struct YawSample {
  double t_s;             ///< time stamp (s)
  int robot_id;           ///< robot id, ≥ 0
  double imu_yaw_rad;     ///< θ^IMU (rad), any value; wrapped on use
  double vision_yaw_rad;  ///< θ^SSL (rad), any value; wrapped on use
  bool vision_seen;       ///< false where vision did not see the robot
};

/// One IMU reading (the ~1 kHz stream sent up by the robot).
struct ImuSample {
  double t_s;          ///< time stamp (s)
  int robot_id;        ///< robot id, ≥ 0
  double imu_yaw_rad;  ///< θ^IMU (rad)
};

/// One vision reading (the ~74 Hz camera stream), stamped when it arrived.
struct VisionSample {
  double t_s;             ///< time stamp (s)
  int robot_id;           ///< robot id, ≥ 0
  double vision_yaw_rad;  ///< θ^SSL (rad); NaN when not seen
  bool vision_seen;       ///< false where vision did not see the robot
};

/// Tuning of calibrateYaw(). validate() enforces each range below.
struct YawCalibrationOptions {
  /// k of the rejection threshold max(k · 1.4826 · MAD, floor) on the circular residuals; > 0.
  double outlier_mad_factor = 3.5;
  /// Floor of the rejection threshold (rad), in (0, π). Default 2°.
  double outlier_floor_rad = 2.0 * kDeg;
  /// A robot with fewer inliers than this gets status too_few_samples; ≥ 2.
  std::size_t min_inliers = 3;
  /// Fit the drift b; when false, b = 0 and only the offset is fitted.
  bool fit_drift = true;
  /// Most reweighting rounds of the trimmed least squares; ≥ 1.
  int max_iterations = 30;
  /// Keep every sample's Δθ and verdict in YawCalibration::points (for plots).
  bool keep_points = false;

  /// @throws InputError naming the field, its value and the broken rule.
  void validate() const;
};

enum class YawCalibrationStatus {
  ok,               ///< every field is set
  too_few_samples,  ///< fewer than min_inliers inliers: the angle and drift fields are NaN
};

/// One seen sample of a robot as the fit saw it.
struct YawFitPoint {
  double t_s;        ///< time stamp (s)
  double delta_rad;  ///< Δθ unwrapped to within π of the fit at t_s (rad)
  bool inlier;       ///< false: rejected (misdetection, 180° flip)
};

/// Calibration of one robot. The fit is Δθ(t) = a + b·(t − t_first_s), Δθ = θ^IMU − θ^SSL.
struct YawCalibration {
  int robot_id;
  YawCalibrationStatus status;
  double offset_rad;        ///< Δθ at t_first_s, wrapped to (−π, π]
  double offset_end_rad;    ///< Δθ at t_last_s, wrapped to (−π, π]
  double offset_deg;        ///< offset_rad in degrees
  double drift_rad_per_s;   ///< b (rad/s)
  double rms_rad;           ///< RMS of the circular residuals of the inliers (rad)
  double t_first_s;         ///< first time stamp of the robot's seen samples (s)
  double t_last_s;          ///< last time stamp of the robot's seen samples (s)
  std::size_t samples;      ///< seen samples used (inliers + outliers)
  std::size_t outliers;     ///< seen samples rejected (misdetections, 180° flips)
  bool has_latency;         ///< whether latency_s was estimated (calibrateYawStreams sets it)
  double latency_s;         ///< vision latency used to match the streams (s); 0 without one
  std::vector<YawFitPoint> points;  ///< with options.keep_points and status ok: every seen sample
};

/// One calibration per robot id present in `samples` (seen or not), sorted by id. Only samples
/// with vision_seen enter the fit; they may come in any order (sorted by time per robot here).
///
/// Method, per robot: Δθ_i = wrap(θ^IMU_i − θ^SSL_i). Initial line: the samples are cut into up to
/// 50 windows of equal count; each window's circular median is unwrapped against the previous
/// accepted window (a jump over 0.5 rad rejects the window); a Theil–Sen line through the window
/// medians. Then trimmed least squares: residual r_i = wrap(Δθ_i − fit(t_i)); inliers are
/// |r_i| ≤ max(k · 1.4826 · median|r|, floor); the line is refitted to fit(t_i) + r_i of the
/// inliers, until the inlier set repeats. A robot whose seen samples span no time gets b = 0.
/// has_latency is false and latency_s 0 (calibrateYawStreams() sets them).
/// @pre every seen sample has finite t_s, imu_yaw_rad and vision_yaw_rad (the parsers ensure it).
/// @throws InputError when `options` is invalid.
std::vector<YawCalibration> calibrateYaw(std::span<const YawSample> samples, const YawCalibrationOptions& options);

/// Vision latency L (s) of one robot: the L in [0, max_latency_s] that maximises the Pearson
/// correlation between the vision yaw rate and the IMU yaw rate over the same interval shifted
/// back by L. Each rate is the turn over an interval of at least 0.1 s from one good vision
/// sample to a later one (averaging the noise down; rates over a single 13.5 ms frame let white
/// sensor noise move the peak by 10–20 ms). The IMU yaw is unwrapped, smoothed by a centred
/// moving average half a vision period wide each side, and interpolated linearly. Scanned at
/// step_s, then refined by a parabola through the best three; a best L at either end of the
/// range is returned as is. Vision outliers (a sample off by over 0.15 rad from the circular
/// median of its 11 neighbours, in θ^SSL − θ^IMU at L = 0) and gaps over 0.1 s are skipped.
/// @pre imu_t_s.size() == imu_yaw_rad.size(), vision_t_s.size() == vision_yaw_rad.size(), both
///      time series strictly increasing and finite, the IMU yaw turning under π between samples.
/// @throws InputError when max_latency_s or step_s is not positive or step_s > max_latency_s, when
///         more than kMaxScanSteps latencies would be tried (core/bounds.hpp), or when the streams overlap in fewer than 10 usable vision intervals or the yaw rate
///         never varies (the robot does not turn: no latency can be seen).
double estimateVisionLatency(std::span<const double> imu_t_s, std::span<const double> imu_yaw_rad,
                             std::span<const double> vision_t_s, std::span<const double> vision_yaw_rad,
                             double max_latency_s, double step_s);

/// For each vision sample (in input order), the IMU yaw of the same robot interpolated wrap-aware
/// (θ0 + s·wrap(θ1 − θ0)) at t − latency_s. A vision sample is dropped when that time is outside
/// the robot's IMU stream or between two IMU samples more than max_imu_gap_s apart. The IMU
/// samples may come in any order.
/// @pre latency_s and max_imu_gap_s finite, max_imu_gap_s > 0.
std::vector<YawSample> matchStreams(std::span<const ImuSample> imu, std::span<const VisionSample> vision,
                                    double latency_s, double max_imu_gap_s = 0.05);

/// The whole pipeline on two streams: the latency of each robot that turns enough
/// (estimateVisionLatency on its seen vision samples), their median as the one latency of the
/// vision system, matchStreams() at it, and calibrateYaw(). Every calibration gets has_latency and
/// latency_s set.
/// @throws InputError when `options` or the latency range is invalid, or when no robot lets the
///         latency be estimated.
std::vector<YawCalibration> calibrateYawStreams(std::span<const ImuSample> imu, std::span<const VisionSample> vision,
                                                const YawCalibrationOptions& options, double max_latency_s,
                                                double step_s);

}  // namespace ssl
