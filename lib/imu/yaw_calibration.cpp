#include "ssltool/imu/yaw_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>

#include <fmt/format.h>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"

namespace ssl {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMadToSigma = 1.4826;            // σ of a normal distribution per MAD
constexpr std::size_t kMaxWindows = 50;           // windows of the initial line
constexpr std::size_t kMinWindowSamples = 20;     // fewest samples per window
constexpr std::size_t kMedianCandidates = 64;     // candidates tried by the circular median
constexpr double kWindowJump_rad = 0.5;           // largest change of Δθ between two windows
constexpr double kLatencyOutlierGate_rad = 0.15;  // vision outlier gate of the latency estimate
constexpr std::size_t kLatencyHampelHalf = 5;     // neighbours on each side in that gate
constexpr double kLatencyMaxGap_s = 0.1;          // longest gap between good vision samples in a rate
constexpr double kLatencyRateBaseline_s = 0.1;    // shortest interval a yaw rate is taken over
constexpr std::size_t kLatencyMinIntervals = 10;

double median(std::vector<double> values) {
  SSL_DEMAND(!values.empty());
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

/// The candidate among (up to kMedianCandidates of) `angles_rad` minimising Σ|wrap(a − m)|.
double circularMedian(std::span<const double> angles_rad) {
  SSL_DEMAND(!angles_rad.empty());
  const std::size_t n = angles_rad.size();
  const std::size_t stride = std::max<std::size_t>(1, n / kMedianCandidates);
  double best = angles_rad[0];
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < n; c += stride) {
    double cost = 0.0;
    for (double a : angles_rad) cost += std::abs(angleDifference(a, angles_rad[c]));
    if (cost < best_cost) {
      best_cost = cost;
      best = angles_rad[c];
    }
  }
  return best;
}

struct Line {
  double a = 0.0;  // value at t0 (rad, unwrapped)
  double b = 0.0;  // slope (rad/s)
};

/// Initial robust line through window circular medians (Theil–Sen), see calibrateYaw().
Line initialLine(std::span<const double> t_s, std::span<const double> d_rad, double t0_s, bool fit_drift) {
  const std::size_t n = t_s.size();
  const std::size_t windows = std::clamp<std::size_t>(n / kMinWindowSamples, 1, kMaxWindows);
  std::vector<double> medians, centres;
  for (std::size_t w = 0; w < windows; ++w) {
    const std::size_t begin = n * w / windows, end = n * (w + 1) / windows;
    medians.push_back(circularMedian(d_rad.subspan(begin, end - begin)));
    centres.push_back(0.5 * (t_s[begin] + t_s[end - 1]) - t0_s);
  }
  // Unwrap relative to a robust reference: the circular median of the first few windows, then
  // the last accepted window, so one corrupt window neither shifts nor breaks the sequence.
  const std::size_t head = std::min<std::size_t>(5, windows);
  double reference = circularMedian(std::span<const double>(medians).first(head));
  std::vector<double> x, y;
  for (std::size_t w = 0; w < windows; ++w) {
    const double jump = angleDifference(medians[w], reference);
    if (std::abs(jump) > kWindowJump_rad) continue;
    reference += jump;
    x.push_back(centres[w]);
    y.push_back(reference);
  }
  if (x.empty()) {  // every window jumped: fall back to a constant
    return {reference, 0.0};
  }
  Line line;
  if (fit_drift && x.size() >= 2) {
    std::vector<double> slopes;
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (std::size_t j = i + 1; j < x.size(); ++j) {
        if (x[j] > x[i]) slopes.push_back((y[j] - y[i]) / (x[j] - x[i]));
      }
    }
    if (!slopes.empty()) line.b = median(std::move(slopes));
  }
  std::vector<double> intercepts(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) intercepts[i] = y[i] - line.b * x[i];
  line.a = median(std::move(intercepts));
  return line;
}

/// Least-squares line through (x_i, y_i) of the inliers; slope 0 when !fit_drift or x constant.
Line leastSquares(std::span<const double> x, std::span<const double> y, const std::vector<char>& inlier,
                  bool fit_drift) {
  double n = 0.0, sx = 0.0, sy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!inlier[i]) continue;
    n += 1.0;
    sx += x[i];
    sy += y[i];
  }
  SSL_DEMAND(n > 0.0);
  const double mx = sx / n, my = sy / n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!inlier[i]) continue;
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  Line line;
  // A span under a microsecond carries no drift information.
  if (fit_drift && sxx > 1e-12 * n) line.b = sxy / sxx;
  line.a = my - line.b * mx;
  return line;
}

