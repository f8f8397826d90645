// The host-only part of the 1D robot motion; the motion itself is in model/robot_motion_1d_impl.hpp.
#include "ssltool/model/robot_motion_1d.hpp"

namespace ssl {

double accelerationAt(const Profile1D& prof, double t) {
  if (t < 0) return 0.0;
  const Segment1D* s = detail::motion_1d::segmentAt(prof, t);
  return s != nullptr ? s->acc : 0.0;
}

}  // namespace ssl
