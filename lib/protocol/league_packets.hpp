// The league's packets ⇄ ssltool's SI types: the protocol boundary where millimetres become metres.
//
// Decoding takes a payload (a log message's or a datagram's bytes) and returns our plain types, so
// that no other part of the library sees a protobuf: ssl-vision's SSL_WrapperPacket → CameraFrame
// (core/detection.hpp) and VisionGeometry; the game controller's Referee → RefereeInfo
// (core/world_state.hpp) plus its command counter and timestamp. Encoding goes the other way, for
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
/// and its straight ball model; the has_ flags, the chip model and the calibrations are not sent),
/// in the league's units.
std::string encodeVisionPacket(const CameraFrame& frame, const VisionGeometry* geometry = nullptr);

/// One decoded Referee message.
struct RefereeMessage {
  RefereeInfo info;
  std::uint32_t command_counter = 0;
  std::uint64_t packet_timestamp_us = 0;  ///< [µs since the Unix epoch]
  std::string yellow_name, blue_name;
  std::optional<bool> blue_team_on_positive_half;
};

/// @return nullopt when `payload` is not a Referee message.
std::optional<RefereeMessage> decodeReferee(std::string_view payload);

/// A Referee message. @throws InputError when `message.info.stage` or `.command` is not a name of
/// the game controller's Stage / Command enums.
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
