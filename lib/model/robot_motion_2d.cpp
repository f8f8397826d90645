// The host-only part of the 2D robot motion (sampling a profile); the motion itself is in
// model/robot_motion_2d_impl.hpp.
#include "ssltool/model/robot_motion_2d.hpp"

namespace ssl {

Vec2 positionAt(const Profile2D& profile, double t) { return {positionAt(profile.x, t), positionAt(profile.y, t)}; }
Vec2 velocityAt(const Profile2D& profile, double t) { return {velocityAt(profile.x, t), velocityAt(profile.y, t)}; }
Vec2 accelerationAt(const Profile2D& profile, double t) {
  return {accelerationAt(profile.x, t), accelerationAt(profile.y, t)};
}

}  // namespace ssl
