#include "ssltool/imu/trackline_sim.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/params/params.hpp"

namespace ssl {
namespace {

TracklineParams defaults() { return Params::defaults().trackline; }

}  // namespace

TEST_CASE("trackline with the IMU keeps closer to the line than with vision", "[imu][trackline]") {
  const TracklineComparison c = simulateTrackline(defaults());
  // With the defaults (74 Hz, 35 ms, 0.01 rad vision; 1 kHz IMU) case A overshoots the line by
  // about 36 mm and then keeps weaving about it, case B stays within the 1 cm at which it first
  // reaches the line (measured 36.1 mm and 10.0 mm when written).
  INFO("vision " << c.vision.max_offset_m << " m, imu " << c.imu.max_offset_m << " m");
  CHECK(c.imu.max_offset_m < c.vision.max_offset_m);
  CHECK(c.vision.max_offset_m > 0.02);
  CHECK(c.imu.max_offset_m < 0.015);
  // One sample per 1 ms from 0 to 4 s.
  REQUIRE(c.imu.t.size() == 4001);
  CHECK(c.imu.t.back() == Approx(4.0).margin(1e-9));
  CHECK(c.vision.x.size() == c.vision.t.size());
}

TEST_CASE("trackline case B faces along the line in the vision frame despite the IMU offset", "[imu][trackline]") {
  // imu_offset = 1 rad: only eq. (3) (target and yaw moved by Δθ) makes the robot end at yaw 0
  // rather than −1 rad. Left over: the drift 0.002 rad/s × 4 s = 8 mrad and the IMU noise.
  const TracklineComparison c = simulateTrackline(defaults());
  CHECK(std::fabs(c.imu.yaw.back()) < 0.03);
  CHECK(std::fabs(c.imu.y.back()) < 0.01);
  CHECK(c.imu.x.back() > 4.0);  // 1.5 m/s for 4 s less the start: it did drive along the line
}

TEST_CASE("trackline is deterministic for a seed", "[imu][trackline]") {
  const TracklineComparison a = simulateTrackline(defaults());
  const TracklineComparison b = simulateTrackline(defaults());
  CHECK(a.vision.y == b.vision.y);
  CHECK(a.imu.yaw == b.imu.yaw);
  CHECK(a.vision.max_offset_m == b.vision.max_offset_m);
  CHECK(a.imu.max_offset_m == b.imu.max_offset_m);
  TracklineParams other = defaults();
  other.seed = 7;
  const TracklineComparison d = simulateTrackline(other);
  CHECK(d.vision.y != a.vision.y);
}

TEST_CASE("trackline vision case comes closer to the IMU case without latency and noise", "[imu][trackline]") {
  const TracklineComparison base = simulateTrackline(defaults());
  TracklineParams ideal = defaults();
  ideal.vision_latency = 0;
  ideal.vision_noise = 0;
  const TracklineComparison c = simulateTrackline(ideal);
  INFO("ideal vision " << c.vision.max_offset_m << " m, imu " << c.imu.max_offset_m << " m");
  CHECK(c.vision.max_offset_m < base.vision.max_offset_m);
  CHECK(std::fabs(c.vision.max_offset_m - c.imu.max_offset_m) <
        std::fabs(base.vision.max_offset_m - base.imu.max_offset_m));
}

TEST_CASE("trackline refuses a run that is too long", "[imu][trackline]") {
  TracklineParams p = defaults();
  p.duration = 1e5;  // 10^8 steps at 1 kHz, and more than a day
  CHECK_THROWS_WITH(simulateTrackline(p), "trackline: trackline.duration: expected at most 86400 s, got 100000");
  p.duration = 2e4;  // 2 x 10^7 steps
  CHECK_THROWS_WITH(simulateTrackline(p), "trackline: trackline.duration: duration x imu_rate (the simulation steps) "
                                          "is 2e+07, more than the cap of 1e+07 (docs/bounds.md)");
  p = defaults();
  p.imu_rate = 0;
  CHECK_THROWS_AS(simulateTrackline(p), InputError);
}

}  // namespace ssl
