#include "ssltool/protocol/league_packets.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/protocol/parse_message.hpp"
#include "proto/ssl_gc_referee_message.pb.h"
#include "proto/ssl_vision_wrapper.pb.h"
#include "proto/ssl_vision_wrapper_tracked.pb.h"

namespace ssl {
namespace {

constexpr double kMetresPerMillimetre = 1e-3;
constexpr double kMillimetresPerMetre = 1e3;

double metres(double millimetres) { return millimetres * kMetresPerMillimetre; }
float millimetres(double metres_value) { return static_cast<float>(metres_value * kMillimetresPerMetre); }
std::int32_t millimetresInt(double metres_value) {
  return static_cast<std::int32_t>(std::lround(metres_value * kMillimetresPerMetre));
}

double confidenceOf(float c) { return std::isfinite(c) ? std::clamp(static_cast<double>(c), 0.0, 1.0) : 0.0; }

void addRobots(const google::protobuf::RepeatedPtrField<SSL_DetectionRobot>& robots, TeamColor team,
               CameraFrame& frame) {
  for (const SSL_DetectionRobot& r : robots) {
    if (!r.has_robot_id() || r.robot_id() > static_cast<std::uint32_t>(kMaxRobotId)) continue;
    if (!std::isfinite(r.x()) || !std::isfinite(r.y())) continue;
    RobotDetection d;
    d.team = team;
    d.id = static_cast<int>(r.robot_id());
    d.pos = Vec2(metres(r.x()), metres(r.y()));
    if (r.has_orientation() && std::isfinite(r.orientation())) d.orientation = r.orientation();
    d.confidence = confidenceOf(r.confidence());
    frame.robots.push_back(d);
  }
}

CameraFrame cameraFrameOf(const SSL_DetectionFrame& f) {
  CameraFrame frame;
  frame.camera_id = static_cast<int>(std::min<std::uint32_t>(f.camera_id(), static_cast<std::uint32_t>(kMaxCameraId) + 1));
  frame.frame_number = f.frame_number();
  frame.t_capture = f.t_capture();
  frame.t_sent = f.t_sent();
  for (const SSL_DetectionBall& b : f.balls()) {
    if (!std::isfinite(b.x()) || !std::isfinite(b.y())) continue;
    BallDetection d;
    d.pos = Vec2(metres(b.x()), metres(b.y()));
    d.z = b.has_z() && std::isfinite(b.z()) ? metres(b.z()) : 0.0;
    d.confidence = confidenceOf(b.confidence());
    frame.balls.push_back(d);
  }
  addRobots(f.robots_yellow(), TeamColor::kYellow, frame);
  addRobots(f.robots_blue(), TeamColor::kBlue, frame);
  return frame;
}

VisionGeometry geometryOf(const SSL_GeometryData& g) {
  VisionGeometry out;
  const SSL_GeometryFieldSize& f = g.field();
  FieldGeometry& field = out.field;
  field.length = metres(f.field_length());
  field.width = metres(f.field_width());
  field.goal_width = metres(f.goal_width());
  field.goal_depth = metres(f.goal_depth());
  field.boundary_width_touch = metres(f.boundary_width());
  field.boundary_width_goal = f.has_boundary_width_goal_line() ? metres(f.boundary_width_goal_line())
                                                               : field.boundary_width_touch;
  field.defense_depth = metres(f.penalty_area_depth());
  field.defense_width = metres(f.penalty_area_width());
  field.center_circle_radius = metres(f.center_circle_radius());
  out.has_defense_depth = f.has_penalty_area_depth();
  out.has_defense_width = f.has_penalty_area_width();
  out.has_center_circle_radius = f.has_center_circle_radius();
  for (const SSL_GeometryCameraCalibration& c : g.calib()) out.calibrated_camera_ids.push_back(c.camera_id());
  field.ball_radius = f.has_ball_radius() && f.ball_radius() > 0 ? metres(f.ball_radius()) : 0.0215;
  field.robot_radius = f.has_max_robot_radius() && f.max_robot_radius() > 0 ? metres(f.max_robot_radius()) : 0.09;
  if (g.has_models() && g.models().has_straight_two_phase()) {
    const SSL_BallModelStraightTwoPhase& m = g.models().straight_two_phase();
    out.ball_model = BallParams{m.acc_slide(), m.acc_roll(), m.k_switch()};
  }
  if (g.has_models() && g.models().has_chip_fixed_loss()) {
    const SSL_BallModelChipFixedLoss& m = g.models().chip_fixed_loss();
    out.chip_model = ChipBallDamping{m.damping_xy_first_hop(), m.damping_xy_other_hops(), m.damping_z()};
  }
  return out;
}

void fillRobot(const RobotDetection& d, SSL_DetectionRobot& r) {
  r.set_confidence(static_cast<float>(d.confidence));
  r.set_robot_id(static_cast<std::uint32_t>(d.id));
  r.set_x(millimetres(d.pos.x()));
  r.set_y(millimetres(d.pos.y()));
  if (d.orientation) r.set_orientation(static_cast<float>(*d.orientation));
  r.set_pixel_x(0);
  r.set_pixel_y(0);
}

}  // namespace

std::optional<VisionPacket> decodeVisionPacket(std::string_view payload) {
  SSL_WrapperPacket wrapper;
  if (!parseWhole(wrapper, payload)) return std::nullopt;
  VisionPacket packet;
  if (wrapper.has_detection()) packet.detection = cameraFrameOf(wrapper.detection());
  if (wrapper.has_geometry()) packet.geometry = geometryOf(wrapper.geometry());
  return packet;
}

std::string encodeVisionPacket(const CameraFrame& frame, const VisionGeometry* geometry) {
  SSL_WrapperPacket wrapper;
  SSL_DetectionFrame& f = *wrapper.mutable_detection();
  f.set_frame_number(frame.frame_number);
  f.set_t_capture(frame.t_capture);
  f.set_t_sent(frame.t_sent);
  f.set_camera_id(static_cast<std::uint32_t>(frame.camera_id));
  for (const BallDetection& b : frame.balls) {
    SSL_DetectionBall& ball = *f.add_balls();
    ball.set_confidence(static_cast<float>(b.confidence));
    ball.set_x(millimetres(b.pos.x()));
    ball.set_y(millimetres(b.pos.y()));
    if (b.z != 0) ball.set_z(millimetres(b.z));
    ball.set_pixel_x(0);
    ball.set_pixel_y(0);
  }
  for (const RobotDetection& r : frame.robots) {
    fillRobot(r, r.team == TeamColor::kYellow ? *f.add_robots_yellow() : *f.add_robots_blue());
  }
  if (geometry != nullptr) {
    SSL_GeometryData& g = *wrapper.mutable_geometry();
    SSL_GeometryFieldSize& s = *g.mutable_field();
    const FieldGeometry& field = geometry->field;
    s.set_field_length(millimetresInt(field.length));
    s.set_field_width(millimetresInt(field.width));
    s.set_goal_width(millimetresInt(field.goal_width));
    s.set_goal_depth(millimetresInt(field.goal_depth));
    s.set_boundary_width(millimetresInt(field.boundary_width_touch));
    s.set_boundary_width_goal_line(millimetresInt(field.boundary_width_goal));
    s.set_penalty_area_depth(millimetresInt(field.defense_depth));
    s.set_penalty_area_width(millimetresInt(field.defense_width));
    s.set_center_circle_radius(millimetresInt(field.center_circle_radius));
    s.set_ball_radius(millimetres(field.ball_radius));
    s.set_max_robot_radius(millimetres(field.robot_radius));
    if (geometry->ball_model) {
      SSL_BallModelStraightTwoPhase& m = *g.mutable_models()->mutable_straight_two_phase();
      m.set_acc_slide(geometry->ball_model->acc_slide);
      m.set_acc_roll(geometry->ball_model->acc_roll);
      m.set_k_switch(geometry->ball_model->k_switch);
    }
    if (geometry->chip_model) {
      SSL_BallModelChipFixedLoss& m = *g.mutable_models()->mutable_chip_fixed_loss();
      m.set_damping_xy_first_hop(geometry->chip_model->xy_first_hop);
      m.set_damping_xy_other_hops(geometry->chip_model->xy_other_hops);
      m.set_damping_z(geometry->chip_model->z);
    }
    // A calibration a camera id: only its id is known here (no lens model); the required intrinsics
    // are 0, the rotation the identity quaternion.
    for (std::uint32_t id : geometry->calibrated_camera_ids) {
      SSL_GeometryCameraCalibration& c = *g.add_calib();
      c.set_camera_id(id);
      c.set_focal_length(0);
      c.set_principal_point_x(0);
      c.set_principal_point_y(0);
      c.set_distortion(0);
      c.set_q0(0);
      c.set_q1(0);
      c.set_q2(0);
      c.set_q3(1);
      c.set_tx(0);
      c.set_ty(0);
      c.set_tz(0);
    }
  }
  return wrapper.SerializeAsString();
}

namespace {

constexpr double kSecondsPerMicrosecond = 1e-6;
constexpr double kMicrosecondsPerSecond = 1e6;
/// The longest duration an uint32 µs field holds [s]: (2^32 − 1) µs.
constexpr double kMaxUint32Duration_s = static_cast<double>(std::numeric_limits<std::uint32_t>::max()) * 1e-6;
/// The longest duration a (s)int64 µs field is given here [s]: a year, far beyond any match.
constexpr double kMaxInt64Duration_s = 365.0 * 86400.0;

double seconds(std::int64_t microseconds) { return static_cast<double>(microseconds) * kSecondsPerMicrosecond; }

/// `value_s` in µs for an uint32 field. @throws InputError naming `key` when out of [0, 4294.967295] s.
std::uint32_t microsecondsUint32(double value_s, std::string_view key) {
  if (!std::isfinite(value_s) || value_s < 0 || value_s > kMaxUint32Duration_s) {
    throw InputError(fmt::format("referee: {}: expected a duration in [0, {}] s, got {}", key,
                                 kMaxUint32Duration_s, value_s));
  }
  return static_cast<std::uint32_t>(std::llround(value_s * kMicrosecondsPerSecond));
}

/// `value_s` in µs for a signed 64-bit field. @throws InputError naming `key` when not finite or beyond a year.
std::int64_t microsecondsInt64(double value_s, std::string_view key) {
  if (!std::isfinite(value_s) || std::abs(value_s) > kMaxInt64Duration_s) {
    throw InputError(fmt::format("referee: {}: expected a finite duration within ±{} s, got {}", key,
                                 kMaxInt64Duration_s, value_s));
  }
  return static_cast<std::int64_t>(std::llround(value_s * kMicrosecondsPerSecond));
}

Referee_Command commandOf(const std::string& name) {
  Referee_Command command{};
  if (!Referee_Command_Parse(name, &command)) {
    throw InputError(fmt::format("referee: unknown command {}", quotedValue(name)));
  }
  return command;
}

std::string commandName(Referee_Command command) {
  std::string name = Referee_Command_Name(command);
  if (name.empty()) name = fmt::format("COMMAND_{}", static_cast<int>(command));
  return name;
}

RefereeTeamInfo teamInfoOf(const Referee_TeamInfo& wire) {
  RefereeTeamInfo team;
  team.score = wire.score();
  team.red_cards = wire.red_cards();
  for (std::uint32_t t_us : wire.yellow_card_times()) team.yellow_card_times.push_back(seconds(t_us));
  team.yellow_cards = wire.yellow_cards();
  team.timeouts = wire.timeouts();
  team.timeout_time = seconds(wire.timeout_time());
  if (wire.has_foul_counter()) team.foul_counter = wire.foul_counter();
  if (wire.has_ball_placement_failures()) team.ball_placement_failures = wire.ball_placement_failures();
  if (wire.has_can_place_ball()) team.can_place_ball = wire.can_place_ball();
  if (wire.has_max_allowed_bots()) team.max_allowed_bots = wire.max_allowed_bots();
  if (wire.has_bot_substitution_intent()) team.bot_substitution_intent = wire.bot_substitution_intent();
  if (wire.has_ball_placement_failures_reached()) {
    team.ball_placement_failures_reached = wire.ball_placement_failures_reached();
  }
  if (wire.has_bot_substitution_allowed()) team.bot_substitution_allowed = wire.bot_substitution_allowed();
  if (wire.has_bot_substitutions_left()) team.bot_substitutions_left = wire.bot_substitutions_left();
  if (wire.has_bot_substitution_time_left()) team.bot_substitution_time_left = seconds(wire.bot_substitution_time_left());
  return team;
}

void fillTeamInfo(Referee_TeamInfo& wire, const RefereeTeamInfo& team, const std::string& name, int goalkeeper) {
  wire.set_name(name);
  wire.set_score(team.score);
  wire.set_red_cards(team.red_cards);
  for (double t : team.yellow_card_times) wire.add_yellow_card_times(microsecondsUint32(t, "yellow_card_times"));
  wire.set_yellow_cards(team.yellow_cards);
  wire.set_timeouts(team.timeouts);
  wire.set_timeout_time(microsecondsUint32(team.timeout_time, "timeout_time"));
  wire.set_goalkeeper(static_cast<std::uint32_t>(std::max(goalkeeper, 0)));
  if (team.foul_counter) wire.set_foul_counter(*team.foul_counter);
  if (team.ball_placement_failures) wire.set_ball_placement_failures(*team.ball_placement_failures);
  if (team.can_place_ball) wire.set_can_place_ball(*team.can_place_ball);
  if (team.max_allowed_bots) wire.set_max_allowed_bots(*team.max_allowed_bots);
  if (team.bot_substitution_intent) wire.set_bot_substitution_intent(*team.bot_substitution_intent);
  if (team.ball_placement_failures_reached) wire.set_ball_placement_failures_reached(*team.ball_placement_failures_reached);
  if (team.bot_substitution_allowed) wire.set_bot_substitution_allowed(*team.bot_substitution_allowed);
  if (team.bot_substitutions_left) wire.set_bot_substitutions_left(*team.bot_substitutions_left);
  if (team.bot_substitution_time_left) {
    wire.set_bot_substitution_time_left(microsecondsUint32(*team.bot_substitution_time_left, "bot_substitution_time_left"));
  }
}

Team wireTeam(TeamColor team) { return team == TeamColor::kYellow ? Team::YELLOW : Team::BLUE; }
std::optional<TeamColor> teamOf(Team team) {
  if (team == Team::YELLOW) return TeamColor::kYellow;
  if (team == Team::BLUE) return TeamColor::kBlue;
  return std::nullopt;
}
std::optional<int> botOf(bool has, std::uint32_t id) {
  if (!has || id > static_cast<std::uint32_t>(kMaxRobotId)) return std::nullopt;
  return static_cast<int>(id);
}
std::optional<double> floatOf(bool has, float value) {
  if (!has || !std::isfinite(value)) return std::nullopt;
  return static_cast<double>(value);
}
std::optional<Vec2> locationOf(bool has, const Vector2& v) {
  if (!has || !std::isfinite(v.x()) || !std::isfinite(v.y())) return std::nullopt;
  return Vec2(v.x(), v.y());
}

// The fields most sub-messages share (by_team = 1, by_bot = 2, location = 3).
template <class M>
void readCommon(const M& m, RefereeGameEvent& e) {
  e.by_team = teamOf(m.by_team());
  e.by_bot = botOf(m.has_by_bot(), m.by_bot());
  e.location = locationOf(m.has_location(), m.location());
}

RefereeGameEvent gameEventOf(const GameEvent& wire) {
  RefereeGameEvent e;
  e.type = GameEvent_Type_Name(wire.type());
  if (e.type.empty()) e.type = fmt::format("GAME_EVENT_{}", static_cast<int>(wire.type()));
  if (wire.has_created_timestamp()) e.created_timestamp_us = wire.created_timestamp();
  switch (wire.event_case()) {
    case GameEvent::kBallLeftFieldTouchLine: readCommon(wire.ball_left_field_touch_line(), e); break;
    case GameEvent::kBallLeftFieldGoalLine: readCommon(wire.ball_left_field_goal_line(), e); break;
    case GameEvent::kPossibleGoal:
    case GameEvent::kGoal:
    case GameEvent::kInvalidGoal: {
      const GameEvent::Goal& g = wire.event_case() == GameEvent::kGoal         ? wire.goal()
                                 : wire.event_case() == GameEvent::kInvalidGoal ? wire.invalid_goal()
                                                                                : wire.possible_goal();
      e.by_team = teamOf(g.by_team());
      if (g.has_kicking_team()) e.kicking_team = teamOf(g.kicking_team());
      e.by_bot = botOf(g.has_kicking_bot(), g.kicking_bot());
      e.location = locationOf(g.has_location(), g.location());
      e.max_ball_height = floatOf(g.has_max_ball_height(), g.max_ball_height());
      break;
    }
    case GameEvent::kBotTooFastInStop:
      readCommon(wire.bot_too_fast_in_stop(), e);
      e.speed = floatOf(wire.bot_too_fast_in_stop().has_speed(), wire.bot_too_fast_in_stop().speed());
      break;
    case GameEvent::kDefenderTooCloseToKickPoint:
      readCommon(wire.defender_too_close_to_kick_point(), e);
      e.distance = floatOf(wire.defender_too_close_to_kick_point().has_distance(),
                           wire.defender_too_close_to_kick_point().distance());
      break;
    case GameEvent::kDefenderInDefenseArea:
      readCommon(wire.defender_in_defense_area(), e);
      e.distance = floatOf(wire.defender_in_defense_area().has_distance(), wire.defender_in_defense_area().distance());
      break;
    case GameEvent::kBotKickedBallTooFast:
      readCommon(wire.bot_kicked_ball_too_fast(), e);
      e.speed = floatOf(wire.bot_kicked_ball_too_fast().has_initial_ball_speed(),
                        wire.bot_kicked_ball_too_fast().initial_ball_speed());
      break;
    case GameEvent::kBotCrashUnique: {
      const GameEvent::BotCrashUnique& c = wire.bot_crash_unique();
      e.by_team = teamOf(c.by_team());
      e.by_bot = botOf(c.has_violator(), c.violator());
      e.other_bot = botOf(c.has_victim(), c.victim());
      e.location = locationOf(c.has_location(), c.location());
      e.speed = floatOf(c.has_crash_speed(), c.crash_speed());
      e.speed_difference = floatOf(c.has_speed_diff(), c.speed_diff());
      break;
    }
    case GameEvent::kBotCrashDrawn: {
      const GameEvent::BotCrashDrawn& c = wire.bot_crash_drawn();
      e.by_bot = botOf(c.has_bot_yellow(), c.bot_yellow());
      e.other_bot = botOf(c.has_bot_blue(), c.bot_blue());
      e.location = locationOf(c.has_location(), c.location());
      e.speed = floatOf(c.has_crash_speed(), c.crash_speed());
      e.speed_difference = floatOf(c.has_speed_diff(), c.speed_diff());
      break;
    }
    case GameEvent::kNoProgressInGame:
      e.location = locationOf(wire.no_progress_in_game().has_location(), wire.no_progress_in_game().location());
      e.time = floatOf(wire.no_progress_in_game().has_time(), wire.no_progress_in_game().time());
      break;
    default: break;
  }
  return e;
}

/// A game event's float field. @throws InputError naming `key` when not finite or beyond ±1e6.
float wireFloat(double value, std::string_view key) {
  constexpr double kMaxEventValue = 1e6;  // any speed [m/s], distance [m] or time [s] of an event
  if (!std::isfinite(value) || std::abs(value) > kMaxEventValue) {
    throw InputError(fmt::format("referee: game event {}: expected a finite value within ±{:g}, got {}", key,
                                 kMaxEventValue, value));
  }
  return static_cast<float>(value);
}

void fillGameEvent(GameEvent& wire, const RefereeGameEvent& e) {
  GameEvent_Type type{};
  if (!GameEvent_Type_Parse(e.type, &type)) {
    throw InputError(fmt::format("referee: unknown game event type {}", quotedValue(e.type)));
  }
  wire.set_type(type);
  if (e.created_timestamp_us) wire.set_created_timestamp(*e.created_timestamp_us);
  const auto team = [&]() {
    if (!e.by_team) throw InputError(fmt::format("referee: game event {}: by_team is required", e.type));
    return wireTeam(*e.by_team);
  };
  const auto bot = [&](const std::optional<int>& id, std::string_view key) {
    if (*id < 0 || *id > kMaxRobotId) {
      throw InputError(fmt::format("referee: game event {}: {}: expected 0..{}, got {}", e.type, key, kMaxRobotId, *id));
    }
    return static_cast<std::uint32_t>(*id);
  };
  const auto location = [&](Vector2& v) {
    if (!allFinite(*e.location) || std::abs(e.location->x()) > kMaxLength_m || std::abs(e.location->y()) > kMaxLength_m) {
      throw InputError(fmt::format("referee: game event {}: location: expected finite coordinates within ±{} m",
                                   e.type, kMaxLength_m));
    }
    v.set_x(static_cast<float>(e.location->x()));
    v.set_y(static_cast<float>(e.location->y()));
  };
  const auto common = [&](auto& m) {
    m.set_by_team(team());
    if (e.by_bot) m.set_by_bot(bot(e.by_bot, "by_bot"));
    if (e.location) location(*m.mutable_location());
  };
  switch (type) {
    case GameEvent::BALL_LEFT_FIELD_TOUCH_LINE: common(*wire.mutable_ball_left_field_touch_line()); break;
    case GameEvent::BALL_LEFT_FIELD_GOAL_LINE: common(*wire.mutable_ball_left_field_goal_line()); break;
    case GameEvent::POSSIBLE_GOAL:
    case GameEvent::GOAL:
    case GameEvent::INVALID_GOAL: {
      GameEvent::Goal& g = type == GameEvent::GOAL           ? *wire.mutable_goal()
                           : type == GameEvent::INVALID_GOAL ? *wire.mutable_invalid_goal()
                                                             : *wire.mutable_possible_goal();
      g.set_by_team(team());
      if (e.kicking_team) g.set_kicking_team(wireTeam(*e.kicking_team));
      if (e.by_bot) g.set_kicking_bot(bot(e.by_bot, "by_bot"));
      if (e.location) location(*g.mutable_location());
      if (e.max_ball_height) g.set_max_ball_height(wireFloat(*e.max_ball_height, "max_ball_height"));
      break;
    }
    case GameEvent::BOT_TOO_FAST_IN_STOP: {
      GameEvent::BotTooFastInStop& m = *wire.mutable_bot_too_fast_in_stop();
      common(m);
      if (e.speed) m.set_speed(wireFloat(*e.speed, "speed"));
      break;
    }
    case GameEvent::DEFENDER_TOO_CLOSE_TO_KICK_POINT: {
      GameEvent::DefenderTooCloseToKickPoint& m = *wire.mutable_defender_too_close_to_kick_point();
      common(m);
      if (e.distance) m.set_distance(wireFloat(*e.distance, "distance"));
      break;
    }
    case GameEvent::DEFENDER_IN_DEFENSE_AREA: {
      GameEvent::DefenderInDefenseArea& m = *wire.mutable_defender_in_defense_area();
      common(m);
      if (e.distance) m.set_distance(wireFloat(*e.distance, "distance"));
      break;
    }
    case GameEvent::BOT_KICKED_BALL_TOO_FAST: {
      GameEvent::BotKickedBallTooFast& m = *wire.mutable_bot_kicked_ball_too_fast();
      common(m);
      if (e.speed) m.set_initial_ball_speed(wireFloat(*e.speed, "speed"));
      break;
    }
    case GameEvent::BOT_CRASH_UNIQUE: {
      GameEvent::BotCrashUnique& m = *wire.mutable_bot_crash_unique();
      m.set_by_team(team());
      if (e.by_bot) m.set_violator(bot(e.by_bot, "by_bot"));
      if (e.other_bot) m.set_victim(bot(e.other_bot, "other_bot"));
      if (e.location) location(*m.mutable_location());
      if (e.speed) m.set_crash_speed(wireFloat(*e.speed, "speed"));
      if (e.speed_difference) m.set_speed_diff(wireFloat(*e.speed_difference, "speed_difference"));
      break;
    }
    case GameEvent::BOT_CRASH_DRAWN: {
      GameEvent::BotCrashDrawn& m = *wire.mutable_bot_crash_drawn();
      if (e.by_bot) m.set_bot_yellow(bot(e.by_bot, "by_bot"));
      if (e.other_bot) m.set_bot_blue(bot(e.other_bot, "other_bot"));
      if (e.location) location(*m.mutable_location());
      if (e.speed) m.set_crash_speed(wireFloat(*e.speed, "speed"));
      if (e.speed_difference) m.set_speed_diff(wireFloat(*e.speed_difference, "speed_difference"));
      break;
    }
    case GameEvent::NO_PROGRESS_IN_GAME: {
      GameEvent::NoProgressInGame& m = *wire.mutable_no_progress_in_game();
      if (e.location) location(*m.mutable_location());
      if (e.time) m.set_time(wireFloat(*e.time, "time"));
      break;
    }
    default: break;
  }
}

}  // namespace

std::optional<RefereeMessage> decodeReferee(std::string_view payload) {
  Referee referee;
  if (!parseWhole(referee, payload)) return std::nullopt;
  RefereeMessage m;
  m.info.stage = Referee_Stage_Name(referee.stage());
  m.info.command = commandName(referee.command());
  if (m.info.stage.empty()) m.info.stage = fmt::format("STAGE_{}", static_cast<int>(referee.stage()));
  m.info.yellow_goalkeeper = referee.yellow().goalkeeper() <= static_cast<std::uint32_t>(kMaxRobotId)
                                 ? static_cast<int>(referee.yellow().goalkeeper()) : -1;
  m.info.blue_goalkeeper = referee.blue().goalkeeper() <= static_cast<std::uint32_t>(kMaxRobotId)
                               ? static_cast<int>(referee.blue().goalkeeper()) : -1;
  m.command_counter = referee.command_counter();
  m.packet_timestamp_us = referee.packet_timestamp();
  m.command_timestamp_us = referee.command_timestamp();
  m.yellow_name = referee.yellow().name();
  m.blue_name = referee.blue().name();
  m.yellow = teamInfoOf(referee.yellow());
  m.blue = teamInfoOf(referee.blue());
  if (referee.has_blue_team_on_positive_half()) m.blue_team_on_positive_half = referee.blue_team_on_positive_half();
  if (referee.has_stage_time_left()) m.stage_time_left = seconds(referee.stage_time_left());
  if (referee.has_designated_position() && std::isfinite(referee.designated_position().x()) &&
      std::isfinite(referee.designated_position().y())) {
    m.designated_position = Vec2(metres(referee.designated_position().x()), metres(referee.designated_position().y()));
  }
  if (referee.has_next_command()) m.next_command = commandName(referee.next_command());
  if (referee.has_current_action_time_remaining()) {
    m.current_action_time_remaining = seconds(referee.current_action_time_remaining());
  }
  if (referee.has_status_message()) m.status_message = referee.status_message();
  for (const GameEvent& event : referee.game_events()) m.game_events.push_back(gameEventOf(event));
  return m;
}

std::string encodeReferee(const RefereeMessage& message) {
  Referee referee;
  Referee_Stage stage{};
  if (!Referee_Stage_Parse(message.info.stage, &stage)) {
    throw InputError(fmt::format("referee: unknown stage {}", quotedValue(message.info.stage)));
  }
  referee.set_packet_timestamp(message.packet_timestamp_us);
  referee.set_stage(stage);
  referee.set_command(commandOf(message.info.command));
  referee.set_command_counter(message.command_counter);
  referee.set_command_timestamp(message.command_timestamp_us.value_or(message.packet_timestamp_us));
  fillTeamInfo(*referee.mutable_yellow(), message.yellow, message.yellow_name, message.info.yellow_goalkeeper);
  fillTeamInfo(*referee.mutable_blue(), message.blue, message.blue_name, message.info.blue_goalkeeper);
  if (message.blue_team_on_positive_half) referee.set_blue_team_on_positive_half(*message.blue_team_on_positive_half);
  if (message.stage_time_left) referee.set_stage_time_left(microsecondsInt64(*message.stage_time_left, "stage_time_left"));
  if (message.designated_position) {
    const Vec2& p = *message.designated_position;
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || std::abs(p.x()) > kMaxLength_m || std::abs(p.y()) > kMaxLength_m) {
      throw InputError(fmt::format("referee: designated_position: expected finite coordinates within ±{} m, got {},{}",
                                   kMaxLength_m, p.x(), p.y()));
    }
    referee.mutable_designated_position()->set_x(millimetres(p.x()));
    referee.mutable_designated_position()->set_y(millimetres(p.y()));
  }
  if (message.next_command) referee.set_next_command(commandOf(*message.next_command));
  if (message.current_action_time_remaining) {
    referee.set_current_action_time_remaining(
        microsecondsInt64(*message.current_action_time_remaining, "current_action_time_remaining"));
  }
  if (message.status_message) referee.set_status_message(*message.status_message);
  for (const RefereeGameEvent& event : message.game_events) fillGameEvent(*referee.add_game_events(), event);
  return referee.SerializeAsString();
}