YawCalibration calibrateOne(int robot_id, std::vector<YawSample> seen, const YawCalibrationOptions& options) {
  YawCalibration cal{robot_id, YawCalibrationStatus::too_few_samples, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN,
                     seen.size(), 0, false, 0.0, {}};
  if (seen.empty()) return cal;
  std::stable_sort(seen.begin(), seen.end(), [](const YawSample& l, const YawSample& r) { return l.t_s < r.t_s; });
  const std::size_t n = seen.size();
  const double t0 = seen.front().t_s;
  cal.t_first_s = t0;
  cal.t_last_s = seen.back().t_s;
  std::vector<double> t(n), x(n), d(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = seen[i].t_s;
    x[i] = t[i] - t0;
    d[i] = angleDifference(seen[i].imu_yaw_rad, seen[i].vision_yaw_rad);
  }
  Line line = initialLine(t, d, t0, options.fit_drift);

  std::vector<double> r(n), u(n), abs_r(n);
  std::vector<char> inlier(n, 1), previous;
  std::size_t inliers = 0;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    for (std::size_t i = 0; i < n; ++i) {
      const double fit = line.a + line.b * x[i];
      r[i] = angleDifference(d[i], fit);
      u[i] = fit + r[i];
      abs_r[i] = std::abs(r[i]);
    }
    const double threshold =
        std::max(options.outlier_mad_factor * kMadToSigma * median(abs_r), options.outlier_floor_rad);
    inliers = 0;
    for (std::size_t i = 0; i < n; ++i) {
      inlier[i] = abs_r[i] <= threshold ? 1 : 0;
      inliers += inlier[i] ? 1 : 0;
    }
    if (inliers < options.min_inliers || inliers == 0) break;
    if (inlier == previous) break;
    previous = inlier;
    line = leastSquares(x, u, inlier, options.fit_drift);
  }
  cal.outliers = n - inliers;
  if (inliers < options.min_inliers || inliers == 0) return cal;

  double sum_sq = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!inlier[i]) continue;
    const double res = angleDifference(d[i], line.a + line.b * x[i]);
    sum_sq += res * res;
  }
  cal.status = YawCalibrationStatus::ok;
  cal.offset_rad = wrapAngle(line.a);
  cal.offset_end_rad = wrapAngle(line.a + line.b * (cal.t_last_s - t0));
  cal.offset_deg = cal.offset_rad / kDeg;
  cal.drift_rad_per_s = line.b;
  cal.rms_rad = std::sqrt(sum_sq / static_cast<double>(inliers));
  if (options.keep_points) {
    cal.points.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double fit = line.a + line.b * x[i];
      cal.points.push_back({t[i], fit + angleDifference(d[i], fit), inlier[i] != 0});
    }
  }
  return cal;
}

/// Unwrapped copy of a yaw series: each step is the smallest rotation.
std::vector<double> unwrap(std::span<const double> yaw_rad) {
  std::vector<double> out(yaw_rad.size());
  for (std::size_t i = 0; i < yaw_rad.size(); ++i) {
    out[i] = i == 0 ? yaw_rad[0] : out[i - 1] + angleDifference(yaw_rad[i], yaw_rad[i - 1]);
  }
  return out;
}

/// Centred moving average of (t, y) over |t_j − t_i| ≤ half_width_s (y taken relative to y[0]).
std::vector<double> smooth(std::span<const double> t, const std::vector<double>& y, double half_width_s) {
  const std::size_t n = y.size();
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + (y[i] - y[0]);
  std::vector<double> out(n);
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (t[i] - t[lo] > half_width_s) ++lo;
    while (hi < n && t[hi] - t[i] <= half_width_s) ++hi;
    // Keep the window symmetric in count so a ramp is not shifted near gaps and the ends.
    const std::size_t half = std::min(i - lo, hi - 1 - i);
    const std::size_t a = i - half, b = i + half + 1;
    out[i] = y[0] + (prefix[b] - prefix[a]) / static_cast<double>(b - a);
  }
  return out;
}

/// Linear interpolation of (t, y) at `at`. @pre t.front() ≤ at ≤ t.back(), t increasing.
double interpolate(std::span<const double> t, std::span<const double> y, double at) {
  auto it = std::upper_bound(t.begin(), t.end(), at);
  if (it == t.end()) return y.back();
  if (it == t.begin()) return y.front();
  const std::size_t hi = static_cast<std::size_t>(it - t.begin()), lo = hi - 1;
  const double s = (at - t[lo]) / (t[hi] - t[lo]);
  return y[lo] + s * (y[hi] - y[lo]);
}

