#include "ssltool/strategy/role_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"

namespace ssl {

std::vector<int> matchRoles(const RoleMatching& m) {
  const std::size_t robots = m.cost.rows;
  if (m.cost.columns != m.slots.size()) {
    throw InputError(fmt::format("role matching: {} cost columns for {} slots", m.cost.columns, m.slots.size()));
  }
  if (!m.previous_role.empty() && m.previous_role.size() != robots) {
    throw InputError(fmt::format("role matching: {} previous roles for {} robots", m.previous_role.size(), robots));
  }
  if (!(std::isfinite(m.keep_margin) && m.keep_margin >= 0)) {
    throw InputError(fmt::format("role matching: keep_margin must be finite and >= 0, got {}", m.keep_margin));
  }
  std::vector<int> slot_of_robot(robots, -1);
  std::vector<int> priorities;
  for (const RoleSlot& s : m.slots) priorities.push_back(s.priority);
  std::sort(priorities.begin(), priorities.end(), std::greater<>());
  priorities.erase(std::unique(priorities.begin(), priorities.end()), priorities.end());
  for (int priority : priorities) {
    std::vector<std::size_t> free_robots, group;
    for (std::size_t r = 0; r < robots; ++r) {
      if (slot_of_robot[r] < 0) free_robots.push_back(r);
    }
    for (std::size_t s = 0; s < m.slots.size(); ++s) {
      if (m.slots[s].priority == priority) group.push_back(s);
    }
    CostMatrix cost(free_robots.size(), group.size());
    for (std::size_t i = 0; i < free_robots.size(); ++i) {
      const std::size_t r = free_robots[i];
      for (std::size_t j = 0; j < group.size(); ++j) {
        double c = m.cost(r, group[j]);
        if (!m.previous_role.empty() && m.previous_role[r] == m.slots[group[j]].role) c -= m.keep_margin;
        cost(i, j) = c;
      }
    }
    const Assignment a = minCostAssignment(cost);
    for (std::size_t i = 0; i < free_robots.size(); ++i) {
      if (a.column_of_row[i] >= 0) slot_of_robot[free_robots[i]] = static_cast<int>(group[static_cast<std::size_t>(a.column_of_row[i])]);
    }
  }
  return slot_of_robot;
}

}  // namespace ssl
