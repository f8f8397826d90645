// Dynamic role matching (the paper's multi-robot execution layer): the robots on the field take the
// roles a tactic asks for, priority by priority (the keeper, then the attacker, then supporters and
// defenders), each group by the least total cost (strategy/assignment.hpp) among the robots the
// groups before it left, with hysteresis: each robot's cost for last frame's role counts
// `keep_margin` less, so a matching that moves k robots off their roles must be better by more than
// k × keep_margin in total, and roles do not flicker between two robots of nearly equal cost.
//
// Costs are arrival times [s] (the callers': the 2D time-optimal model to the role's spot); +∞ for a
// robot that must not take a role (the goalie's role for any but the goalkeeper). Roles are the
// callers' ids.
#pragma once

#include <vector>

#include "ssltool/strategy/assignment.hpp"

namespace ssl {

/// One role to fill.
struct RoleSlot {
  int role = 0;      ///< the caller's id of the role (several slots may share one: two defenders)
  int priority = 0;  ///< higher first
};

struct RoleMatching {
  std::vector<RoleSlot> slots;
  CostMatrix cost;                  ///< robots × slots [s]
  std::vector<int> previous_role;   ///< each robot's role last frame, −1 for none (empty: none had one)
  double keep_margin = 0;           ///< [s], ≥ 0
};

/// The slot each robot takes (−1: none; more robots than slots leave some free).
/// @throws InputError for a cost matrix whose columns are not the slots, a previous_role of
///         another size than the robots, a keep_margin that is negative or not finite.
std::vector<int> matchRoles(const RoleMatching& matching);

}  // namespace ssl
