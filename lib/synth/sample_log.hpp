// The sample log (data/logs/sample.log.gz, `ssltool log generate`): the scripted scene of issue #8
// (synth/scripted_scene.hpp: standardScene) seen by four cameras at 75 Hz through the camera model
// (sim/camera_model.hpp, its default noise and faults), with the game controller's referee
// messages and ssl-vision's geometry packets, as an SSL log (logfile/ssl_log.hpp). Known truth: what a
// tracker or a team's tool makes of it can be checked against sampleScene(field, ball_model).at(t).
//
// Clocks: t_capture and t_sent are the scene's clock (0 at the scene's start: a simulator's own
// clock); a message's receive timestamp is kSampleLogStart_ns + t_receive·1e9, the camera model's
// receive time (equal to the capture clock, plus latencies), so that seconds after the log's first
// message (the referee message at t = 0) are scene seconds.
// Messages, in receive order (referee before vision on ties):
//   vision 2014   every received detection frame; the first frame of camera 0 captured at or after
//                 each multiple of kSampleGeometryPeriod also carries the geometry packet (`field`
//                 and `ball_model`)
//   referee       every kSampleRefereePeriod from t = 0, and at each command change: the schedule of
//                 sampleRefereeSchedule(), teams "Sample Yellow" and "Sample Blue", goalkeepers
//                 kSampleYellowGoalkeeper and kSampleBlueGoalkeeper (robots of the scene throughout)
// Deterministic: the same field, ball model, seed and duration give the same bytes (gzip included).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/model/ball_params.hpp"
#include "ssltool/sim/camera_model.hpp"
#include "ssltool/sim/simulation.hpp"
#include "ssltool/synth/scripted_scene.hpp"

namespace ssl {

inline constexpr std::int64_t kSampleLogStart_ns = kSimEpoch_ns;  ///< 2024-07-03 09:46:40 UTC, as the simulator's
inline constexpr double kSampleGeometryPeriod = kSimGeometryPeriod;   ///< [s]
inline constexpr double kSampleRefereePeriod = kSimRefereePeriod;     ///< [s]
inline constexpr int kSampleYellowGoalkeeper = 1;
inline constexpr int kSampleBlueGoalkeeper = 2;

struct SampleLogOptions {
  std::uint64_t seed = 1;  ///< the camera model's seed
  double duration = 15;    ///< [s], in (0, 3600]; the scene goes on (robots driving, the ball at rest) past its 15 s
};

/// One step of the referee's schedule: from `t` on, this stage and command.
struct SampleRefereeStep {
  double t = 0;  ///< [s, scene clock]
  std::string stage;
  std::string command;
};

/// HALT → STOP → PREPARE_KICKOFF_YELLOW (NORMAL_FIRST_HALF_PRE) → NORMAL_START just before the
/// first kick (NORMAL_FIRST_HALF) → STOP → FORCE_START → HALT near the end of the 15 s scene.
std::vector<SampleRefereeStep> sampleRefereeSchedule();

/// The scene: standardScene(field) with the ball model `ball_model`.
ScriptedScene sampleScene(const FieldGeometry& field, const BallParams& ball_model);

/// The cameras: the simulator's (sim/simulation.hpp: simCameraConfig, a 2 × 2 grid with 0.4 m
/// overlap at 75 Hz, the camera model's default noise and faults), `seed`.
CameraModelConfig sampleCameraConfig(const FieldGeometry& field, std::uint64_t seed);

/// Writes the sample log to `path` (gzip when it ends in .gz), atomically; returns the messages
/// written. @throws InputError for a duration outside (0, 3600]; std::runtime_error when the file
/// cannot be written.
std::uint64_t writeSampleLog(const std::string& path, const FieldGeometry& field, const BallParams& ball_model,
                             const SampleLogOptions& options);

}  // namespace ssl
