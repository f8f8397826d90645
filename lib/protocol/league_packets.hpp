// The league's packets ⇄ ssltool's SI types: the protocol boundary where millimetres become metres.
//
// Decoding takes a payload (a log message's or a datagram's bytes) and returns our plain types, so
// that no other part of the library sees a protobuf: ssl-vision's SSL_WrapperPacket → CameraFrame
// (core/detection.hpp) and VisionGeometry; the game controller's Referee → RefereeInfo
// (core/world_state.hpp) plus its command counter, timestamps, team infos, placement target
// (mm → m), stage time and next command (µs → s). Encoding goes the other way, for
// logs we generate and packets we send. A payload that does not parse is nullopt; detections with a
// non-finite coordinate are dropped (a packet is never trusted to be sane).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/core/detection.hpp"
#include "ssltool/model/ball_params.hpp"
#include "ssltool/model/chip_model.hpp"  // ChipBallDamping: the chip model of a geometry packet

namespace ssl {

/// What a geometry packet says, in SI units: the one decoding of SSL_GeometryData.
struct VisionGeometry {
  FieldGeometry field;                 ///< ball_radius and robot_radius from the packet when present,
                                       ///< else the rules' 0.0215 m and 0.09 m; an optional field the
                                       ///< packet leaves out is 0 here, and its has_ flag below false
  bool has_defense_depth = false;      ///< the packet has penalty_area_depth
  bool has_defense_width = false;      ///< the packet has penalty_area_width
  bool has_center_circle_radius = false;
  std::optional<BallParams> ball_model;  ///< the straight two-phase model, when the packet has it
  std::optional<ChipBallDamping> chip_model;  ///< the fixed-loss chip model, when the packet has it
  std::vector<std::uint32_t> calibrated_camera_ids;  ///< camera_id of each camera calibration in the packet
};

/// One decoded ssl-vision wrapper packet.
struct VisionPacket {
  std::optional<CameraFrame> detection;
  std::optional<VisionGeometry> geometry;
};

/// @return nullopt when `payload` is not an SSL_WrapperPacket.
std::optional<VisionPacket> decodeVisionPacket(std::string_view payload);

/// An SSL_WrapperPacket carrying `frame` (and `geometry` when given: every field of its FieldGeometry
/// and its ball models; one calibration a calibrated_camera_ids entry, its id alone meaningful:
/// intrinsics and translation 0, rotation the identity; the has_ flags are not sent),
/// in the league's units.
std::string encodeVisionPacket(const CameraFrame& frame, const VisionGeometry* geometry = nullptr);

/// One team's Referee.TeamInfo, less its name (RefereeMessage::yellow_name, blue_name) and its
/// goalkeeper (RefereeInfo::yellow_goalkeeper, blue_goalkeeper): the scores, cards, timeouts and
/// counters. Durations in seconds (the wire's µs converted here); the proto's optional fields are
/// optionals, absent ones not sent. The defaults are what the game controller starts a match with
/// (ssl-facts.md §1b: 4 timeouts, 5 min of timeout time).
struct RefereeTeamInfo {
  std::uint32_t score = 0;
  std::uint32_t red_cards = 0;
  std::vector<double> yellow_card_times;  ///< time left of each active yellow card [s], ascending, in [0, 4294.967295]
  std::uint32_t yellow_cards = 0;         ///< every yellow card so far
  std::uint32_t timeouts = 4;             ///< timeouts left
  double timeout_time = 300;              ///< timeout time left [s], in [0, 4294.967295]
  std::optional<std::uint32_t> foul_counter;
  std::optional<std::uint32_t> ball_placement_failures;  ///< consecutive failures
  std::optional<bool> can_place_ball;
  std::optional<std::uint32_t> max_allowed_bots;
  std::optional<bool> bot_substitution_intent;
  std::optional<bool> ball_placement_failures_reached;
  std::optional<bool> bot_substitution_allowed;
  std::optional<std::uint32_t> bot_substitutions_left;
  std::optional<double> bot_substitution_time_left;  ///< [s], in [0, 4294.967295]

