#include "ssltool/core/world_state.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"

namespace ssl {

std::string_view toString(TeamColor team) { return team == TeamColor::kYellow ? "yellow" : "blue"; }

void validateWorldState(const WorldState& state, const FieldGeometry& field, std::string_view label) {
  checkRange(state.t, Range{-kMaxTimestamp_s, kMaxTimestamp_s}, "s", label, "t");
  if (state.ball) {
    checkPosition(field, state.ball->pos, label, "ball.pos");
    checkSpeed(state.ball->vel, label, "ball.vel");
  }
  // Where each (team, id) was first seen, to name both robots of a duplicate.
  std::array<std::array<int, kMaxRobotId + 1>, 2> seen{};
  for (auto& team : seen) team.fill(-1);
  for (std::size_t i = 0; i < state.robots.size(); ++i) {
    const RobotState& r = state.robots[i];
    // The key's name is made only for a message: a state's 22 robots are checked for every line of
    // a batch (possession --input), and formatting four names each cost a tenth of the reading.
    const auto key = [&](const char* name) { return fmt::format("robots[{}].{}", i, name); };
    if (r.id < 0 || r.id > kMaxRobotId) {
      throw InputError(fmt::format("{}{}: expected an integer in 0..{}, got {}", label, key("id"), kMaxRobotId, r.id));
    }
    if (!isPlausiblePosition(field, r.pos)) checkPosition(field, r.pos, label, key("pos"));
    if (!isPlausibleSpeed(r.vel)) checkSpeed(r.vel, label, key("vel"));
    if (!kAngleRange_rad.contains(r.orientation)) checkRange(r.orientation, kAngleRange_rad, "rad", label, key("orientation"));
    if (!kAngularSpeedRange_radps.contains(r.angular_velocity)) {
      checkRange(r.angular_velocity, kAngularSpeedRange_radps, "rad/s", label, key("angular_velocity"));
    }
    int& first = seen[r.team == TeamColor::kBlue ? 1 : 0][static_cast<std::size_t>(r.id)];
    if (first >= 0) {
      throw InputError(fmt::format("{}robots[{}]: {} robot {} appears twice (also robots[{}])", label, i,
                                   toString(r.team), r.id, first));
    }
    first = static_cast<int>(i);
  }
}

}  // namespace ssl