void validateLatencyRange(double max_latency_s, double step_s) {
  if (!(std::isfinite(max_latency_s) && max_latency_s > 0.0)) {
    throw InputError(fmt::format("max latency: expected a positive number of seconds, got {}", max_latency_s));
  }
  if (!(std::isfinite(step_s) && step_s > 0.0 && step_s <= max_latency_s)) {
    throw InputError(
        fmt::format("latency step: expected a positive number of seconds up to the max latency {}, got {}",
                    max_latency_s, step_s));
  }
  checkCap(max_latency_s / step_s, kMaxScanSteps, "max latency: ", "latencies to try (max latency / step)");
}

}  // namespace

void YawCalibrationOptions::validate() const {
  if (!(std::isfinite(outlier_mad_factor) && outlier_mad_factor > 0.0)) {
    throw InputError(fmt::format("outlier_mad_factor: expected a positive number, got {}", outlier_mad_factor));
  }
  if (!(std::isfinite(outlier_floor_rad) && outlier_floor_rad > 0.0 && outlier_floor_rad < kPi)) {
    throw InputError(fmt::format("outlier_floor_rad: expected a number in (0, pi), got {}", outlier_floor_rad));
  }
  if (min_inliers < 2) {
    throw InputError(fmt::format("min_inliers: expected at least 2, got {}", min_inliers));
  }
  if (max_iterations < 1) {
    throw InputError(fmt::format("max_iterations: expected at least 1, got {}", max_iterations));
  }
}

std::vector<YawCalibration> calibrateYaw(std::span<const YawSample> samples, const YawCalibrationOptions& options) {
  options.validate();
  std::map<int, std::vector<YawSample>> seen_by_robot;
  for (const YawSample& s : samples) {
    std::vector<YawSample>& seen = seen_by_robot[s.robot_id];
    if (s.vision_seen) seen.push_back(s);
  }
  std::vector<YawCalibration> out;
  out.reserve(seen_by_robot.size());
  for (auto& [id, seen] : seen_by_robot) out.push_back(calibrateOne(id, std::move(seen), options));
  return out;
}

