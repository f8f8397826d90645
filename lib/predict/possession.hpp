// Ball possession prediction: which team gets the ball next, per world state (the paper's "Ball
// Possession Prediction" and its Fig. 7).
//
// For every non-goalie robot of both teams, the interception and pursuit predictions of
// predict/pursuit.hpp. Our robots count with the time the decision layer acts on: the smaller of
// the two (PredictMode::kBest). The opponent's count as their OpponentProfile says: their robot
// limits, their method (both, or only one), and a reaction delay d: for d seconds the robot keeps
// its velocity and the ball rolls on along its path (model/ball_model.hpp), then it predicts from
// there; its time counts from the state, d included. The earliest robot of each team is its best
// robot, and the verdict, checked in this order, is
//   ours-controlled, theirs-controlled  a robot of that team holds the ball at its dribbler
//                 (holdsBall; goalies count here), both teams at once: contested;
//   none          no ball, or no robot that may go for it in either team;
//   contested     both teams have a best robot and their times differ by less than possession.margin
//                 (or not at all);
//   ours, theirs  the team whose best robot is earlier, or the only team that has one.
// Ties between robots of a team go to the smaller id.
// Units: s, m, m/s, rad in the field frame F. Not modelled: robots in the way, chips, bounces, the
// time to turn (the prediction's robot is a point without orientation, see pursuit.hpp).
//
// Speed: robots are predicted in the order of a cheap lower bound of their time (catchTimeLowerBound),
// and one whose bound cannot beat its team's best so far is not predicted; under kBest the method
// with the smaller bound runs first and the other only where it could still win. A random 11 v 11
// frame runs about 7.5 single-method predictions instead of 40 (tests/bench/possession_bench.cpp);
// the verdict and both best robots are those of predicting every robot (possession_test.cpp).
// predictPossession keeps its working set on the stack; only PossessionOptions::all_robots fills a
// vector.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "ssltool/core/world_state.hpp"
#include "ssltool/predict/possession_params.hpp"
#include "ssltool/predict/pursuit.hpp"

