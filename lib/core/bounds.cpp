#include "ssltool/core/bounds.hpp"

#include <cmath>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"

namespace ssl {
namespace {

// The half extents within which a world state's positions lie [m].
Vec2 plausibleHalfExtents(const FieldGeometry& field) {
  return {kFieldMultiple * (0.5 * field.length + field.boundary_width_goal),
          kFieldMultiple * (0.5 * field.width + field.boundary_width_touch)};
}

std::string withUnit(double value, std::string_view unit) {
  return unit.empty() ? fmt::format("{:g}", value) : fmt::format("{:g} {}", value, unit);
}

}  // namespace

bool isPlausibleSpeed(const Vec2& v) { return allFinite(v) && std::hypot(v.x(), v.y()) <= kMaxSpeed_mps; }

bool isPlausiblePosition(const FieldGeometry& field, const Vec2& p) {
  const Vec2 half = plausibleHalfExtents(field);
  return allFinite(p) && std::abs(p.x()) <= half.x() && std::abs(p.y()) <= half.y();
}

void checkSpeed(const Vec2& v, std::string_view label, std::string_view name) {
  if (!allFinite(v)) throw InputError(fmt::format("{}{}: expected finite numbers, got {},{}", label, name, v.x(), v.y()));
  if (!isPlausibleSpeed(v)) {
    throw InputError(fmt::format("{}{}: {},{} m/s is faster than {} m/s (docs/bounds.md)", label, name, v.x(), v.y(),
                                 kMaxSpeed_mps));
  }
}

void checkPosition(const FieldGeometry& field, const Vec2& p, std::string_view label, std::string_view name) {
  if (!allFinite(p)) throw InputError(fmt::format("{}{}: expected finite numbers, got {},{}", label, name, p.x(), p.y()));
  if (!isPlausiblePosition(field, p)) {
    const Vec2 half = plausibleHalfExtents(field);
    throw InputError(fmt::format(
        "{}{}: {},{} m is outside {} x the field and its boundary (|x| <= {:g}, |y| <= {:g} m; docs/bounds.md)", label,
        name, p.x(), p.y(), kFieldMultiple, half.x(), half.y()));
  }
}

std::string rangeMessage(double value, const Range& range, std::string_view unit) {
  if (!std::isfinite(value)) return fmt::format("expected a finite number, got {}", value);
  if (value < range.lo) return fmt::format("expected at least {}, got {}", withUnit(range.lo, unit), value);
  return fmt::format("expected at most {}, got {}", withUnit(range.hi, unit), value);
}

void checkRange(double value, const Range& range, std::string_view unit, std::string_view label,
                std::string_view name) {
  if (!range.contains(value)) throw InputError(fmt::format("{}{}: {}", label, name, rangeMessage(value, range, unit)));
}

void checkCap(double count, double cap, std::string_view label, std::string_view what) {
  if (!(count <= cap)) {
    throw InputError(fmt::format("{}{}: {:.6g}, more than the cap of {:g} (docs/bounds.md)", label, what, count, cap));
  }
}

std::string boundsHelpText() {
  return fmt::format(
      "Bounds (docs/bounds.md): speeds <= {} m/s; positions within the field and its boundary (predict, heatmap) or "
      "{} x it (world states); durations <= {} s; time stamps within +-{:g} s; JSON nested <= {} levels; inputs <= {} "
      "MiB; every parameter key has a range.",
      kMaxSpeed_mps, kFieldMultiple, kMaxDuration_s, kMaxTimestamp_s, kMaxJsonDepth, kMaxTextInputBytes >> 20);
}

}  // namespace ssl
