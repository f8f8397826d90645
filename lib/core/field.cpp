#include "ssltool/core/field.hpp"

#include <algorithm>
#include <cmath>

namespace ssl {

bool isInsideDefenseArea(const FieldGeometry& field, const Vec2& p_F) {
  return std::abs(p_F.x()) >= 0.5 * field.length - field.defense_depth &&
         std::abs(p_F.x()) <= 0.5 * field.length && std::abs(p_F.y()) <= 0.5 * field.defense_width;
}

Vec2 clampToField(const FieldGeometry& field, const Vec2& p_F) {
  return {std::clamp(p_F.x(), -0.5 * field.length, 0.5 * field.length),
          std::clamp(p_F.y(), -0.5 * field.width, 0.5 * field.width)};
}

}  // namespace ssl
