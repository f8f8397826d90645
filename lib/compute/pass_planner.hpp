// The two-call scheme of the paper's CUDA module (issue #18, point 3): a periodic, low-frequency call
// that computes the pass field and its best points and holds the chosen pass point, and the
// real-time direct pass / shot check of every frame (pass/direct_kick.hpp).
//
// update() runs the periodic call when 1/pass.plan_rate has passed since the last one (or at the
// first update). A chosen point is held for pass.hold_time after it was chosen, and dropped sooner
// when it turns infeasible (its cell, evaluated on the frame of this update, has a margin below
// pass.margin_threshold: e.g. an opponent steps into the lane) or the ball changes hands (another
// carrier id); then the best point of the latest periodic call is chosen (the periodic call runs at
// once when the drop found none computed on this frame). Units: s, m.
#pragma once

#include <optional>
#include <string>

#include "ssltool/compute/grid.hpp"
#include "ssltool/compute/pass_best_points.hpp"
#include "ssltool/pass/pass_context.hpp"

namespace ssl {

struct PassPlan {
  std::optional<BestPoint> point;  ///< the held pass point; none when no cell is feasible
  double chosen_at = 0;            ///< when it was chosen [s]
  bool recomputed = false;         ///< this update ran the periodic call
  std::string reason;              ///< why the point changed this update: "first", "expired",
                                   ///< "infeasible", "ball changed hands", "none held"; empty: kept
};

class PassPlanner {
 public:
  /// The periodic call evaluates the pass field on `grid` on `backend` with `threads`.
  PassPlanner(GridSpec grid, Backend backend, int threads) : grid_(grid), backend_(backend), threads_(threads) {}

  /// The plan at time `t` [s] for `frame` (its context's carrier holds the ball).
  const PassPlan& update(double t, const PassFrame& frame);

  const PassPlan& plan() const { return plan_; }

 private:
  void periodic(double t, const PassFrame& frame);

  GridSpec grid_;
  Backend backend_;
  int threads_;
  std::optional<double> last_call_;
  std::optional<BestPoint> candidate_;  ///< the best point of the latest periodic call
  int carrier_id_ = -1;
  bool started_ = false;
  PassPlan plan_;
};

}  // namespace ssl
