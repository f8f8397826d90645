#include "ssltool/sim/camera_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"

namespace ssl {
namespace {

[[noreturn]] void fail(const std::string& field, std::string_view rule, const std::string& value) {
  throw InputError(fmt::format("camera model: {}: expected {}, got {}", field, rule, value));
}

}  // namespace

void validateCameraModel(const CameraModelConfig& c) {
  if (c.cameras.empty()) fail("cameras", "at least one camera", "none");
  for (std::size_t i = 0; i < c.cameras.size(); ++i) {
    const CameraView& v = c.cameras[i];
    const std::string at = fmt::format("cameras[{}]", i);
    if (v.id < 0 || v.id > kMaxCameraId) fail(at + ".id", fmt::format("0..{}", kMaxCameraId), std::to_string(v.id));
    for (std::size_t j = 0; j < i; ++j) {
      if (c.cameras[j].id == v.id)
        fail(at + ".id", fmt::format("unique (cameras[{}] has it)", j), std::to_string(v.id));
    }
    if (!(allFinite(v.min) && allFinite(v.max) && v.min.x() < v.max.x() && v.min.y() < v.max.y())) {
      fail(at + ".max", "finite corners with max > min on both axes",
           fmt::format("min ({}, {}), max ({}, {})", v.min.x(), v.min.y(), v.max.x(), v.max.y()));
    }
    if (!(std::isfinite(v.frame_rate) && v.frame_rate > 0))
      fail(at + ".frame_rate", "a positive number", fmt::format("{}", v.frame_rate));
    if (!std::isfinite(v.first_capture))
      fail(at + ".first_capture", "a finite number", fmt::format("{}", v.first_capture));
    if (!allFinite(v.offset)) fail(at + ".offset", "finite", fmt::format("({}, {})", v.offset.x(), v.offset.y()));
  }
  const std::pair<const char*, double> non_negative[] = {
      {"position_noise", c.position_noise},   {"orientation_noise", c.orientation_noise},
      {"false_balls", c.false_balls},         {"processing_latency", c.processing_latency},
      {"network_latency", c.network_latency}, {"latency_jitter", c.latency_jitter}};
  for (const auto& [name, v] : non_negative) {
    if (!(std::isfinite(v) && v >= 0)) fail(name, "a number >= 0", fmt::format("{}", v));
  }
  const std::pair<const char*, double> probabilities[] = {{"ball_dropout", c.ball_dropout},
                                                          {"robot_dropout", c.robot_dropout},
                                                          {"orientation_missing", c.orientation_missing},
                                                          {"packet_loss", c.packet_loss},
                                                          {"reorder", c.reorder}};
  for (const auto& [name, v] : probabilities) {
    if (!(v >= 0 && v <= 1)) fail(name, "a probability in [0, 1]", fmt::format("{}", v));
  }
}

std::vector<CameraView> cameraGrid(const FieldGeometry& field, int columns, int rows, double overlap,
                                   double frame_rate) {
  SSL_DEMAND(columns >= 1 && rows >= 1 && columns * rows <= kMaxCameraId + 1);
  SSL_DEMAND(overlap >= 0 && frame_rate > 0);
  const double x0 = -0.5 * field.length - field.boundary_width_goal;
  const double y0 = -0.5 * field.width - field.boundary_width_touch;
  const double w = (field.length + 2 * field.boundary_width_goal) / columns;
  const double h = (field.width + 2 * field.boundary_width_touch) / rows;
  const int n = columns * rows;
  std::vector<CameraView> views;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      CameraView v;
      v.id = r * columns + c;
      v.min = Vec2(x0 + c * w - (c > 0 ? 0.5 * overlap : 0.0), y0 + r * h - (r > 0 ? 0.5 * overlap : 0.0));
      v.max = Vec2(x0 + (c + 1) * w + (c + 1 < columns ? 0.5 * overlap : 0.0),
                   y0 + (r + 1) * h + (r + 1 < rows ? 0.5 * overlap : 0.0));
      v.frame_rate = frame_rate;
      v.first_capture = static_cast<double>(v.id) / (n * frame_rate);
      views.push_back(v);
    }
  }
  return views;
}