double estimateVisionLatency(std::span<const double> imu_t_s, std::span<const double> imu_yaw_rad,
                             std::span<const double> vision_t_s, std::span<const double> vision_yaw_rad,
                             double max_latency_s, double step_s) {
  SSL_DEMAND(imu_t_s.size() == imu_yaw_rad.size());
  SSL_DEMAND(vision_t_s.size() == vision_yaw_rad.size());
  SSL_DEMAND(std::adjacent_find(imu_t_s.begin(), imu_t_s.end(), std::greater_equal<>()) == imu_t_s.end());
  SSL_DEMAND(std::adjacent_find(vision_t_s.begin(), vision_t_s.end(), std::greater_equal<>()) == vision_t_s.end());
  validateLatencyRange(max_latency_s, step_s);
  const auto too_little = [] {
    return InputError(fmt::format("latency: the IMU and vision streams overlap in fewer than {} usable intervals",
                                  kLatencyMinIntervals));
  };
  if (imu_t_s.size() < 2 || vision_t_s.size() < 2) throw too_little();
  // The IMU yaw, unwrapped and smoothed by a centred moving average half a vision period wide
  // each side: a ramp passes unchanged, while white IMU noise would otherwise roughen the
  // correlation at the scale of the IMU period.
  std::vector<double> vision_dt(vision_t_s.size() - 1);
  for (std::size_t k = 0; k + 1 < vision_t_s.size(); ++k) vision_dt[k] = vision_t_s[k + 1] - vision_t_s[k];
  const std::vector<double> imu_u = smooth(imu_t_s, unwrap(imu_yaw_rad), 0.5 * median(vision_dt));

  // Vision outliers: θ^SSL − θ^IMU (at L = 0) varies smoothly with ω·L; a flip or misdetection
  // stands out from the circular median of its neighbours.
  const std::size_t m = vision_t_s.size();
  std::vector<double> gap(m, kNaN);
  for (std::size_t k = 0; k < m; ++k) {
    if (vision_t_s[k] >= imu_t_s.front() && vision_t_s[k] <= imu_t_s.back()) {
      gap[k] = angleDifference(vision_yaw_rad[k], interpolate(imu_t_s, imu_u, vision_t_s[k]));
    }
  }
  std::vector<char> good(m, 0);
  std::vector<double> neighbourhood;
  for (std::size_t k = 0; k < m; ++k) {
    if (std::isnan(gap[k])) continue;
    neighbourhood.clear();
    const std::size_t lo = k >= kLatencyHampelHalf ? k - kLatencyHampelHalf : 0;
    const std::size_t hi = std::min(m, k + kLatencyHampelHalf + 1);
    for (std::size_t j = lo; j < hi; ++j) {
      if (!std::isnan(gap[j])) neighbourhood.push_back(gap[j]);
    }
    good[k] = std::abs(angleDifference(gap[k], circularMedian(neighbourhood))) <= kLatencyOutlierGate_rad ? 1 : 0;
  }

  // Intervals between consecutive good vision samples that stay inside the IMU stream for every L.
  // Each rate spans at least kLatencyRateBaseline_s (from a good sample to the first good one that
  // far on), which averages the sensor noise down while the slow yaw rate passes.
  std::vector<std::size_t> good_index;
  for (std::size_t k = 0; k < m; ++k) {
    if (good[k]) good_index.push_back(k);
  }
  std::vector<double> t_begin, t_end, vision_rate;
  std::size_t far = 0;
  for (std::size_t g = 0; g < good_index.size(); ++g) {
    const std::size_t a = good_index[g];
    far = std::max(far, g + 1);
    while (far < good_index.size() && vision_t_s[good_index[far]] - vision_t_s[a] < kLatencyRateBaseline_s) ++far;
    if (far >= good_index.size()) break;
    const std::size_t b = good_index[far];
    const double t_a = vision_t_s[a], t_b = vision_t_s[b];
    if (t_b - t_a > kLatencyRateBaseline_s + kLatencyMaxGap_s) continue;
    if (t_a - max_latency_s < imu_t_s.front() || t_b > imu_t_s.back()) continue;
    // The yaw turns under π in the baseline: sum the wrapped steps between good samples.
    double turn = 0.0;
    for (std::size_t h = g; h < far; ++h) {
      turn += angleDifference(vision_yaw_rad[good_index[h + 1]], vision_yaw_rad[good_index[h]]);
    }
    t_begin.push_back(t_a);
    t_end.push_back(t_b);
    vision_rate.push_back(turn / (t_b - t_a));
  }
  const std::size_t intervals = vision_rate.size();
  if (intervals < kLatencyMinIntervals) throw too_little();

  double mean_v = 0.0;
  for (double v : vision_rate) mean_v += v;
  mean_v /= static_cast<double>(intervals);
  double var_v = 0.0;
  for (double v : vision_rate) var_v += (v - mean_v) * (v - mean_v);

  std::vector<double> imu_rate(intervals);
  const auto correlation = [&](double latency_s) {
    double mean_i = 0.0;
    for (std::size_t j = 0; j < intervals; ++j) {
      imu_rate[j] = (interpolate(imu_t_s, imu_u, t_end[j] - latency_s) -
                     interpolate(imu_t_s, imu_u, t_begin[j] - latency_s)) /
                    (t_end[j] - t_begin[j]);
      mean_i += imu_rate[j];
    }
    mean_i /= static_cast<double>(intervals);
    double cov = 0.0, var_i = 0.0;
    for (std::size_t j = 0; j < intervals; ++j) {
      cov += (vision_rate[j] - mean_v) * (imu_rate[j] - mean_i);
      var_i += (imu_rate[j] - mean_i) * (imu_rate[j] - mean_i);
    }
    if (var_i <= 0.0 || var_v <= 0.0) return kNaN;
    return cov / std::sqrt(var_i * var_v);
  };

  const std::size_t steps = static_cast<std::size_t>(std::floor(max_latency_s / step_s + 1e-9));
  std::vector<double> score(steps + 1);
  std::size_t best = 0;
  for (std::size_t j = 0; j <= steps; ++j) {
    score[j] = correlation(static_cast<double>(j) * step_s);
    if (std::isnan(score[j])) {
      throw InputError("latency: the yaw rate never varies (the robot does not turn), so no latency can be seen");
    }
    if (score[j] > score[best]) best = j;
  }
  double latency_s = static_cast<double>(best) * step_s;
  if (best > 0 && best < steps) {
    const double left = score[best - 1], centre = score[best], right = score[best + 1];
    const double curvature = left - 2.0 * centre + right;
    if (curvature < 0.0) {
      const double shift = std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5);
      latency_s += shift * step_s;
    }
  }
  return latency_s;
}