struct PacketDigester::Messages {
  SSL_WrapperPacket wrapper;
  Referee referee;
  TrackerWrapperPacket tracker;
};

PacketDigester::PacketDigester() : messages_(std::make_unique<Messages>()) {}
PacketDigester::~PacketDigester() = default;

bool PacketDigester::vision(std::string_view payload, VisionDigest& out) {
  SSL_WrapperPacket& wrapper = messages_->wrapper;
  if (!parseWhole(wrapper, payload)) return false;
  out.has_detection = wrapper.has_detection();
  out.yellow_ids.clear();
  out.blue_ids.clear();
  if (out.has_detection) {
    const SSL_DetectionFrame& d = wrapper.detection();
    out.camera_id = d.camera_id();
    out.t_capture = d.t_capture();
    for (const SSL_DetectionRobot& r : d.robots_yellow()) {
      if (r.has_robot_id()) out.yellow_ids.push_back(r.robot_id());
    }
    for (const SSL_DetectionRobot& r : d.robots_blue()) {
      if (r.has_robot_id()) out.blue_ids.push_back(r.robot_id());
    }
  }
  out.geometry.reset();
  if (wrapper.has_geometry()) out.geometry = geometryOf(wrapper.geometry());
  return true;
}

bool PacketDigester::referee(std::string_view payload, RefereeDigest& out) {
  Referee& referee = messages_->referee;
  if (!parseWhole(referee, payload)) return false;
  out.stage = Referee_Stage_Name(referee.stage());
  if (out.stage.empty()) out.stage = fmt::format("stage_{}", static_cast<int>(referee.stage()));
  out.command = Referee_Command_Name(referee.command());
  if (out.command.empty()) out.command = fmt::format("command_{}", static_cast<int>(referee.command()));
  out.command_counter = referee.command_counter();
  out.yellow_name = referee.yellow().name();
  out.blue_name = referee.blue().name();
  return true;
}

bool PacketDigester::tracker(std::string_view payload, TrackerDigest& out) {
  TrackerWrapperPacket& tracker = messages_->tracker;
  if (!parseWhole(tracker, payload)) return false;
  out.yellow_ids.clear();
  out.blue_ids.clear();
  if (tracker.has_tracked_frame()) {
    for (const TrackedRobot& r : tracker.tracked_frame().robots()) {
      if (r.robot_id().team() == ::YELLOW) out.yellow_ids.push_back(r.robot_id().id());
      if (r.robot_id().team() == ::BLUE) out.blue_ids.push_back(r.robot_id().id());
    }
  }
  return true;
}

}  // namespace ssl