namespace ssl {

enum class PossessionVerdict { kNone, kOurs, kTheirs, kContested, kOursControlled, kTheirsControlled };

/// Every verdict, in the order of the enum (for tables and summaries).
inline constexpr std::array<PossessionVerdict, 6> kPossessionVerdicts = {
    PossessionVerdict::kNone,      PossessionVerdict::kOurs,           PossessionVerdict::kTheirs,
    PossessionVerdict::kContested, PossessionVerdict::kOursControlled, PossessionVerdict::kTheirsControlled};

/// "none", "ours", "theirs", "contested", "ours-controlled", "theirs-controlled".
std::string_view toString(PossessionVerdict verdict);

/// How the opponent plays, as far as getting the ball goes (data/params/opponents/NAME.json).
struct OpponentProfile {
  std::string name;          ///< the profile's name (its file name without .json)
  std::string description;   ///< one line for people
  RobotParams robot;         ///< their translation limits: v_max [m/s] in kSpeedLimitRange_mps, a_max
                             ///< [m/s²] in kAccelerationRange_mps2 (core/bounds.hpp)
  double reaction_delay = 0; ///< [s], in [0, 10] (a robot keeps its velocity that long)
  PredictMode mode = PredictMode::kBest;  ///< kBest (the smaller of the two), kPursuit or kIntercept
};

/// The built-in profiles' names, sorted ("default" among them).
std::vector<std::string_view> opponentProfileNames();

/// A profile from its JSON: {"description"?: "...", "robot": {"v_max", "a_max"},
/// "reaction_delay": s, "mode": "best" | "pursuit" | "intercept"}; no other keys.
/// @throws InputError starting with `label`, naming the key, the value and the rule.
OpponentProfile opponentProfileFromJson(const nlohmann::json& object, std::string name, std::string_view label);

/// A built-in profile by name, or a profile file (a name ending in .json, or containing '/').
/// @throws InputError "--opponent NAME: ..." for an unknown name or a bad file.
OpponentProfile loadOpponentProfile(const std::string& name_or_path);

/// One team's goalkeeper ids, −1 where unknown.
struct GoalieIds {
  int yellow = -1;
  int blue = -1;
};

/// Flags each team's goalkeeper in `state`: the referee's (state.referee) where it names one, else
/// `fallback`'s (--goalie). Robots already flagged stay flagged.
void markGoalies(WorldState& state, const GoalieIds& fallback);

/// Refuses a state that possession cannot read: `ours` unset, or what validateWorldState refuses
/// (core/world_state.hpp: a number outside the bounds, positions beyond 10 × `field`, a robot id
/// outside 0..15, two robots with the same team and id).
/// @throws InputError starting with `label` and naming the key, the robot by its index.
void validatePossessionState(const WorldState& state, const FieldGeometry& field, std::string_view label);

/// True when `robot` holds `ball` at its dribbler: the ball's surface at most hold_distance beyond
/// the robot's front (field.robot_radius from its centre), within hold_angle of its heading, and
/// moving at most hold_relative_speed relative to it.
bool holdsBall(const PossessionParams& possession, const FieldGeometry& field, const RobotState& robot,
               const BallState& ball);

/// A cheap lower bound on the time of `scenario`'s prediction in `mode` (scan or fast) [s]: the
/// least, over the points of the ball's path, of the later of the ball's time there and the robot's
/// least time to cover the straight line there within |v| ≤ v_max and |a| ≤ a_max, from its start
/// velocity's largest component toward the path (interception: arriving at rest; pursuit: plus its
/// detour cost), and no less than the time to cancel the start velocity's smallest component across
/// the directions to the path. kBest: the smaller of the two. A bound for any robot limits (the
/// opponent's too); tests/predict/possession_test.cpp checks it against predictions.
double catchTimeLowerBound(const PredictParams& params, const PursuitScenario& scenario, PredictMode mode);

/// One robot's way to the ball.
struct RobotCatch {
  TeamColor team = TeamColor::kYellow;
  int id = 0;
  double time = 0;           ///< when it gets the ball, counted from the state [s], the delay included
  double delay = 0;          ///< its team's reaction delay [s] (0 for ours)
  PursuitScenario scenario;  ///< the state it was predicted from: after the delay
  PursuitResult result;      ///< the prediction that counts (result.mode names the method); its times
                             ///< count from the end of the delay
};

/// With PossessionOptions::all_robots: one robot's both predictions.
struct RobotTimes {
  RobotCatch chosen;          ///< the one its team's rule takes
  double pursuit_time = 0;    ///< counted from the state, the delay included [s]
  double intercept_time = 0;  ///< likewise [s]
  Vec2 pursuit_point = Vec2::Zero();
  Vec2 intercept_point = Vec2::Zero();
};

struct PossessionResult {
  PossessionVerdict verdict = PossessionVerdict::kNone;
  std::optional<RobotCatch> our_best;    ///< none when we have no robot that may go for the ball
  std::optional<RobotCatch> their_best;
  std::optional<RobotRef> our_holder;    ///< our robot with the ball at its dribbler, the nearest one
  std::optional<RobotRef> their_holder;
  double margin = 0;                     ///< possession.margin used [s]
  std::vector<RobotTimes> robots;        ///< all_robots: every non-goalie robot, in the state's order
  int predictions = 0;                   ///< single-method predictions run (the pruning's work)
};

struct PossessionOptions {
  bool all_robots = false;                     ///< predict every robot and list them (no pruning)
  SearchMethod method = SearchMethod::kFast;
};

/// The possession of one state: our team predicted on `params` (ball, our robot limits, pursuit,
/// field), theirs on `params` with `opponent`'s limits; `possession` sets the tie margin and when a
/// robot holds the ball. @pre validatePossessionState(state) passes.
PossessionResult predictPossession(const PredictParams& params, const PossessionParams& possession,
                                   const OpponentProfile& opponent, const WorldState& state,
                                   const PossessionOptions& options = {});

/// predictPossession for each state on `threads` OpenMP threads (0: all), results in input order,
/// the same whatever the thread count. @pre every state validated.
std::vector<PossessionResult> predictPossessionBatch(const PredictParams& params, const PossessionParams& possession,
                                                     const OpponentProfile& opponent,
                                                     std::span<const WorldState> states,
                                                     const PossessionOptions& options, int threads);

/// The params that a team's predictions run on: `params` with `robot` limits.
PredictParams teamPredictParams(const PredictParams& params, const RobotParams& robot);

}  // namespace ssl
