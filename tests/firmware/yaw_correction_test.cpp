#include "ssl_fw/yaw_correction.hpp"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

namespace ssl_fw {

TEST_CASE("firmware wrapAngle wraps like the library, in float", "[firmware]") {
  CHECK(wrapAngle(0.0f) == 0.0f);
  CHECK(wrapAngle(-kPiF) == Approx(kPiF).margin(1e-6));
  CHECK(wrapAngle(3.5f * kPiF) == Approx(-0.5f * kPiF).margin(1e-5));
  CHECK(wrapAngle(-7.0f) == Approx(-7.0f + 2.0f * kPiF).margin(1e-5));
  CHECK(wrapAngle(1000.0f) == Approx(std::remainder(1000.0, 2.0 * 3.14159265358979)).margin(1e-3));
  // Data that is no angle gives 0 rather than trapping.
  CHECK(wrapAngle(std::numeric_limits<float>::quiet_NaN()) == 0.0f);
  CHECK(wrapAngle(std::numeric_limits<float>::infinity()) == 0.0f);
  CHECK(wrapAngle(1e20f) == 0.0f);
}

TEST_CASE("eq. (3): target yaw into the IMU frame and back", "[firmware]") {
  // Δθ = θ_c^IMU − θ_c^SSL = 0.5 rad; a vision target of 3.0 rad is 3.5 rad in the IMU frame,
  // wrapped: 3.5 − 2π = −2.7832 rad.
  const float offset = 0.5f;
  CHECK(targetYawInImuFrame(3.0f, offset) == Approx(3.5f - 2.0f * kPiF).margin(1e-5));
  CHECK(imuYawInVisionFrame(targetYawInImuFrame(3.0f, offset), offset) == Approx(3.0f).margin(1e-5));
  CHECK(targetYawInImuFrame(-1.0f, -0.25f) == Approx(-1.25f).margin(1e-6));
}

}  // namespace ssl_fw
