#include "ssltool/strategy/assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"

namespace ssl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The Hungarian method on an n × m matrix with n ≤ m and finite costs: the column of each row,
/// all rows assigned (the e-maxx formulation: potentials u, v, one augmenting path a row).
std::vector<int> hungarian(const std::vector<double>& a, std::size_t n, std::size_t m) {
  // 1-based: row 0 and column 0 are the virtual start of each augmenting path.
  std::vector<double> u(n + 1, 0), v(m + 1, 0);
  std::vector<std::size_t> p(m + 1, 0), way(m + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    p[0] = i;
    std::size_t j0 = 0;
    std::vector<double> minv(m + 1, kInf);
    std::vector<char> used(m + 1, 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = p[j0];
      double delta = kInf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a[(i0 - 1) * m + (j - 1)] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> column_of_row(n, -1);
  for (std::size_t j = 1; j <= m; ++j) {
    if (p[j] != 0) column_of_row[p[j] - 1] = static_cast<int>(j - 1);
  }
  return column_of_row;
}

}  // namespace

Assignment minCostAssignment(const CostMatrix& cost) {
  if (cost.values.size() != cost.rows * cost.columns) {
    throw InputError(fmt::format("assignment: {} costs for a {} x {} matrix", cost.values.size(), cost.rows, cost.columns));
  }
  double largest = 0;
  for (double c : cost.values) {
    if (std::isnan(c) || c == -kInf) throw InputError("assignment: a cost is NaN or -infinity");
    if (std::isfinite(c)) largest = std::max(largest, std::abs(c));
  }
  Assignment out;
  out.column_of_row.assign(cost.rows, -1);
  if (cost.rows == 0 || cost.columns == 0) return out;
  // A pair that must not be made costs more than any assignment of finite pairs can (so a maximum
  // matching of finite pairs always wins), and is unmade afterwards. Rows are the shorter side.
  const bool transpose = cost.rows > cost.columns;
  const std::size_t n = transpose ? cost.columns : cost.rows, m = transpose ? cost.rows : cost.columns;
  const double forbidden = (largest + 1) * static_cast<double>(n + 1) * 2;
  if (!std::isfinite(forbidden)) throw InputError("assignment: costs too large to compare");
  std::vector<double> a(n * m);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      const double c = transpose ? cost(j, i) : cost(i, j);
      a[i * m + j] = std::isfinite(c) ? c : forbidden;
    }
  }
  const std::vector<int> match = hungarian(a, n, m);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = static_cast<std::size_t>(match[i]);
    const std::size_t r = transpose ? j : i, c = transpose ? i : j;
    if (!std::isfinite(cost(r, c))) continue;
    out.column_of_row[r] = static_cast<int>(c);
    out.total += cost(r, c);
    ++out.pairs;
  }
  return out;
}

}  // namespace ssl
