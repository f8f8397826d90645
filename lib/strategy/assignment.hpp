// The minimum-cost assignment (the Hungarian method, Kuhn–Munkres with potentials, O(n²·m)): which
// robot takes which task so that the sum of the costs is least — what the execution layer's role
// matching solves each frame (the ZJUNlict lineage's Munkres matcher, RoboJackets' and RoboTeam's
// Hungarian dealers; ssl-facts.md §5).
//
// Costs are in any unit (the callers' are arrival times [s]); +∞ marks a pair that must not be
// made. A rectangular matrix is fine: min(rows, columns) pairs are made where the finite pairs
// allow that many (a maximum matching first, the least total among those), the rest stay free.
#pragma once

#include <cstddef>
#include <vector>

namespace ssl {

/// Row-major costs: cost(r, c) = values[r · columns + c].
struct CostMatrix {
  std::size_t rows = 0, columns = 0;
  std::vector<double> values;

  CostMatrix() = default;
  CostMatrix(std::size_t r, std::size_t c, double fill = 0) : rows(r), columns(c), values(r * c, fill) {}
  double& operator()(std::size_t r, std::size_t c) { return values[r * columns + c]; }
  double operator()(std::size_t r, std::size_t c) const { return values[r * columns + c]; }
};

struct Assignment {
  std::vector<int> column_of_row;  ///< the column each row takes, −1 for none
  double total = 0;                ///< the sum of the costs of the pairs made
  std::size_t pairs = 0;           ///< how many pairs were made
};

/// The assignment of the least total cost among those with the most pairs of finite cost.
/// @throws InputError for a cost that is NaN or −∞, or a values size other than rows × columns.
Assignment minCostAssignment(const CostMatrix& cost);

}  // namespace ssl