CameraModel::CameraModel(CameraModelConfig config)
    : config_(std::move(config)), frame_counts_(config_.cameras.size(), 0), rng_(config_.seed) {
  validateCameraModel(config_);
}

std::size_t CameraModel::nextCamera() const {
  std::size_t best = 0;
  double best_t = 0;
  for (std::size_t i = 0; i < config_.cameras.size(); ++i) {
    const CameraView& v = config_.cameras[i];
    const double t = v.first_capture + frame_counts_[i] / v.frame_rate;
    if (i == 0 || t < best_t || (t == best_t && v.id < config_.cameras[best].id)) {
      best = i;
      best_t = t;
    }
  }
  return best;
}

double CameraModel::nextCaptureTime() const {
  const std::size_t i = nextCamera();
  return config_.cameras[i].first_capture + frame_counts_[i] / config_.cameras[i].frame_rate;
}

std::optional<ReceivedFrame> CameraModel::captureNext(const WorldState& truth) {
  const std::size_t i = nextCamera();
  const CameraView& view = config_.cameras[i];
  const std::uint32_t number = frame_counts_[i]++;
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto confidence = [&] { return 0.7 + 0.3 * unit(rng_); };

  ReceivedFrame out;
  CameraFrame& f = out.frame;
  f.camera_id = view.id;
  f.frame_number = number;
  f.t_capture = view.first_capture + number / view.frame_rate;
  const double sigma = config_.position_noise;
  auto measure = [&](const Vec2& p) { return Vec2(p + view.offset + sigma * Vec2(noise(rng_), noise(rng_))); };

  if (truth.ball && view.sees(truth.ball->pos) && unit(rng_) >= config_.ball_dropout) {
    f.balls.push_back(BallDetection{measure(truth.ball->pos), 0.0, confidence()});
  }
  std::poisson_distribution<int> false_count(config_.false_balls);
  const int n_false = config_.false_balls > 0 ? false_count(rng_) : 0;
  for (int k = 0; k < n_false; ++k) {
    const Vec2 p(view.min.x() + (view.max.x() - view.min.x()) * unit(rng_),
                 view.min.y() + (view.max.y() - view.min.y()) * unit(rng_));
    f.balls.push_back(BallDetection{p, 0.0, confidence()});
  }
  for (const RobotState& r : truth.robots) {
    if (!view.sees(r.pos) || unit(rng_) < config_.robot_dropout) continue;
    RobotDetection d;
    d.team = r.team;
    d.id = r.id;
    d.pos = measure(r.pos);
    if (unit(rng_) >= config_.orientation_missing) {
      d.orientation = wrapAngle(r.orientation + config_.orientation_noise * noise(rng_));
    }
    d.confidence = confidence();
    f.robots.push_back(d);
  }

  f.t_sent = f.t_capture + config_.processing_latency + config_.latency_jitter * unit(rng_);
  out.t_receive = f.t_sent + config_.network_latency + config_.latency_jitter * unit(rng_);
  if (unit(rng_) < config_.reorder) out.t_receive += (1.0 + unit(rng_)) / view.frame_rate;
  if (unit(rng_) < config_.packet_loss) return std::nullopt;
  return out;
}

std::vector<ReceivedFrame> recordFrames(const CameraModelConfig& config,
                                        const std::function<WorldState(double)>& truth_at, double t_end) {
  CameraModel model(config);
  std::vector<ReceivedFrame> frames;
  while (model.nextCaptureTime() <= t_end) {
    const double t = model.nextCaptureTime();
    if (std::optional<ReceivedFrame> f = model.captureNext(truth_at(t))) frames.push_back(std::move(*f));
  }
  std::stable_sort(frames.begin(), frames.end(), [](const ReceivedFrame& a, const ReceivedFrame& b) {
    if (a.t_receive != b.t_receive) return a.t_receive < b.t_receive;
    if (a.frame.camera_id != b.frame.camera_id) return a.frame.camera_id < b.frame.camera_id;
    return a.frame.frame_number < b.frame.frame_number;
  });
  return frames;
}

}  // namespace ssl
