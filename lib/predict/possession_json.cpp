#include "ssltool/predict/possession_json.hpp"

#include "ssltool/core/json_vec2.hpp"

namespace ssl {
namespace {

using nlohmann::json;

json catchJson(const std::optional<RobotCatch>& c) {
  if (!c) return nullptr;
  return json{{"team", toString(c->team)},
              {"id", c->id},
              {"time", c->time},
              {"method", toString(c->result.mode)},
              {"point", vec2ToJson(c->result.point)},
              {"reaction_delay", c->delay}};
}

}  // namespace

json toJson(const PossessionResult& r, double t, bool all_robots) {
  json holders = json::array();
  for (const std::optional<RobotRef>& h : {r.our_holder, r.their_holder}) {
    if (h) holders.push_back(json{{"team", toString(h->team)}, {"id", h->id}});
  }
  json out{{"possession", toString(r.verdict)},
           {"t", t},
           {"our_best", catchJson(r.our_best)},
           {"their_best", catchJson(r.their_best)},
           {"holders", std::move(holders)},
           {"margin", r.margin}};
  if (all_robots) {
    json robots = json::array();
    for (const RobotTimes& rt : r.robots) {
      robots.push_back(json{{"team", toString(rt.chosen.team)},
                            {"id", rt.chosen.id},
                            {"pursuit", json{{"time", rt.pursuit_time}, {"point", vec2ToJson(rt.pursuit_point)}}},
                            {"intercept", json{{"time", rt.intercept_time}, {"point", vec2ToJson(rt.intercept_point)}}},
                            {"time", rt.chosen.time},
                            {"method", toString(rt.chosen.result.mode)}});
    }
    out["robots"] = std::move(robots);
  }
  return out;
}

}  // namespace ssl