std::vector<YawSample> matchStreams(std::span<const ImuSample> imu, std::span<const VisionSample> vision,
                                    double latency_s, double max_imu_gap_s) {
  SSL_DEMAND(std::isfinite(latency_s));
  SSL_DEMAND(std::isfinite(max_imu_gap_s) && max_imu_gap_s > 0.0);
  std::map<int, std::vector<ImuSample>> by_robot;
  for (const ImuSample& s : imu) by_robot[s.robot_id].push_back(s);
  for (auto& [id, stream] : by_robot) {
    std::stable_sort(stream.begin(), stream.end(), [](const ImuSample& l, const ImuSample& r) { return l.t_s < r.t_s; });
  }
  std::vector<YawSample> out;
  out.reserve(vision.size());
  for (const VisionSample& v : vision) {
    const auto found = by_robot.find(v.robot_id);
    if (found == by_robot.end()) continue;
    const std::vector<ImuSample>& stream = found->second;
    const double at = v.t_s - latency_s;
    const auto hi = std::lower_bound(stream.begin(), stream.end(), at,
                                     [](const ImuSample& s, double time) { return s.t_s < time; });
    if (hi == stream.end()) continue;
    double yaw = hi->imu_yaw_rad;
    if (hi->t_s != at) {
      if (hi == stream.begin()) continue;
      const ImuSample& lo = *(hi - 1);
      if (hi->t_s - lo.t_s > max_imu_gap_s) continue;
      const double s = (at - lo.t_s) / (hi->t_s - lo.t_s);
      yaw = wrapAngle(lo.imu_yaw_rad + s * angleDifference(hi->imu_yaw_rad, lo.imu_yaw_rad));
    }
    out.push_back({v.t_s, v.robot_id, yaw, v.vision_seen ? v.vision_yaw_rad : kNaN, v.vision_seen});
  }
  return out;
}

std::vector<YawCalibration> calibrateYawStreams(std::span<const ImuSample> imu, std::span<const VisionSample> vision,
                                                const YawCalibrationOptions& options, double max_latency_s,
                                                double step_s) {
  options.validate();
  validateLatencyRange(max_latency_s, step_s);
  struct Streams {
    std::vector<double> imu_t, imu_yaw, vision_t, vision_yaw;
  };
  std::map<int, Streams> by_robot;
  std::vector<ImuSample> imu_sorted(imu.begin(), imu.end());
  std::stable_sort(imu_sorted.begin(), imu_sorted.end(),
                   [](const ImuSample& l, const ImuSample& r) { return l.t_s < r.t_s; });
  for (const ImuSample& s : imu_sorted) {
    Streams& st = by_robot[s.robot_id];
    if (!st.imu_t.empty() && s.t_s <= st.imu_t.back()) continue;  // repeated stamp: keep the first
    st.imu_t.push_back(s.t_s);
    st.imu_yaw.push_back(s.imu_yaw_rad);
  }
  std::vector<VisionSample> vision_sorted(vision.begin(), vision.end());
  std::stable_sort(vision_sorted.begin(), vision_sorted.end(),
                   [](const VisionSample& l, const VisionSample& r) { return l.t_s < r.t_s; });
  for (const VisionSample& s : vision_sorted) {
    if (!s.vision_seen) continue;
    Streams& st = by_robot[s.robot_id];
    if (!st.vision_t.empty() && s.t_s <= st.vision_t.back()) continue;
    st.vision_t.push_back(s.t_s);
    st.vision_yaw.push_back(s.vision_yaw_rad);
  }
  std::vector<double> latencies;
  for (const auto& [id, st] : by_robot) {
    try {
      latencies.push_back(estimateVisionLatency(st.imu_t, st.imu_yaw, st.vision_t, st.vision_yaw, max_latency_s, step_s));
    } catch (const InputError&) {
      // This robot did not turn or was not seen enough; the others decide the latency.
    }
  }
  if (latencies.empty()) {
    throw InputError("latency: no robot turns enough while seen by vision to estimate the vision latency");
  }
  const double latency_s = median(latencies);
  const std::vector<YawSample> matched = matchStreams(imu, vision, latency_s);
  std::vector<YawCalibration> out = calibrateYaw(matched, options);
  for (YawCalibration& cal : out) {
    cal.has_latency = true;
    cal.latency_s = latency_s;
  }
  return out;
}

}  // namespace ssl