  bool operator==(const RefereeTeamInfo&) const = default;
};

/// One Referee.game_events entry, in SI units and the field frame (the wire's game events are in m
/// already). `type` is the GameEvent.Type name; the other fields are those of its sub-message where
/// protocol/proto/ssl_gc_game_event.proto carries it (ball left the field: by_team the last toucher,
/// by_bot, location; GOAL, INVALID_GOAL, POSSIBLE_GOAL: by_team the scorer, kicking_team, by_bot the
/// kicker, location, max_ball_height; BOT_TOO_FAST_IN_STOP: by_team, by_bot, location, speed;
/// DEFENDER_TOO_CLOSE_TO_KICK_POINT and DEFENDER_IN_DEFENSE_AREA: by_team, by_bot, location,
/// distance; BOT_KICKED_BALL_TOO_FAST: by_team, by_bot, location, speed (the ball's initial);
/// BOT_CRASH_UNIQUE: by_team the violator's, by_bot the violator, other_bot the victim, location,
/// speed, speed_difference; BOT_CRASH_DRAWN: by_bot yellow's robot, other_bot blue's, location,
/// speed, speed_difference; NO_PROGRESS_IN_GAME: location, time). Other types carry only their
/// type and time stamp here. Speeds, distances and times are floats on the wire.
struct RefereeGameEvent {
  std::string type;                           ///< e.g. "GOAL", "BOT_TOO_FAST_IN_STOP"
  std::optional<std::uint64_t> created_timestamp_us;  ///< [µs since the Unix epoch]
  std::optional<TeamColor> by_team;           ///< required on the wire by every type above that has it
  std::optional<TeamColor> kicking_team;
  std::optional<int> by_bot;                  ///< 0..kMaxRobotId
  std::optional<int> other_bot;               ///< 0..kMaxRobotId
  std::optional<Vec2> location;               ///< p_F [m]
  std::optional<double> speed;                ///< [m/s]
  std::optional<double> speed_difference;     ///< [m/s]
  std::optional<double> distance;             ///< [m]
  std::optional<double> time;                 ///< [s]
  std::optional<double> max_ball_height;      ///< [m]

  bool operator==(const RefereeGameEvent&) const = default;
};

/// One decoded Referee message. Not carried: game event proposals, match_type,
/// source_identifier, hull_color (decoding drops them, encoding leaves them out).
struct RefereeMessage {
  RefereeInfo info;
  std::uint32_t command_counter = 0;
  std::uint64_t packet_timestamp_us = 0;  ///< [µs since the Unix epoch]
  std::string yellow_name, blue_name;
  std::optional<bool> blue_team_on_positive_half;
  RefereeTeamInfo yellow, blue;
  /// When the current command was issued [µs since the Unix epoch]; encoding sends
  /// packet_timestamp_us when absent; always present decoded.
  std::optional<std::uint64_t> command_timestamp_us;
  std::optional<double> stage_time_left;      ///< [s], negative once the stage overruns (wire: sint64 µs)
  std::optional<Vec2> designated_position;    ///< ball placement target p_F [m] (wire: mm, float)
  std::optional<std::string> next_command;    ///< a Command name: what follows the current stoppage
  std::optional<double> current_action_time_remaining;  ///< [s], may be negative (wire: int64 µs)
  std::optional<std::string> status_message;  ///< for spectators: e.g. the reason of a stoppage
  std::vector<RefereeGameEvent> game_events;  ///< since the game last ran
};

/// @return nullopt when `payload` is not a Referee message.
std::optional<RefereeMessage> decodeReferee(std::string_view payload);

/// A Referee message. @throws InputError when `message.info.stage`, `.command` or `.next_command`
/// is not a name of the game controller's Stage / Command enums, a game event's type not a
/// GameEvent.Type name or its required by_team missing, a robot id outside 0..kMaxRobotId, or a
/// duration or position is not finite or outside what its wire field holds (the team infos'
/// [0, 4294.967295] s).
std::string encodeReferee(const RefereeMessage& message);

/// What `ssltool log info` counts of a packet, without the checks decodeVisionPacket makes on the
/// detections (a robot with a NaN position still shows its id). Filled by PacketDigester.
struct VisionDigest {
  bool has_detection = false;
  std::uint32_t camera_id = 0;                      ///< as sent (not clamped)
  double t_capture = 0;                             ///< [s], as sent (may be non-finite)
  std::vector<std::uint32_t> yellow_ids, blue_ids;  ///< robot ids of the detections that have one
  std::optional<VisionGeometry> geometry;
};
struct RefereeDigest {
  std::string stage;    ///< the Stage's name, or "stage_N" for a number the enum does not name
  std::string command;  ///< the Command's name, or "command_N"
  std::uint32_t command_counter = 0;
  std::string yellow_name, blue_name;
};
/// The robot ids of a TrackerWrapperPacket's tracked frame (none without one).
struct TrackerDigest {
  std::vector<std::uint32_t> yellow_ids, blue_ids;
};

/// Decodes payloads into digests, reusing its protobuf messages (and the digests' buffers) from one
/// payload to the next: the decoder of a pass over a whole log. Each call returns false, leaving
/// `out` unspecified, when `payload` does not parse as that message.
class PacketDigester {
 public:
  PacketDigester();
  ~PacketDigester();
  PacketDigester(const PacketDigester&) = delete;
  PacketDigester& operator=(const PacketDigester&) = delete;

  bool vision(std::string_view payload, VisionDigest& out);
  bool referee(std::string_view payload, RefereeDigest& out);
  bool tracker(std::string_view payload, TrackerDigest& out);

 private:
  struct Messages;
  std::unique_ptr<Messages> messages_;
};

}  // namespace ssl
