#include "ssltool/core/angles.hpp"

#include <cmath>
#include <stdexcept>

#include "ssltool/core/error.hpp"

namespace ssl {

double wrapAngle(double angle_rad) {
  SSL_DEMAND(std::isfinite(angle_rad));
  if (angle_rad > -kPi && angle_rad <= kPi) {
    return angle_rad;
  }
  // remainder() gives [−π, π]; move the −π end to +π for a half-open range.
  double wrapped = std::remainder(angle_rad, 2.0 * kPi);
  if (wrapped <= -kPi) {
    wrapped += 2.0 * kPi;
  }
  return wrapped;
}

double angleDifference(double to_rad, double from_rad) { return wrapAngle(to_rad - from_rad); }

namespace {
struct UnitSum {
  double cos_sum = 0.0;
  double sin_sum = 0.0;
};

UnitSum sumUnitVectors(std::span<const double> angles_rad) {
  if (angles_rad.empty()) {
    throw std::invalid_argument("circular statistics of an empty set of angles");
  }
  UnitSum sum;
  for (double a : angles_rad) {
    sum.cos_sum += std::cos(a);
    sum.sin_sum += std::sin(a);
  }
  return sum;
}
}  // namespace

double circularMean(std::span<const double> angles_rad) {
  const UnitSum sum = sumUnitVectors(angles_rad);
  const double n = static_cast<double>(angles_rad.size());
  if (std::hypot(sum.cos_sum, sum.sin_sum) / n < 1e-12) {
    throw std::invalid_argument("circular mean undefined: the angles cancel out");
  }
  return wrapAngle(std::atan2(sum.sin_sum, sum.cos_sum));
}

double meanResultantLength(std::span<const double> angles_rad) {
  const UnitSum sum = sumUnitVectors(angles_rad);
  return std::hypot(sum.cos_sum, sum.sin_sum) / static_cast<double>(angles_rad.size());
}

}  // namespace ssl
