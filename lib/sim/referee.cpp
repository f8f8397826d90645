#include "ssltool/sim/referee.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"

namespace ssl {
namespace {

constexpr double kMicrosecondsPerSecond = 1e6;

std::uint64_t microseconds(double t_s) { return static_cast<std::uint64_t>(std::llround(t_s * kMicrosecondsPerSecond)); }

/// +1 for x ≥ 0, −1 below: the side of a point (the centre line counts as +x).
double sideOf(double x) { return x >= 0 ? 1.0 : -1.0; }

bool contains(const std::vector<RobotRef>& robots, const RobotRef& r) {
  return std::find(robots.begin(), robots.end(), r) != robots.end();
}

GameCommand kickoffCommand(TeamColor team) {
  return team == TeamColor::kYellow ? GameCommand::kPrepareKickoffYellow : GameCommand::kPrepareKickoffBlue;
}
GameCommand freeKickCommand(TeamColor team) {
  return team == TeamColor::kYellow ? GameCommand::kDirectFreeYellow : GameCommand::kDirectFreeBlue;
}
bool isFreeKick(GameCommand c) { return c == GameCommand::kDirectFreeYellow || c == GameCommand::kDirectFreeBlue; }
bool isKickoffPreparation(GameCommand c) {
  return c == GameCommand::kPrepareKickoffYellow || c == GameCommand::kPrepareKickoffBlue;
}
/// The commands under which the ball is (or is about to be) played.
bool isLive(GameCommand c) { return c == GameCommand::kNormalStart || c == GameCommand::kForceStart || isFreeKick(c); }

void validateObservation(const RefereeObservation& o) {
  if (!std::isfinite(o.t) || o.t < 0 || o.t > kMaxTimestamp_s) {
    throw InputError(fmt::format("referee: observation t: expected a time in [0, {:g}] s, got {}", kMaxTimestamp_s, o.t));
  }
  if (!allFinite(o.ball_p_F) || !allFinite(o.ball_v_F) || !std::isfinite(o.ball_z) || !std::isfinite(o.ball_vz)) {
    throw InputError(fmt::format("referee: t = {} s: the ball's position, velocity or height is not finite", o.t));
  }
  for (std::size_t i = 0; i < o.robots.size(); ++i) {
    const RefereeObservation::Robot& r = o.robots[i];
    if (r.id < 0 || r.id > kMaxRobotId) {
      throw InputError(fmt::format("referee: t = {} s: robots[{}].id: expected 0..{}, got {}", o.t, i, kMaxRobotId, r.id));
    }
    if (!allFinite(r.p_F) || !allFinite(r.v_F)) {
      throw InputError(fmt::format("referee: t = {} s: robots[{}] ({} {}): position or velocity not finite", o.t, i,
                                   toString(r.team), r.id));
    }
  }
}

const RefereeObservation::Robot& robotOf(const RefereeObservation& o, const RobotRef& ref) {
  for (const RefereeObservation::Robot& r : o.robots) {
    if (r.team == ref.team && r.id == ref.id) return r;
  }
  throw InputError(fmt::format("referee: t = {} s: a contact names {} {}, which is not among the robots", o.t,
                               toString(ref.team), ref.id));
}

/// A game event of `type` against (or, for a goal, for) `team`, by robot `bot`, at `location`.
RefereeGameEvent gameEvent(std::string type, std::optional<TeamColor> team, std::optional<int> bot,
                           std::optional<Vec2> location) {
  RefereeGameEvent e;
  e.type = std::move(type);
  e.by_team = team;
  e.by_bot = bot;
  e.location = location;
  return e;
}

}  // namespace

std::string_view toString(FoulKind kind) {
  switch (kind) {
    case FoulKind::kStopSpeed: return "stop_speed";
    case FoulKind::kStopBallDistance: return "stop_ball_distance";
    case FoulKind::kFreeKickDistance: return "free_kick_distance";
    case FoulKind::kDefenderInDefenseArea: return "defender_in_defense_area";
    case FoulKind::kBallSpeed: return "ball_speed";
    case FoulKind::kCrash: return "crash";
  }
  return "?";
}

std::string_view toString(GameStage stage) {
  switch (stage) {
    case GameStage::kFirstHalfPre: return "NORMAL_FIRST_HALF_PRE";
    case GameStage::kFirstHalf: return "NORMAL_FIRST_HALF";
    case GameStage::kHalfTime: return "NORMAL_HALF_TIME";
    case GameStage::kSecondHalfPre: return "NORMAL_SECOND_HALF_PRE";
    case GameStage::kSecondHalf: return "NORMAL_SECOND_HALF";
    case GameStage::kPostGame: return "POST_GAME";
  }
  return "?";
}

std::string_view toString(GameCommand command) {
  switch (command) {
    case GameCommand::kHalt: return "HALT";
    case GameCommand::kStop: return "STOP";
    case GameCommand::kNormalStart: return "NORMAL_START";
    case GameCommand::kForceStart: return "FORCE_START";
    case GameCommand::kPrepareKickoffYellow: return "PREPARE_KICKOFF_YELLOW";
    case GameCommand::kPrepareKickoffBlue: return "PREPARE_KICKOFF_BLUE";
    case GameCommand::kDirectFreeYellow: return "DIRECT_FREE_YELLOW";
    case GameCommand::kDirectFreeBlue: return "DIRECT_FREE_BLUE";
  }
  return "?";
}

int FoulCounts::total(TeamColor team) const {
  int sum = 0;
  for (int c : counts[team == TeamColor::kYellow ? 0 : 1]) sum += c;
  return sum;
}

BuiltInReferee::BuiltInReferee(const RefereeParams& params, const FieldGeometry& field, RefereeSetup setup)
    : params_(params), field_(field), setup_(std::move(setup)) {
  const auto checkKeeper = [](std::string_view key, int id) {
    if (id < 0 || id > kMaxRobotId) {
      throw InputError(fmt::format("referee: {}: expected a robot id in 0..{}, got {}", key, kMaxRobotId, id));
    }
  };
  checkKeeper("yellow_goalkeeper", setup_.yellow_goalkeeper);
  checkKeeper("blue_goalkeeper", setup_.blue_goalkeeper);
  for (const std::string* name : {&setup_.yellow_name, &setup_.blue_name}) {
    if (name->size() > kMaxTeamNameLength) {
      throw InputError(fmt::format("referee: a team name of {} characters is longer than {}", name->size(),
                                   kMaxTeamNameLength));
    }
  }
  for (RefereeTeamInfo* team : {&yellow_, &blue_}) {
    team->foul_counter = 0;
    team->ball_placement_failures = 0;
    team->ball_placement_failures_reached = false;
    team->can_place_ball = false;
    team->max_allowed_bots = static_cast<std::uint32_t>(params_.max_robots);
    team->bot_substitution_intent = false;
    team->bot_substitution_allowed = false;
  }
}

TeamColor BuiltInReferee::defenderOfSide(double x) const {
  const bool positive = x >= 0;
  return positive == setup_.blue_team_on_positive_half ? TeamColor::kBlue : TeamColor::kYellow;
}

int BuiltInReferee::goalkeeperOf(TeamColor team) const {
  return team == TeamColor::kYellow ? setup_.yellow_goalkeeper : setup_.blue_goalkeeper;
}

void BuiltInReferee::addEvent(RefereeGameEvent event) {
  event.created_timestamp_us = setup_.start_epoch_us + microseconds(t_);
  events_.push_back(std::move(event));
}

void BuiltInReferee::issue(GameCommand command) {
  if (isLive(command)) events_.clear();  // the game continues
  command_ = command;
  ++command_counter_;  // unsigned: modulo 2^32, as the game controller's
  command_t_ = t_;
  counted_stop_speed_.clear();
  counted_stop_distance_.clear();
  counted_free_kick_.clear();
}

void BuiltInReferee::stoppage(Vec2 place_F, Restart restart, TeamColor restart_team, std::string reason) {
  designated_ = place_F;
  placement_pending_ = true;
  restart_ = restart;
  restart_team_ = restart_team;
  ball_in_play_ = false;
  status_ = std::move(reason);
  issue(GameCommand::kStop);
}

void BuiltInReferee::startRestart() {
  designated_.reset();
  restart_ball_F_ = last_ball_F_;
  switch (restart_) {
    case Restart::kKickoff: issue(kickoffCommand(restart_team_)); break;
    case Restart::kFreeKick: issue(freeKickCommand(restart_team_)); break;
    case Restart::kForceStart:
      issue(GameCommand::kForceStart);
      ball_in_play_ = true;
      progress_ball_F_ = last_ball_F_;
      progress_t_ = t_;
      break;
    case Restart::kNone: break;
  }
  restart_ = Restart::kNone;
}

void BuiltInReferee::advanceClocks(double dt) {
  const bool timed = stage_ == GameStage::kFirstHalf || stage_ == GameStage::kSecondHalf || stage_ == GameStage::kHalfTime;
  // The half-time break runs in HALT; a half's clock stops while the game is halted.
  if (timed && (command_ != GameCommand::kHalt || stage_ == GameStage::kHalfTime)) stage_time_left_ -= dt;
  if (command_ == GameCommand::kHalt) return;
  for (RefereeTeamInfo* team : {&yellow_, &blue_}) {
    for (double& left : team->yellow_card_times) left -= dt;
    std::erase_if(team->yellow_card_times, [](double left) { return left <= 0; });
    const auto cards = static_cast<std::uint32_t>(team->yellow_card_times.size());
    const auto max_robots = static_cast<std::uint32_t>(params_.max_robots);
    team->max_allowed_bots = max_robots > cards ? max_robots - cards : 0;
  }
}

Vec2 BuiltInReferee::freeKickPosition(Vec2 p_F) const {
  const double d = params_.placement_line_distance;
  const double x_max = std::max(0.0, 0.5 * field_.length - d);
  const double y_max = std::max(0.0, 0.5 * field_.width - d);
  double x = std::clamp(p_F.x(), -x_max, x_max);
  double y = std::clamp(p_F.y(), -y_max, y_max);
  // Either defense area grown by placement_defense_distance (as a rectangle): out along the nearer axis.
  const double x_in = 0.5 * field_.length - field_.defense_depth - params_.placement_defense_distance;
  const double y_out = 0.5 * field_.defense_width + params_.placement_defense_distance;
  if (std::abs(x) > x_in && std::abs(y) < y_out) {
    const double dx = std::abs(x) - x_in;
    const double dy = y_out - std::abs(y);
    if (dx <= dy || y_out > y_max) {
      x = sideOf(x) * x_in;
    } else {
      y = sideOf(y) * y_out;
    }
  }
  return {x, y};
}

void BuiltInReferee::addFoul(TeamColor team, FoulKind kind) {
  ++fouls_.counts[team == TeamColor::kYellow ? 0 : 1][static_cast<int>(kind)];
  RefereeTeamInfo& info = teamInfo(team);
  info.foul_counter = info.foul_counter.value_or(0) + 1;
  const auto per_card = static_cast<std::uint32_t>(params_.fouls_per_yellow_card);
  if (per_card > 0 && *info.foul_counter % per_card == 0) {
    ++info.yellow_cards;
    info.yellow_card_times.push_back(params_.yellow_card_duration);
    std::sort(info.yellow_card_times.begin(), info.yellow_card_times.end());
    const auto cards = static_cast<std::uint32_t>(info.yellow_card_times.size());
    const auto max_robots = static_cast<std::uint32_t>(params_.max_robots);
    info.max_allowed_bots = max_robots > cards ? max_robots - cards : 0;
  }
}

void BuiltInReferee::checkFouls(const RefereeObservation& o) {
  const double ball_speed = std::hypot(o.ball_v_F.norm(), o.ball_vz);
  const bool ball_fast = ball_speed > params_.max_ball_speed;
  const bool halted = command_ == GameCommand::kHalt;
  if (!halted) {
    const bool stop = command_ == GameCommand::kStop;
    const bool speed_counts = stop && t_ - command_t_ >= params_.foul_grace;
    const bool distance_counts =
        stop && !placement_pending_ && t_ - std::max(command_t_, placed_t_) >= params_.foul_grace;
    const bool free_kick_pending = isFreeKick(command_) && !ball_in_play_;
    for (const RefereeObservation::Robot& r : o.robots) {
      const RobotRef ref{r.team, r.id};
      const double hull_to_ball = (r.p_F - o.ball_p_F).norm() - field_.robot_radius;
      if (speed_counts && r.v_F.norm() > params_.stop_max_speed && !contains(counted_stop_speed_, ref)) {
        counted_stop_speed_.push_back(ref);
        addFoul(r.team, FoulKind::kStopSpeed);
        RefereeGameEvent e = gameEvent("BOT_TOO_FAST_IN_STOP", r.team, r.id, r.p_F);
        e.speed = r.v_F.norm();
        addEvent(std::move(e));
      }
      if (distance_counts && hull_to_ball < params_.stop_ball_distance && !contains(counted_stop_distance_, ref)) {
        counted_stop_distance_.push_back(ref);
        addFoul(r.team, FoulKind::kStopBallDistance);
      }
      if (free_kick_pending && r.team != restart_team_ && hull_to_ball < params_.stop_ball_distance &&
          !contains(counted_free_kick_, ref)) {
        counted_free_kick_.push_back(ref);
        addFoul(r.team, FoulKind::kFreeKickDistance);
        RefereeGameEvent e = gameEvent("DEFENDER_TOO_CLOSE_TO_KICK_POINT", r.team, r.id, r.p_F);
        e.distance = hull_to_ball;
        addEvent(std::move(e));
      }
    }
    // A non-goalkeeper entirely inside its own defense area begins touching the ball.
    const double half_length = 0.5 * field_.length;
    for (const RobotRef& ref : o.ball_contacts) {
      if (contains(previous_contacts_, ref) || ref.id == goalkeeperOf(ref.team)) continue;
      const RefereeObservation::Robot& r = robotOf(o, ref);
      const double own_side = (ref.team == TeamColor::kBlue) == setup_.blue_team_on_positive_half ? 1.0 : -1.0;
      const double x = own_side * r.p_F.x();  // towards its own goal line, positive
      const double radius = field_.robot_radius;
      if (x - radius >= half_length - field_.defense_depth && x + radius <= half_length &&
          std::abs(r.p_F.y()) + radius <= 0.5 * field_.defense_width) {
        addFoul(ref.team, FoulKind::kDefenderInDefenseArea);
        RefereeGameEvent e = gameEvent("DEFENDER_IN_DEFENSE_AREA", ref.team, ref.id, r.p_F);
        // To the nearest point outside the area: the nearest of its inner edges, plus the robot's radius.
        e.distance = std::min({x - (half_length - field_.defense_depth), half_length - x,
                               0.5 * field_.defense_width - std::abs(r.p_F.y())}) + radius;
        addEvent(std::move(e));
      }
    }
    // The ball got too fast: the last toucher's kick (once until it slows down again).
    if (ball_fast && !ball_was_fast_ && o.last_touch) {
      addFoul(o.last_touch->team, FoulKind::kBallSpeed);
      RefereeGameEvent e = gameEvent("BOT_KICKED_BALL_TOO_FAST", o.last_touch->team, o.last_touch->id, o.ball_p_F);
      e.speed = ball_speed;
      addEvent(std::move(e));
    }
    // Crashes: the velocity difference along the centre line, a → b.
    for (const RefereeObservation::Contact& c : o.contacts) {
      const RefereeObservation::Robot& a = robotOf(o, c.a);
      const RefereeObservation::Robot& b = robotOf(o, c.b);
      if (c.a.team == c.b.team) continue;
      const Vec2 ab = b.p_F - a.p_F;
      if (ab.norm() <= 0) continue;
      const double approach = (c.v_a_F - c.v_b_F).dot(ab / ab.norm());
      if (approach <= params_.crash_speed) continue;
      const double speed_a = c.v_a_F.norm();
      const double speed_b = c.v_b_F.norm();
      RefereeGameEvent e;
      e.location = 0.5 * (a.p_F + b.p_F);
      e.speed = approach;
      e.speed_difference = std::abs(speed_a - speed_b);
      if (std::abs(speed_a - speed_b) < params_.crash_drawn_speed_difference) {
        addFoul(c.a.team, FoulKind::kCrash);
        addFoul(c.b.team, FoulKind::kCrash);
        e.type = "BOT_CRASH_DRAWN";
        e.by_bot = c.a.team == TeamColor::kYellow ? c.a.id : c.b.id;
        e.other_bot = c.a.team == TeamColor::kBlue ? c.a.id : c.b.id;
      } else {
        const bool a_faster = speed_a > speed_b;
        const RobotRef& violator = a_faster ? c.a : c.b;
        addFoul(violator.team, FoulKind::kCrash);
        e.type = "BOT_CRASH_UNIQUE";
        e.by_team = violator.team;
        e.by_bot = violator.id;
        e.other_bot = a_faster ? c.b.id : c.a.id;
      }
      addEvent(std::move(e));
    }
  }
  previous_contacts_ = o.ball_contacts;
  ball_was_fast_ = ball_fast;
}

void BuiltInReferee::checkBall(const RefereeObservation& o) {
  const Vec2 p = o.ball_p_F;
  const double r = field_.ball_radius;
  const double half_length = 0.5 * field_.length;
  const double half_width = 0.5 * field_.width;
  const double d = params_.placement_line_distance;
  if (std::abs(p.x()) - r > half_length) {  // wholly over a goal line
    const double side = sideOf(p.x());
    const TeamColor defender = defenderOfSide(p.x());
    const TeamColor attacker = opponentOf(defender);
    if (std::abs(p.y()) < 0.5 * field_.goal_width && o.ball_z <= params_.goal_max_ball_height) {
      ++teamInfo(attacker).score;
      RefereeGameEvent e = gameEvent("GOAL", attacker, std::nullopt, p);
      if (o.last_touch) {
        e.kicking_team = o.last_touch->team;
        e.by_bot = o.last_touch->id;
      }
      e.max_ball_height = o.ball_z;
      addEvent(std::move(e));
      stoppage(Vec2::Zero(), Restart::kKickoff, defender, fmt::format("goal for {}", toString(attacker)));
      return;
    }
    const double corner_y = sideOf(p.y()) * (half_width - d);
    const bool corner = o.last_touch && o.last_touch->team == defender;
    RefereeGameEvent e = gameEvent("BALL_LEFT_FIELD_GOAL_LINE", corner ? defender : attacker, std::nullopt, p);
    if (o.last_touch) e.by_bot = o.last_touch->id;
    addEvent(std::move(e));
    if (corner) {
      stoppage(freeKickPosition({side * (half_length - d), corner_y}), Restart::kFreeKick, attacker,
               fmt::format("corner kick for {}", toString(attacker)));
    } else {
      stoppage(freeKickPosition({side * (half_length - params_.goal_kick_distance), corner_y}), Restart::kFreeKick,
               defender, fmt::format("goal kick for {}", toString(defender)));
    }
    return;
  }
  if (std::abs(p.y()) - r > half_width) {  // wholly over a touch line
    const TeamColor team = o.last_touch ? opponentOf(o.last_touch->team) : defenderOfSide(p.x());
    RefereeGameEvent e = gameEvent("BALL_LEFT_FIELD_TOUCH_LINE", opponentOf(team), std::nullopt, p);
    if (o.last_touch) e.by_bot = o.last_touch->id;
    addEvent(std::move(e));
    stoppage(freeKickPosition({p.x(), sideOf(p.y()) * (half_width - d)}), Restart::kFreeKick, team,
             fmt::format("ball over a touch line: free kick for {}", toString(team)));
  }
}

RefereeAction BuiltInReferee::update(const RefereeObservation& o) {
  validateObservation(o);
  if (started_ && o.t < t_) {
    throw InputError(fmt::format("referee: observation t = {} s is before the previous one, {} s", o.t, t_));
  }
  RefereeAction action;
  if (!started_) {
    started_ = true;
    t_ = o.t;
    last_ball_F_ = o.ball_p_F;
    stoppage(Vec2::Zero(), Restart::kKickoff, setup_.first_kickoff, "the first half's kick-off");
  }
  const double dt = o.t - t_;
  t_ = o.t;
  last_ball_F_ = o.ball_p_F;
  advanceClocks(dt);
  checkFouls(o);

  // The stages' clock.
  if ((stage_ == GameStage::kFirstHalf || stage_ == GameStage::kSecondHalf) && stage_time_left_ <= 0) {
    const bool first = stage_ == GameStage::kFirstHalf;
    stage_ = first ? GameStage::kHalfTime : GameStage::kPostGame;
    stage_time_left_ = first ? params_.half_time_duration : 0.0;
    designated_.reset();
    placement_pending_ = false;
    restart_ = Restart::kNone;
    ball_in_play_ = false;
    halted_from_.reset();
    status_ = first ? "half time" : "end of the game";
    issue(GameCommand::kHalt);
    return action;
  }
  if (stage_ == GameStage::kHalfTime && stage_time_left_ <= 0) {
    stage_ = GameStage::kSecondHalfPre;
    stage_time_left_ = 0;
    stoppage(Vec2::Zero(), Restart::kKickoff, opponentOf(setup_.first_kickoff), "the second half's kick-off");
  }

  switch (command_) {
    case GameCommand::kHalt: break;
    case GameCommand::kStop:
      if (placement_pending_) {
        if (t_ - command_t_ >= params_.placement_delay) {
          action.place_ball = designated_;
          last_ball_F_ = *designated_;
          placement_pending_ = false;
          placed_t_ = t_;
        }
      } else if (restart_ != Restart::kNone && t_ - command_t_ >= params_.stop_duration) {
        startRestart();
      }
      break;
    case GameCommand::kPrepareKickoffYellow:
    case GameCommand::kPrepareKickoffBlue:
      if (t_ - command_t_ >= params_.kickoff_ready_delay) {
        issue(GameCommand::kNormalStart);
        restart_ball_F_ = o.ball_p_F;
        if (stage_ == GameStage::kFirstHalfPre || stage_ == GameStage::kSecondHalfPre) {
          stage_ = stage_ == GameStage::kFirstHalfPre ? GameStage::kFirstHalf : GameStage::kSecondHalf;
          stage_time_left_ = params_.half_duration;
        }
        restart_team_ = command_ == GameCommand::kPrepareKickoffYellow ? TeamColor::kYellow : TeamColor::kBlue;
      }
      break;
    case GameCommand::kNormalStart:
    case GameCommand::kForceStart:
    case GameCommand::kDirectFreeYellow:
    case GameCommand::kDirectFreeBlue: {
      if (!ball_in_play_ && ((o.ball_p_F - restart_ball_F_).norm() > params_.in_play_distance ||
                             t_ - command_t_ >= params_.free_kick_timeout)) {
        ball_in_play_ = true;
        progress_ball_F_ = o.ball_p_F;
        progress_t_ = t_;
      }
      checkBall(o);
      if (!isLive(command_) || !ball_in_play_) break;
      if ((o.ball_p_F - progress_ball_F_).norm() > params_.no_progress_distance) {
        progress_ball_F_ = o.ball_p_F;
        progress_t_ = t_;
      } else if (t_ - progress_t_ >= params_.no_progress_timeout) {
        RefereeGameEvent e = gameEvent("NO_PROGRESS_IN_GAME", std::nullopt, std::nullopt, o.ball_p_F);
        e.time = t_ - progress_t_;
        addEvent(std::move(e));
        stoppage(clampToField(field_, o.ball_p_F), Restart::kForceStart, restart_team_, "no progress");
      }
      break;
    }
  }
  return action;
}

void BuiltInReferee::halt() {
  if (!started_ || command_ == GameCommand::kHalt) return;
  halted_from_ = command_;
  issue(GameCommand::kHalt);
}

void BuiltInReferee::resume() {
  if (!halted_from_ || command_ != GameCommand::kHalt) return;
  const GameCommand from = *halted_from_;
  halted_from_.reset();
  if (from == GameCommand::kStop) {
    placement_pending_ = designated_.has_value();
    issue(GameCommand::kStop);
  } else if (isKickoffPreparation(from)) {
    stoppage(Vec2::Zero(), Restart::kKickoff,
             from == GameCommand::kPrepareKickoffYellow ? TeamColor::kYellow : TeamColor::kBlue, status_);
  } else if (isFreeKick(from) && !ball_in_play_) {
    stoppage(restart_ball_F_, Restart::kFreeKick, restart_team_, status_);
  } else {
    stoppage(clampToField(field_, last_ball_F_), Restart::kForceStart, restart_team_, "resumed after HALT");
  }
}

RefereeMessage BuiltInReferee::message() const {
  RefereeMessage m;
  m.info.stage = std::string(toString(stage_));
  m.info.command = std::string(toString(command_));
  m.info.yellow_goalkeeper = setup_.yellow_goalkeeper;
  m.info.blue_goalkeeper = setup_.blue_goalkeeper;
  m.command_counter = command_counter_;
  m.packet_timestamp_us = setup_.start_epoch_us + microseconds(t_);
  m.command_timestamp_us = setup_.start_epoch_us + microseconds(command_t_);
  m.yellow_name = setup_.yellow_name;
  m.blue_name = setup_.blue_name;
  m.blue_team_on_positive_half = setup_.blue_team_on_positive_half;
  m.yellow = yellow_;
  m.blue = blue_;
  m.stage_time_left = stage_time_left_;
  if (command_ == GameCommand::kStop && designated_) m.designated_position = designated_;
  const double elapsed = t_ - command_t_;
  if (command_ == GameCommand::kStop && restart_ != Restart::kNone) {
    switch (restart_) {
      case Restart::kKickoff: m.next_command = std::string(toString(kickoffCommand(restart_team_))); break;
      case Restart::kFreeKick: m.next_command = std::string(toString(freeKickCommand(restart_team_))); break;
      case Restart::kForceStart: m.next_command = std::string(toString(GameCommand::kForceStart)); break;
      case Restart::kNone: break;
    }
    m.current_action_time_remaining = params_.stop_duration - elapsed;
  } else if (isKickoffPreparation(command_)) {
    m.next_command = std::string(toString(GameCommand::kNormalStart));
    m.current_action_time_remaining = params_.kickoff_ready_delay - elapsed;
  } else if ((isFreeKick(command_) || command_ == GameCommand::kNormalStart) && !ball_in_play_) {
    m.current_action_time_remaining = params_.free_kick_timeout - elapsed;
  }
  if (!status_.empty()) m.status_message = status_;
  m.game_events = events_;
  return m;
}

}  // namespace ssl
