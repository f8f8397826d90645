#include "ssltool/strategy/roles.hpp"

#include <limits>

#include "ssltool/model/robot_motion_2d.hpp"
#include "ssltool/strategy/role_assignment.hpp"

namespace ssl {
namespace {

constexpr int kRoleStride = 16;  ///< role id = Role × kRoleStride + index
constexpr double kForbidden = std::numeric_limits<double>::infinity();

}  // namespace

int defenderCount(int field_players, Possession possession) {
  if (field_players <= 0) return 0;
  const int wanted = possession == Possession::kThem ? 3 : 2;
  return std::min(wanted, field_players);
}

std::map<int, RoleOf> RoleLayer::assign(const WorldState& state, int keeper_id, const std::vector<Vec2>& defender_spots,
                                        const std::vector<Vec2>& supporter_spots) {
  std::vector<const RobotState*> ours;
  for (const RobotState& r : state.robots)
    if (r.team == side_.us) ours.push_back(&r);
  struct Slot {
    Role role;
    int index;
    Vec2 spot;
    int priority;
  };
  std::vector<Slot> slots;
  const Vec2 ball = state.ball ? state.ball->pos : Vec2::Zero();
  slots.push_back({Role::kKeeper, 0, side_.ownGoal(field_), 4});
  slots.push_back({Role::kAttacker, 0, ball, 3});
  for (std::size_t i = 0; i < defender_spots.size(); ++i) slots.push_back({Role::kDefender, int(i), defender_spots[i], 2});
  for (std::size_t i = 0; i < supporter_spots.size(); ++i)
    slots.push_back({Role::kSupporter, int(i), supporter_spots[i], 1});

  RoleMatching m;
  m.keep_margin = keep_margin_;
  m.cost = CostMatrix(ours.size(), slots.size());
  for (const Slot& s : slots) m.slots.push_back({int(s.role) * kRoleStride + s.index, s.priority});
  m.previous_role.assign(ours.size(), -1);
  for (std::size_t r = 0; r < ours.size(); ++r) {
    const RobotState& robot = *ours[r];
    if (auto it = previous_.find(robot.id); it != previous_.end()) m.previous_role[r] = it->second;
    Vec2 v = robot.vel;
    if (v.norm() > robot_.v_max) v *= robot_.v_max / v.norm();
    for (std::size_t c = 0; c < slots.size(); ++c) {
      const bool keeper_slot = slots[c].role == Role::kKeeper;
      const bool is_keeper = robot.id == keeper_id;
      if (keeper_slot != is_keeper) {
        m.cost(r, c) = kForbidden;
        continue;
      }
      m.cost(r, c) = keeper_slot ? 0.0 : robotArrivalTimeLowerBound(robot.pos, v, slots[c].spot, Vec2::Zero(), robot_);
    }
  }
  const std::vector<int> slot_of = matchRoles(m);
  std::map<int, RoleOf> roles;
  previous_.clear();
  for (std::size_t r = 0; r < ours.size(); ++r) {
    RoleOf role;  // a robot left without a slot supports at the ball's side
    role.spot = supporter_spots.empty() ? ball : supporter_spots.front();
    if (slot_of[r] >= 0) {
      const Slot& s = slots[std::size_t(slot_of[r])];
      role = {s.role, s.index, s.spot};
      previous_[ours[r]->id] = int(s.role) * kRoleStride + s.index;
    }
    roles[ours[r]->id] = role;
  }
  return roles;
}

}  // namespace ssl
