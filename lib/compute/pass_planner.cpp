#include "ssltool/compute/pass_planner.hpp"

#include "ssltool/compute/pass_field.hpp"

namespace ssl {

void PassPlanner::periodic(double t, const PassFrame& frame) {
  const PassContext& ctx = frame.context();
  const PassFieldResult field = computePassField(frame, PassFunction::kPass, grid_, backend_, threads_);
  const std::vector<BestPoint> points =
      bestPoints(grid_, field.cells, passAreas(ctx.pass, ctx.field, ctx.attack_sign), ctx.pass.exclusion_size);
  candidate_.reset();
  if (!points.empty()) candidate_ = points.front();  // chosen first: the best of all
  last_call_ = t;
  plan_.recomputed = true;
}

const PassPlan& PassPlanner::update(double t, const PassFrame& frame) {
  const PassContext& ctx = frame.context();
  plan_.recomputed = false;
  plan_.reason.clear();
  if (!last_call_ || t - *last_call_ >= 1.0 / ctx.pass.plan_rate) periodic(t, frame);
  const int carrier_id = ctx.carrier >= 0 ? ctx.our[ctx.carrier].id : -1;
  std::string drop;
  if (plan_.point) {
    if (carrier_id != carrier_id_) {
      drop = "ball changed hands";
    } else if (t - plan_.chosen_at >= ctx.pass.hold_time) {
      drop = "expired";
    } else {
      const PassCellResult now = passCell(ctx, plan_.point->pos);
      if (!(now.parts[pass_part::kMargin] >= ctx.pass.margin_threshold) || !(now.score > 0)) {
        drop = "infeasible";
      } else {
        plan_.point->cell = now;  // kept, with its parts on this frame
      }
    }
  } else {
    drop = started_ ? "none held" : "first";
  }
  carrier_id_ = carrier_id;
  started_ = true;
  if (drop.empty()) return plan_;
  if (!plan_.recomputed) periodic(t, frame);  // choose on this frame's field
  plan_.point = candidate_;
  plan_.chosen_at = t;
  plan_.reason = drop;
  return plan_;
}

}  // namespace ssl
