// The league's packets ⇄ ssltool's SI types: the protocol boundary where millimetres become metres.
//
// Decoding takes a payload (a log message's or a datagram's bytes) and returns our plain types, so
// that no other part of the library sees a protobuf: ssl-vision's SSL_WrapperPacket → CameraFrame
// (world/detection.hpp) and VisionGeometry; the game controller's Referee → RefereeInfo
// (core/world_state.hpp) plus its command counter and timestamp. Encoding goes the other way, for
// logs we generate and packets we send. A payload that does not parse is nullopt; detections with a
// non-finite coordinate are dropped (a packet is never trusted to be sane).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/field.hpp"
#include "core/params.hpp"
#include "core/world_state.hpp"
#include "world/detection.hpp"

namespace ssl {

/// What a geometry packet says, in SI units. Only the fields FieldGeometry has are carried.
struct VisionGeometry {
  FieldGeometry field;                 ///< ball_radius and robot_radius from the packet when present,
                                       ///< else the rules' 0.0215 m and 0.09 m
  std::optional<BallParams> ball_model;  ///< the straight two-phase model, when the packet has it
};

/// One decoded ssl-vision wrapper packet.
struct VisionPacket {
  std::optional<CameraFrame> detection;
  std::optional<VisionGeometry> geometry;
};

/// @return nullopt when `payload` is not an SSL_WrapperPacket.
std::optional<VisionPacket> decodeVisionPacket(std::string_view payload);

/// An SSL_WrapperPacket carrying `frame` (and `geometry` when given), in the league's units.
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

}  // namespace ssl
