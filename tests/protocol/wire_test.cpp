// Wire-format tests of lib/protocol/proto: every message family is fed bytes written by hand from the
// league's specification (field number, wire type, value encoding) and decoded with
// ParseFromString, and every field is checked. A renumbered field, a wrong scalar type (float vs
// double, int64 vs sint64, ...) or a wrong enum number makes a check fail: the field then lands
// in the unknown fields (or decodes to another value) instead of the expected accessor.

#include "proto/grSim_Packet.pb.h"
#include "proto/grSim_Robotstatus.pb.h"
#include "proto/ssl_gc_common.pb.h"
#include "proto/ssl_gc_game_event.pb.h"
#include "proto/ssl_gc_referee_message.pb.h"
#include "proto/ssl_simulation_control.pb.h"
#include "proto/ssl_simulation_robot_control.pb.h"
#include "proto/ssl_simulation_robot_feedback.pb.h"
#include "proto/ssl_simulation_synchronous.pb.h"
#include "proto/ssl_vision_wrapper.pb.h"
#include "proto/ssl_vision_wrapper_legacy.pb.h"
#include "proto/ssl_vision_wrapper_tracked.pb.h"

#include <bit>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

#include <catch2/catch.hpp>
#include <google/protobuf/stubs/logging.h>
#include <google/protobuf/unknown_field_set.h>

namespace {

// Hand encoder of the protobuf wire format (https://protobuf.dev/programming-guides/encoding/):
// a field is a varint tag (field_number << 3 | wire_type) followed by its value.
class Wire {
 public:
  static constexpr std::uint32_t kVarint = 0;
  static constexpr std::uint32_t kFixed64 = 1;
  static constexpr std::uint32_t kLengthDelimited = 2;
  static constexpr std::uint32_t kFixed32 = 5;

  // uint32, uint64, bool and enum values, and non-negative int32/int64.
  Wire& varint(std::uint32_t field, std::uint64_t value) {
    tag(field, kVarint);
    rawVarint(value);
    return *this;
  }
  // int32/int64: negative values are sign-extended to 64 bits (ten bytes on the wire).
  Wire& int64(std::uint32_t field, std::int64_t value) {
    return varint(field, static_cast<std::uint64_t>(value));
  }
  // sint32/sint64: ZigZag, so that small negative numbers stay short.
  Wire& sint64(std::uint32_t field, std::int64_t value) {
    const auto u = static_cast<std::uint64_t>(value);
    return varint(field, (u << 1) ^ (value < 0 ? ~std::uint64_t{0} : std::uint64_t{0}));
  }
  Wire& boolean(std::uint32_t field, bool value) { return varint(field, value ? 1U : 0U); }
  Wire& f32(std::uint32_t field, float value) {
    tag(field, kFixed32);
    littleEndian(std::bit_cast<std::uint32_t>(value), 4);
    return *this;
  }
  Wire& f64(std::uint32_t field, double value) {
    tag(field, kFixed64);
    littleEndian(std::bit_cast<std::uint64_t>(value), 8);
    return *this;
  }
  Wire& bytes(std::uint32_t field, std::string_view value) {
    tag(field, kLengthDelimited);
    rawVarint(value.size());
    out_.append(value);
    return *this;
  }
  Wire& msg(std::uint32_t field, const Wire& sub) { return bytes(field, sub.str()); }
  // A packed repeated scalar field: one length-delimited record holding the bare varints.
  Wire& packedVarints(std::uint32_t field, std::initializer_list<std::uint64_t> values) {
    Wire body;
    for (const std::uint64_t v : values) body.rawVarint(v);
    return bytes(field, body.str());
  }

  [[nodiscard]] const std::string& str() const { return out_; }

 private:
  void tag(std::uint32_t field, std::uint32_t wire_type) {
    rawVarint((std::uint64_t{field} << 3) | wire_type);
  }
  void rawVarint(std::uint64_t v) {
    while (v >= 0x80) {
      out_.push_back(static_cast<char>((v & 0x7F) | 0x80));
      v >>= 7;
    }
    out_.push_back(static_cast<char>(v));
  }
  void littleEndian(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) {
      out_.push_back(static_cast<char>(v & 0xFF));
      v >>= 8;
    }
  }

  std::string out_;
};

Wire vec2(float x, float y) { return Wire{}.f32(1, x).f32(2, y); }
Wire vec3(float x, float y, float z) { return Wire{}.f32(1, x).f32(2, y).f32(3, z); }
Wire robotId(std::uint32_t id, std::uint32_t team) { return Wire{}.varint(1, id).varint(2, team); }

template <class Message>
int unknownFieldCount(const Message& m) {
  return m.GetReflection()->GetUnknownFields(m).field_count();
}

// Collects what libprotobuf logs (it names the missing required fields when a parse fails)
// instead of letting it reach stderr, for as long as it lives.
class ProtobufLogCapture {
 public:
  ProtobufLogCapture() : previous_(google::protobuf::SetLogHandler(&ProtobufLogCapture::handle)) {
    log().clear();
  }
  ~ProtobufLogCapture() { google::protobuf::SetLogHandler(previous_); }
  ProtobufLogCapture(const ProtobufLogCapture&) = delete;
  ProtobufLogCapture& operator=(const ProtobufLogCapture&) = delete;

  // Everything logged since the last call.
  static std::string take() { return std::exchange(log(), std::string{}); }

 private:
  static std::string& log() {
    static std::string text;
    return text;
  }
  static void handle(google::protobuf::LogLevel, const char*, int, const std::string& message) {
    log() += message;
    log() += '\n';
  }
  google::protobuf::LogHandler* previous_;
};

bool contains(std::string_view text, std::string_view part) {
  return text.find(part) != std::string_view::npos;
}

// --- ssl-vision -------------------------------------------------------------------------------

Wire detectionBall() {
  return Wire{}.f32(1, 0.875F).varint(2, 57).f32(3, 1234.5F).f32(4, -987.25F).f32(5, 42.5F)
      .f32(6, 311.5F).f32(7, 205.25F);
}
Wire detectionRobot(std::uint32_t id, float x) {
  return Wire{}.f32(1, 0.5F).varint(2, id).f32(3, x).f32(4, -250.0F).f32(5, 1.5F).f32(6, 100.0F)
      .f32(7, 200.0F).f32(8, 147.0F);
}
Wire detectionFrame() {
  return Wire{}.varint(1, 4242).f64(2, 1700000000.125).f64(3, 1700000000.25).varint(4, 3)
      .msg(5, detectionBall()).msg(6, detectionRobot(7, 1000.0F)).msg(6, detectionRobot(8, 2000.0F))
      .msg(7, detectionRobot(11, -3000.0F)).f64(8, 55.5);
}

void checkDetectionFrame(const SSL_DetectionFrame& f) {
  CHECK(f.frame_number() == 4242U);
  CHECK(f.t_capture() == 1700000000.125);
  CHECK(f.t_sent() == 1700000000.25);
  CHECK(f.camera_id() == 3U);
  REQUIRE(f.has_t_capture_camera());
  CHECK(f.t_capture_camera() == 55.5);
  REQUIRE(f.balls_size() == 1);
  const SSL_DetectionBall& b = f.balls(0);
  CHECK(b.confidence() == 0.875F);
  REQUIRE(b.has_area());
  CHECK(b.area() == 57U);
  CHECK(b.x() == 1234.5F);
  CHECK(b.y() == -987.25F);
  REQUIRE(b.has_z());
  CHECK(b.z() == 42.5F);
  CHECK(b.pixel_x() == 311.5F);
  CHECK(b.pixel_y() == 205.25F);
  REQUIRE(f.robots_yellow_size() == 2);
  REQUIRE(f.robots_blue_size() == 1);
  CHECK(f.robots_yellow(0).robot_id() == 7U);
  CHECK(f.robots_yellow(0).x() == 1000.0F);
  CHECK(f.robots_yellow(1).robot_id() == 8U);
  CHECK(f.robots_yellow(1).x() == 2000.0F);
  const SSL_DetectionRobot& r = f.robots_blue(0);
  CHECK(r.confidence() == 0.5F);
  REQUIRE(r.has_robot_id());
  CHECK(r.robot_id() == 11U);
  CHECK(r.x() == -3000.0F);
  CHECK(r.y() == -250.0F);
  REQUIRE(r.has_orientation());
  CHECK(r.orientation() == 1.5F);
  CHECK(r.pixel_x() == 100.0F);
  CHECK(r.pixel_y() == 200.0F);
  REQUIRE(r.has_height());
  CHECK(r.height() == 147.0F);
  CHECK(unknownFieldCount(f) == 0);
  CHECK(unknownFieldCount(b) == 0);
  CHECK(unknownFieldCount(r) == 0);
}

Wire fieldSize() {
  const Wire line = Wire{}.bytes(1, "TopTouchLine").msg(2, vec2(-6000.0F, 4500.0F))
                        .msg(3, vec2(6000.0F, 4500.0F)).f32(4, 10.0F).varint(5, 2);
  const Wire arc = Wire{}.bytes(1, "CenterCircle").msg(2, vec2(0.0F, 0.0F)).f32(3, 500.0F)
                       .f32(4, 0.0F).f32(5, 6.25F).f32(6, 10.0F).varint(7, 1);
  return Wire{}.varint(1, 12000).varint(2, 9000).varint(3, 1800).varint(4, 180).varint(5, 300)
      .msg(6, line).msg(7, arc).varint(8, 1800).varint(9, 3600).varint(10, 500).varint(11, 10)
      .varint(12, 8000).varint(13, 160).f32(14, 21.5F).f32(15, 90.0F).varint(16, 600)
      .varint(17, 300);
}
Wire calibration() {
  return Wire{}.varint(1, 2).f32(2, 550.5F).f32(3, 390.25F).f32(4, 290.75F).f32(5, 0.125F)
      .f32(6, 0.5F).f32(7, -0.5F).f32(8, 0.25F).f32(9, -0.25F).f32(10, 100.0F).f32(11, -200.0F)
      .f32(12, 4000.0F).f32(13, 3000.0F).f32(14, -2250.0F).f32(15, 4100.0F).varint(16, 780)
      .varint(17, 580);
}
Wire models() {
  return Wire{}.msg(1, Wire{}.f64(1, -3.0).f64(2, -0.4).f64(3, 0.7))
      .msg(2, Wire{}.f64(1, 0.6).f64(2, 0.95).f64(3, 0.7));
}

}  // namespace

TEST_CASE("hand encoder matches protobuf's own serialization", "[proto][wire]") {
  // Guards the helper itself: for a message whose fields are written in number order, protobuf
  // serializes exactly the bytes that the helper produces.
  SSL_DetectionBall ball;
  ball.set_confidence(0.875F);
  ball.set_area(57);
  ball.set_x(1234.5F);
  ball.set_y(-987.25F);
  ball.set_z(42.5F);
  ball.set_pixel_x(311.5F);
  ball.set_pixel_y(205.25F);
  CHECK(ball.SerializeAsString() == detectionBall().str());

  Referee::TeamInfo team;
  team.set_name("ER-Force");
  team.set_score(3);
  team.set_red_cards(0);
  team.add_yellow_card_times(120000000);
  team.add_yellow_card_times(5);
  team.set_yellow_cards(2);
  const std::string expected = Wire{}.bytes(1, "ER-Force").varint(2, 3).varint(3, 0)
                                   .packedVarints(4, {120000000, 5}).varint(5, 2).str();
  CHECK(team.SerializePartialAsString() == expected);

  Referee ref;
  ref.set_stage_time_left(-3);
  ref.set_current_action_time_remaining(-3);
  // sint64 -3 is ZigZag 5 (one byte); int64 -3 is ten bytes.
  CHECK(ref.SerializePartialAsString() ==
        Wire{}.sint64(3, -3).int64(15, -3).str());
  CHECK(Wire{}.sint64(3, -3).str() == std::string("\x18\x05", 2));
  CHECK(Wire{}.int64(15, -3).str().size() == 1 + 10);
}

TEST_CASE("vision wrapper with detection frame balls and robots and source", "[proto][vision]") {
  const Wire wire = Wire{}.msg(1, detectionFrame()).varint(3, 4);
  SSL_WrapperPacket packet;
  REQUIRE(packet.ParseFromString(wire.str()));
  REQUIRE(packet.has_detection());
  CHECK_FALSE(packet.has_geometry());
  checkDetectionFrame(packet.detection());
  REQUIRE(packet.has_source());
  CHECK(packet.source() == SSL_SOURCE_GRSIM);
  CHECK(unknownFieldCount(packet) == 0);
}

TEST_CASE("vision wrapper parses without the source field as older senders emit it", "[proto][vision]") {
  const Wire wire = Wire{}.msg(1, detectionFrame());
  SSL_WrapperPacket packet;
  REQUIRE(packet.ParseFromString(wire.str()));
  checkDetectionFrame(packet.detection());
  CHECK_FALSE(packet.has_source());
  CHECK(packet.source() == SSL_SOURCE_UNKNOWN);
}

TEST_CASE("vision geometry field size lines arcs calibration and ball models", "[proto][vision]") {
  const Wire geometry = Wire{}.msg(1, fieldSize()).msg(2, calibration()).msg(3, models());
  const Wire wire = Wire{}.msg(2, geometry).varint(3, 2);
  SSL_WrapperPacket packet;
  REQUIRE(packet.ParseFromString(wire.str()));
  REQUIRE(packet.has_geometry());
  CHECK(packet.source() == SSL_SOURCE_SSL_VISION);
  const SSL_GeometryData& g = packet.geometry();

  const SSL_GeometryFieldSize& f = g.field();
  CHECK(f.field_length() == 12000);
  CHECK(f.field_width() == 9000);
  CHECK(f.goal_width() == 1800);
  CHECK(f.goal_depth() == 180);
  CHECK(f.boundary_width() == 300);
  CHECK(f.penalty_area_depth() == 1800);
  CHECK(f.penalty_area_width() == 3600);
  CHECK(f.center_circle_radius() == 500);
  CHECK(f.line_thickness() == 10);
  CHECK(f.goal_center_to_penalty_mark() == 8000);
  CHECK(f.goal_height() == 160);
  CHECK(f.ball_radius() == 21.5F);
  CHECK(f.max_robot_radius() == 90.0F);
  REQUIRE(f.has_boundary_width_goal_line());
  CHECK(f.boundary_width_goal_line() == 600);
  REQUIRE(f.has_goal_substitution_area_width());
  CHECK(f.goal_substitution_area_width() == 300);
  CHECK(unknownFieldCount(f) == 0);

  REQUIRE(f.field_lines_size() == 1);
  const SSL_FieldLineSegment& line = f.field_lines(0);
  CHECK(line.name() == "TopTouchLine");
  CHECK(line.p1().x() == -6000.0F);
  CHECK(line.p1().y() == 4500.0F);
  CHECK(line.p2().x() == 6000.0F);
  CHECK(line.p2().y() == 4500.0F);
  CHECK(line.thickness() == 10.0F);
  CHECK(line.type() == TopTouchLine);

  REQUIRE(f.field_arcs_size() == 1);
  const SSL_FieldCircularArc& arc = f.field_arcs(0);
  CHECK(arc.name() == "CenterCircle");
  CHECK(arc.center().x() == 0.0F);
  CHECK(arc.radius() == 500.0F);
  CHECK(arc.a1() == 0.0F);
  CHECK(arc.a2() == 6.25F);
  CHECK(arc.thickness() == 10.0F);
  CHECK(arc.type() == CenterCircle);

  REQUIRE(g.calib_size() == 1);
  const SSL_GeometryCameraCalibration& c = g.calib(0);
  CHECK(c.camera_id() == 2U);
  CHECK(c.focal_length() == 550.5F);
  CHECK(c.principal_point_x() == 390.25F);
  CHECK(c.principal_point_y() == 290.75F);
  CHECK(c.distortion() == 0.125F);
  CHECK(c.q0() == 0.5F);
  CHECK(c.q1() == -0.5F);
  CHECK(c.q2() == 0.25F);
  CHECK(c.q3() == -0.25F);
  CHECK(c.tx() == 100.0F);
  CHECK(c.ty() == -200.0F);
  CHECK(c.tz() == 4000.0F);
  CHECK(c.derived_camera_world_tx() == 3000.0F);
  CHECK(c.derived_camera_world_ty() == -2250.0F);
  CHECK(c.derived_camera_world_tz() == 4100.0F);
  CHECK(c.pixel_image_width() == 780U);
  CHECK(c.pixel_image_height() == 580U);
  CHECK(unknownFieldCount(c) == 0);

  REQUIRE(g.has_models());
  REQUIRE(g.models().has_straight_two_phase());
  REQUIRE(g.models().has_chip_fixed_loss());
  const SSL_BallModelStraightTwoPhase& straight = g.models().straight_two_phase();
  CHECK(straight.acc_slide() == -3.0);
  CHECK(straight.acc_roll() == -0.4);
  CHECK(straight.k_switch() == 0.7);
  const SSL_BallModelChipFixedLoss& chip = g.models().chip_fixed_loss();
  CHECK(chip.damping_xy_first_hop() == 0.6);
  CHECK(chip.damping_xy_other_hops() == 0.95);
  CHECK(chip.damping_z() == 0.7);
}

TEST_CASE("unknown fields are tolerated and kept", "[proto][vision]") {
  // A newer sender may add fields: the parser keeps them aside and parses the rest.
  const Wire wire = Wire{}.msg(1, detectionFrame()).varint(99, 7).bytes(100, "future")
                        .f32(101, 1.0F).f64(102, 2.0);
  SSL_WrapperPacket packet;
  REQUIRE(packet.ParseFromString(wire.str()));
  checkDetectionFrame(packet.detection());
  CHECK(unknownFieldCount(packet) == 4);
  // They survive a round trip (a log rewriter does not lose them).
  SSL_WrapperPacket again;
  REQUIRE(again.ParseFromString(packet.SerializeAsString()));
  CHECK(unknownFieldCount(again) == 4);
  const auto& unknown = again.GetReflection()->GetUnknownFields(again);
  CHECK(unknown.field(0).number() == 99);
  CHECK(unknown.field(0).varint() == 7U);
  CHECK(unknown.field(1).length_delimited() == "future");
}

TEST_CASE("a message missing a required field fails to parse", "[proto][vision][referee]") {
  // SSL_DetectionFrame without camera_id (field 4, required).
  const ProtobufLogCapture capture;
  const Wire frame = Wire{}.varint(1, 1).f64(2, 1.0).f64(3, 2.0);
  SSL_DetectionFrame f;
  CHECK_FALSE(f.ParseFromString(frame.str()));
  CHECK(contains(ProtobufLogCapture::take(), "missing required fields: camera_id"));
  CHECK(f.ParsePartialFromString(frame.str()));  // the bytes themselves are well-formed
  CHECK_FALSE(f.IsInitialized());

  // The same missing field one level down also fails the wrapper.
  SSL_WrapperPacket packet;
  CHECK_FALSE(packet.ParseFromString(Wire{}.msg(1, frame).str()));
  CHECK(contains(ProtobufLogCapture::take(), "detection.camera_id"));

  // A ball without its required x.
  SSL_DetectionBall ball;
  CHECK_FALSE(ball.ParseFromString(Wire{}.f32(1, 1.0F).f32(4, 2.0F).f32(6, 3.0F).f32(7, 4.0F).str()));
  CHECK(contains(ProtobufLogCapture::take(), "missing required fields: x"));

  // A tracker packet without uuid.
  TrackerWrapperPacket tracked;
  CHECK_FALSE(tracked.ParseFromString(Wire{}.bytes(2, "name").str()));
  CHECK(contains(ProtobufLogCapture::take(), "missing required fields: uuid"));

  // Truncated bytes fail too.
  const std::string good = Wire{}.msg(1, detectionFrame()).str();
  CHECK_FALSE(packet.ParseFromString(good.substr(0, good.size() - 3)));
  CHECK(packet.ParseFromString(good));
}

TEST_CASE("legacy 2014 wrapper and geometry", "[proto][vision][legacy]") {
  Wire legacy_field;
  for (std::uint32_t n = 1; n <= 14; ++n) legacy_field.varint(n, 100 * n);
  const Wire geometry = Wire{}.msg(1, legacy_field).msg(2, calibration());
  const Wire wire = Wire{}.msg(1, detectionFrame()).msg(2, geometry);
  RoboCup2014Legacy::Wrapper::SSL_WrapperPacket packet;
  REQUIRE(packet.ParseFromString(wire.str()));
  checkDetectionFrame(packet.detection());
  const RoboCup2014Legacy::Geometry::SSL_GeometryFieldSize& f = packet.geometry().field();
  CHECK(f.line_width() == 100);
  CHECK(f.field_length() == 200);
  CHECK(f.field_width() == 300);
  CHECK(f.boundary_width() == 400);
  CHECK(f.referee_width() == 500);
  CHECK(f.goal_width() == 600);
  CHECK(f.goal_depth() == 700);
  CHECK(f.goal_wall_width() == 800);
  CHECK(f.center_circle_radius() == 900);
  CHECK(f.defense_radius() == 1000);
  CHECK(f.defense_stretch() == 1100);
  CHECK(f.free_kick_from_defense_dist() == 1200);
  CHECK(f.penalty_spot_from_field_line_dist() == 1300);
  CHECK(f.penalty_line_from_spot_dist() == 1400);
  REQUIRE(packet.geometry().calib_size() == 1);
  CHECK(packet.geometry().calib(0).focal_length() == 550.5F);
  // The legacy geometry lacks 13 of the 14 required fields of a one-field message.
  const ProtobufLogCapture capture;
  RoboCup2014Legacy::Geometry::SSL_GeometryFieldSize partial;
  CHECK_FALSE(partial.ParseFromString(Wire{}.varint(1, 10).str()));
  CHECK(contains(ProtobufLogCapture::take(), "penalty_line_from_spot_dist"));
}

// --- game controller --------------------------------------------------------------------------

namespace {
Wire teamInfo(std::string_view name, std::uint64_t score, std::uint64_t keeper) {
  return Wire{}.bytes(1, name).varint(2, score).varint(3, 1).packedVarints(4, {30000000, 90000000})
      .varint(5, 4).varint(6, 3).varint(7, 240000000).varint(8, keeper).varint(9, 2).varint(10, 1)
      .boolean(12, true).varint(13, 10).boolean(14, true).boolean(15, false).boolean(16, true)
      .varint(17, 5).varint(18, 7000000).varint(19, 2);
}
}  // namespace

TEST_CASE("referee message with team info designated position next command and game events",
          "[proto][referee]") {
  const Wire goal = Wire{}.varint(1, 2).varint(6, 1).varint(2, 5).msg(3, vec2(-6.0F, 0.25F))
                        .msg(4, vec2(-2.5F, 1.0F)).f32(5, 0.125F).varint(7, 6)
                        .varint(8, 1700000001000000).bytes(9, "own goal");
  const Wire goal_event = Wire{}.bytes(50, "event-1").varint(40, 8).bytes(41, "TIGERs AutoRef")
                              .bytes(41, "ER-Force AutoRef").varint(49, 1700000002000000)
                              .msg(8, goal);
  // bot_tipped_over (field 27) is one of the events this file leaves out: it must still parse.
  const Wire tipped = Wire{}.varint(1, 1).varint(2, 3);
  const Wire tipped_event = Wire{}.varint(40, 27).msg(27, tipped);
  const Wire proposal = Wire{}.bytes(3, "group-9").msg(1, goal_event).boolean(2, true);

  const Wire wire = Wire{}.varint(1, 1700000003000000).varint(2, 1).sint64(3, -1500000)
                        .varint(4, 16).varint(5, 77).varint(6, 1700000000500000)
                        .msg(7, teamInfo("TIGERs Mannheim", 2, 1))
                        .msg(8, teamInfo("ER-Force", 3, 0)).msg(9, Wire{}.f32(1, -1500.0F).f32(2, 750.5F))
                        .boolean(10, true).varint(12, 9).int64(15, -2500000)
                        .msg(16, goal_event).msg(16, tipped_event).msg(17, proposal)
                        .bytes(18, "0c6f3b0e-gc").varint(19, 2).bytes(20, "Ball placement");
  Referee ref;
  REQUIRE(ref.ParseFromString(wire.str()));
  CHECK(ref.packet_timestamp() == 1700000003000000U);
  CHECK(ref.stage() == Referee::NORMAL_FIRST_HALF);
  REQUIRE(ref.has_stage_time_left());
  CHECK(ref.stage_time_left() == -1500000);
  CHECK(ref.command() == Referee::BALL_PLACEMENT_YELLOW);
  CHECK(ref.command_counter() == 77U);
  CHECK(ref.command_timestamp() == 1700000000500000U);
  REQUIRE(ref.has_designated_position());
  CHECK(ref.designated_position().x() == -1500.0F);
  CHECK(ref.designated_position().y() == 750.5F);
  REQUIRE(ref.has_blue_team_on_positive_half());
  CHECK(ref.blue_team_on_positive_half());
  REQUIRE(ref.has_next_command());
  CHECK(ref.next_command() == Referee::DIRECT_FREE_BLUE);
  REQUIRE(ref.has_current_action_time_remaining());
  CHECK(ref.current_action_time_remaining() == -2500000);
  CHECK(ref.source_identifier() == "0c6f3b0e-gc");
  CHECK(ref.match_type() == ELIMINATION_PHASE);
  CHECK(ref.status_message() == "Ball placement");
  CHECK(unknownFieldCount(ref) == 0);

  const Referee::TeamInfo& y = ref.yellow();
  CHECK(y.name() == "TIGERs Mannheim");
  CHECK(y.score() == 2U);
  CHECK(y.red_cards() == 1U);
  REQUIRE(y.yellow_card_times_size() == 2);
  CHECK(y.yellow_card_times(0) == 30000000U);
  CHECK(y.yellow_card_times(1) == 90000000U);
  CHECK(y.yellow_cards() == 4U);
  CHECK(y.timeouts() == 3U);
  CHECK(y.timeout_time() == 240000000U);
  CHECK(y.goalkeeper() == 1U);
  CHECK(y.foul_counter() == 2U);
  CHECK(y.ball_placement_failures() == 1U);
  CHECK(y.can_place_ball());
  CHECK(y.max_allowed_bots() == 10U);
  CHECK(y.bot_substitution_intent());
  REQUIRE(y.has_ball_placement_failures_reached());
  CHECK_FALSE(y.ball_placement_failures_reached());
  CHECK(y.bot_substitution_allowed());
  CHECK(y.bot_substitutions_left() == 5U);
  CHECK(y.bot_substitution_time_left() == 7000000U);
  CHECK(y.hull_color() == HULL_COLOR_LIGHT);
  CHECK(unknownFieldCount(y) == 0);
  CHECK(ref.blue().name() == "ER-Force");
  CHECK(ref.blue().score() == 3U);
  CHECK(ref.blue().goalkeeper() == 0U);

  REQUIRE(ref.game_events_size() == 2);
  const GameEvent& e = ref.game_events(0);
  CHECK(e.id() == "event-1");
  CHECK(e.type() == GameEvent::GOAL);
  REQUIRE(e.origin_size() == 2);
  CHECK(e.origin(0) == "TIGERs AutoRef");
  CHECK(e.origin(1) == "ER-Force AutoRef");
  CHECK(e.created_timestamp() == 1700000002000000U);
  REQUIRE(e.event_case() == GameEvent::kGoal);
  const GameEvent::Goal& g = e.goal();
  CHECK(g.by_team() == BLUE);
  CHECK(g.kicking_team() == YELLOW);
  CHECK(g.kicking_bot() == 5U);
  CHECK(g.location().x() == -6.0F);
  CHECK(g.location().y() == 0.25F);
  CHECK(g.kick_location().x() == -2.5F);
  CHECK(g.max_ball_height() == 0.125F);
  CHECK(g.num_robots_by_team() == 6U);
  CHECK(g.last_touch_by_team() == 1700000001000000U);
  CHECK(g.message() == "own goal");

  const GameEvent& t = ref.game_events(1);
  CHECK(t.type() == GameEvent::BOT_TIPPED_OVER);
  CHECK(t.event_case() == GameEvent::EVENT_NOT_SET);
  CHECK(unknownFieldCount(t) == 1);  // kept, so re-serializing loses nothing

  REQUIRE(ref.game_event_proposals_size() == 1);
  const GameEventProposalGroup& p = ref.game_event_proposals(0);
  CHECK(p.id() == "group-9");
  CHECK(p.accepted());
  REQUIRE(p.game_events_size() == 1);
  CHECK(p.game_events(0).goal().kicking_bot() == 5U);

  // Without the optional fields the message still parses, with the league's defaults.
  const Wire minimal = Wire{}.varint(1, 1).varint(2, 0).varint(4, 0).varint(5, 0).varint(6, 0)
                           .msg(7, teamInfo("a", 0, 0)).msg(8, teamInfo("b", 0, 0));
  Referee small;
  REQUIRE(small.ParseFromString(minimal.str()));
  CHECK(small.command() == Referee::HALT);
  CHECK_FALSE(small.has_designated_position());
  CHECK_FALSE(small.has_blue_team_on_positive_half());
  CHECK_FALSE(small.has_next_command());
  CHECK(small.match_type() == UNKNOWN_MATCH);
  // Without the blue team info (required) it does not.
  const Wire no_blue = Wire{}.varint(1, 1).varint(2, 0).varint(4, 0).varint(5, 0).varint(6, 0)
                           .msg(7, teamInfo("a", 0, 0));
  const ProtobufLogCapture capture;
  CHECK_FALSE(small.ParseFromString(no_blue.str()));
  CHECK(contains(ProtobufLogCapture::take(), "missing required fields: blue"));
  // Nor with a team info that lacks the goalkeeper.
  const Wire no_keeper = Wire{}.bytes(1, "c").varint(2, 0).varint(3, 0).varint(5, 0).varint(6, 0)
                             .varint(7, 0);
  const Wire bad_team = Wire{}.varint(1, 1).varint(2, 0).varint(4, 0).varint(5, 0).varint(6, 0)
                            .msg(7, teamInfo("a", 0, 0)).msg(8, no_keeper);
  CHECK_FALSE(small.ParseFromString(bad_team.str()));
  CHECK(contains(ProtobufLogCapture::take(), "blue.goalkeeper"));
}

TEST_CASE("game event sub-messages kept in this file decode at their numbers", "[proto][referee]") {
  struct Case {
    std::uint32_t field;
    GameEvent::EventCase expected;
  };
  const Case cases[] = {
      {6, GameEvent::kBallLeftFieldTouchLine}, {7, GameEvent::kBallLeftFieldGoalLine},
      {11, GameEvent::kAimlessKick},           {18, GameEvent::kBotKickedBallTooFast},
      {22, GameEvent::kBotCrashUnique},        {29, GameEvent::kDefenderTooCloseToKickPoint},
      {28, GameEvent::kBotTooFastInStop},      {20, GameEvent::kBotInterferedPlacement},
      {39, GameEvent::kPossibleGoal},          {8, GameEvent::kGoal},
      {44, GameEvent::kInvalidGoal},           {14, GameEvent::kAttackerDoubleTouchedBall},
      {5, GameEvent::kPlacementSucceeded},     {3, GameEvent::kPlacementFailed}};
  for (const Case& c : cases) {
    CAPTURE(c.field);
    GameEvent e;
    // Every one of these starts with `required Team by_team = 1`.
    REQUIRE(e.ParseFromString(Wire{}.msg(c.field, Wire{}.varint(1, 1)).str()));
    CHECK(e.event_case() == c.expected);
    CHECK(unknownFieldCount(e) == 0);
  }
  GameEvent crash;
  REQUIRE(crash.ParseFromString(
      Wire{}.msg(21, Wire{}.varint(1, 4).varint(2, 9).msg(3, vec2(1.0F, 2.0F)).f32(4, 2.5F)
                         .f32(5, 0.25F).f32(6, 3.0F))
          .str()));
  REQUIRE(crash.event_case() == GameEvent::kBotCrashDrawn);
  CHECK(crash.bot_crash_drawn().bot_yellow() == 4U);
  CHECK(crash.bot_crash_drawn().bot_blue() == 9U);
  CHECK(crash.bot_crash_drawn().location().y() == 2.0F);
  CHECK(crash.bot_crash_drawn().crash_speed() == 2.5F);
  CHECK(crash.bot_crash_drawn().speed_diff() == 0.25F);
  CHECK(crash.bot_crash_drawn().crash_angle() == 3.0F);

  GameEvent stuck;
  REQUIRE(stuck.ParseFromString(Wire{}.msg(2, Wire{}.msg(1, vec2(0.5F, -0.5F)).f32(2, 10.0F)).str()));
  REQUIRE(stuck.event_case() == GameEvent::kNoProgressInGame);
  CHECK(stuck.no_progress_in_game().location().x() == 0.5F);
  CHECK(stuck.no_progress_in_game().time() == 10.0F);

  GameEvent placed;
  REQUIRE(placed.ParseFromString(
      Wire{}.msg(5, Wire{}.varint(1, 2).f32(2, 7.5F).f32(3, 0.05F).f32(4, 3.25F)).str()));
  CHECK(placed.placement_succeeded().by_team() == BLUE);
  CHECK(placed.placement_succeeded().time_taken() == 7.5F);
  CHECK(placed.placement_succeeded().precision() == 0.05F);
  CHECK(placed.placement_succeeded().distance() == 3.25F);

  GameEvent fast;
  REQUIRE(fast.ParseFromString(
      Wire{}.msg(18, Wire{}.varint(1, 1).varint(2, 3).msg(3, vec2(1.0F, 1.0F)).f32(4, 7.25F)
                         .boolean(5, true))
          .str()));
  CHECK(fast.bot_kicked_ball_too_fast().by_bot() == 3U);
  CHECK(fast.bot_kicked_ball_too_fast().initial_ball_speed() == 7.25F);
  CHECK(fast.bot_kicked_ball_too_fast().chipped());
}

// --- tracker ------------------------------------------------------------------------------------

TEST_CASE("tracker wrapper with frame balls kicked ball and robots", "[proto][tracker]") {
  const Wire ball = Wire{}.msg(1, vec3(1.5F, -2.25F, 0.125F)).msg(2, vec3(3.0F, 0.5F, 1.0F))
                        .f32(3, 0.75F);
  const Wire kicked = Wire{}.msg(1, vec2(1.0F, -1.0F)).msg(2, vec3(6.5F, 0.0F, 2.0F))
                          .f64(3, 1700000000.5).f64(4, 1700000002.75).msg(5, vec2(5.5F, -1.0F))
                          .msg(6, robotId(4, 2));
  const Wire robot = Wire{}.msg(1, robotId(9, 1)).msg(2, vec2(-3.5F, 2.5F)).f32(3, -1.25F)
                         .msg(4, vec2(0.5F, -0.25F)).f32(5, 2.0F).f32(6, 1.0F);
  const Wire frame = Wire{}.varint(1, 123456).f64(2, 1700000001.0625).msg(3, ball).msg(3, ball)
                         .msg(4, robot).msg(5, kicked).varint(6, 1).varint(6, 3);
  const Wire wire = Wire{}.bytes(1, "b5a1c2d3").bytes(2, "TIGERs AutoRef").msg(3, frame);

  TrackerWrapperPacket packet;
  REQUIRE(packet.ParseFromString(wire.str()));
  CHECK(packet.uuid() == "b5a1c2d3");
  CHECK(packet.source_name() == "TIGERs AutoRef");
  REQUIRE(packet.has_tracked_frame());
  const TrackedFrame& f = packet.tracked_frame();
  CHECK(f.frame_number() == 123456U);
  CHECK(f.timestamp() == 1700000001.0625);
  REQUIRE(f.balls_size() == 2);
  const TrackedBall& b = f.balls(0);
  CHECK(b.pos().x() == 1.5F);
  CHECK(b.pos().y() == -2.25F);
  CHECK(b.pos().z() == 0.125F);
  REQUIRE(b.has_vel());
  CHECK(b.vel().x() == 3.0F);
  CHECK(b.vel().y() == 0.5F);
  CHECK(b.vel().z() == 1.0F);
  CHECK(b.visibility() == 0.75F);

  REQUIRE(f.robots_size() == 1);
  const TrackedRobot& r = f.robots(0);
  CHECK(r.robot_id().id() == 9U);
  CHECK(r.robot_id().team() == YELLOW);
  CHECK(r.pos().x() == -3.5F);
  CHECK(r.pos().y() == 2.5F);
  CHECK(r.orientation() == -1.25F);
  CHECK(r.vel().x() == 0.5F);
  CHECK(r.vel().y() == -0.25F);
  CHECK(r.vel_angular() == 2.0F);
  CHECK(r.visibility() == 1.0F);

  REQUIRE(f.has_kicked_ball());
  const KickedBall& k = f.kicked_ball();
  CHECK(k.pos().x() == 1.0F);
  CHECK(k.pos().y() == -1.0F);
  CHECK(k.vel().x() == 6.5F);
  CHECK(k.vel().z() == 2.0F);
  CHECK(k.start_timestamp() == 1700000000.5);
  CHECK(k.stop_timestamp() == 1700000002.75);
  CHECK(k.stop_pos().x() == 5.5F);
  CHECK(k.robot_id().id() == 4U);
  CHECK(k.robot_id().team() == BLUE);

  REQUIRE(f.capabilities_size() == 2);
  CHECK(f.capabilities(0) == CAPABILITY_DETECT_FLYING_BALLS);
  CHECK(f.capabilities(1) == CAPABILITY_DETECT_KICKED_BALLS);
  CHECK(unknownFieldCount(f) == 0);
  CHECK(unknownFieldCount(r) == 0);
  CHECK(unknownFieldCount(k) == 0);

  // A tracked robot without its required orientation fails.
  const ProtobufLogCapture capture;
  TrackedRobot partial;
  CHECK_FALSE(partial.ParseFromString(Wire{}.msg(1, robotId(1, 1)).msg(2, vec2(0.0F, 0.0F)).str()));
  CHECK(contains(ProtobufLogCapture::take(), "missing required fields: orientation"));
}

// --- grSim --------------------------------------------------------------------------------------

TEST_CASE("grSim packet with commands robot command and replacement", "[proto][grsim]") {
  const Wire command = Wire{}.varint(1, 3).f32(2, 4.5F).f32(3, 1.25F).f32(4, 1.5F).f32(5, -0.75F)
                           .f32(6, 3.25F).boolean(7, true).boolean(8, false).f32(9, 10.0F)
                           .f32(10, -11.0F).f32(11, 12.5F).f32(12, -13.5F);
  const Wire commands = Wire{}.f64(1, 12.125).boolean(2, true).msg(3, command)
                            .msg(3, Wire{}.varint(1, 4).f32(2, 0.0F).f32(3, 0.0F).f32(4, 0.0F)
                                        .f32(5, 0.0F).f32(6, 0.0F).boolean(7, false)
                                        .boolean(8, false));
  const Wire ball = Wire{}.f64(1, 0.5).f64(2, -1.5).f64(3, 2.25).f64(4, -3.125);
  const Wire robot = Wire{}.f64(1, -2.0).f64(2, 1.75).f64(3, 90.0).varint(4, 6).boolean(5, true)
                         .boolean(6, false);
  const Wire replacement = Wire{}.msg(1, ball).msg(2, robot);
  const Wire wire = Wire{}.msg(1, commands).msg(2, replacement);

  grSim_Packet packet;
  REQUIRE(packet.ParseFromString(wire.str()));
  REQUIRE(packet.has_commands());
  const grSim_Commands& cs = packet.commands();
  CHECK(cs.timestamp() == 12.125);
  CHECK(cs.isteamyellow());
  REQUIRE(cs.robot_commands_size() == 2);
  const grSim_Robot_Command& c = cs.robot_commands(0);
  CHECK(c.id() == 3U);
  CHECK(c.kickspeedx() == 4.5F);
  CHECK(c.kickspeedz() == 1.25F);
  CHECK(c.veltangent() == 1.5F);
  CHECK(c.velnormal() == -0.75F);
  CHECK(c.velangular() == 3.25F);
  CHECK(c.spinner());
  CHECK_FALSE(c.wheelsspeed());
  CHECK(c.wheel1() == 10.0F);
  CHECK(c.wheel2() == -11.0F);
  CHECK(c.wheel3() == 12.5F);
  CHECK(c.wheel4() == -13.5F);
  CHECK(unknownFieldCount(c) == 0);
  CHECK(cs.robot_commands(1).id() == 4U);
  CHECK_FALSE(cs.robot_commands(1).has_wheel1());

  REQUIRE(packet.has_replacement());
  const grSim_Replacement& rep = packet.replacement();
  REQUIRE(rep.has_ball());
  CHECK(rep.ball().x() == 0.5);
  CHECK(rep.ball().y() == -1.5);
  CHECK(rep.ball().vx() == 2.25);
  CHECK(rep.ball().vy() == -3.125);
  REQUIRE(rep.robots_size() == 1);
  const grSim_RobotReplacement& r = rep.robots(0);
  CHECK(r.x() == -2.0);
  CHECK(r.y() == 1.75);
  CHECK(r.dir() == 90.0);
  CHECK(r.id() == 6U);
  CHECK(r.yellowteam());
  REQUIRE(r.has_turnon());
  CHECK_FALSE(r.turnon());
  CHECK(unknownFieldCount(r) == 0);

  // A robot command without wheelsspeed (required) fails.
  const ProtobufLogCapture capture;
  grSim_Robot_Command partial;
  CHECK_FALSE(partial.ParseFromString(Wire{}.varint(1, 1).f32(2, 0.0F).f32(3, 0.0F).f32(4, 0.0F)
                                          .f32(5, 0.0F).f32(6, 0.0F).boolean(7, false).str()));
  CHECK(contains(ProtobufLogCapture::take(), "missing required fields: wheelsspeed"));
}

TEST_CASE("grSim robot status feedback", "[proto][grsim]") {
  const Wire wire = Wire{}.msg(1, Wire{}.varint(1, 2).boolean(2, true).boolean(3, false).boolean(4, true))
                        .msg(1, Wire{}.varint(1, 10).boolean(2, false).boolean(3, true).boolean(4, false));
  Robots_Status status;
  REQUIRE(status.ParseFromString(wire.str()));
  REQUIRE(status.robots_status_size() == 2);
  CHECK(status.robots_status(0).robot_id() == 2);
  CHECK(status.robots_status(0).infrared());
  CHECK_FALSE(status.robots_status(0).flat_kick());
  CHECK(status.robots_status(0).chip_kick());
  CHECK(status.robots_status(1).robot_id() == 10);
  CHECK_FALSE(status.robots_status(1).infrared());
  CHECK(status.robots_status(1).flat_kick());
  CHECK_FALSE(status.robots_status(1).chip_kick());
}

// --- ssl-simulation-protocol --------------------------------------------------------------------

TEST_CASE("simulation robot control with each move command", "[proto][simulation]") {
  const Wire wheels = Wire{}.f32(1, 1.0F).f32(2, -2.0F).f32(3, 3.0F).f32(4, -4.0F);
  const Wire local = Wire{}.f32(1, 1.5F).f32(2, -0.5F).f32(3, 2.5F);
  const Wire global = Wire{}.f32(1, -1.25F).f32(2, 0.75F).f32(3, -3.5F);
  const Wire wire =
      Wire{}
          .msg(1, Wire{}.varint(1, 0).msg(2, Wire{}.msg(1, wheels)).f32(3, 5.5F).f32(4, 45.0F)
                      .f32(5, 1000.0F))
          .msg(1, Wire{}.varint(1, 1).msg(2, Wire{}.msg(2, local)))
          .msg(1, Wire{}.varint(1, 2).msg(2, Wire{}.msg(3, global)));
  RobotControl control;
  REQUIRE(control.ParseFromString(wire.str()));
  REQUIRE(control.robot_commands_size() == 3);

  const RobotCommand& c0 = control.robot_commands(0);
  CHECK(c0.id() == 0U);
  REQUIRE(c0.move_command().command_case() == RobotMoveCommand::kWheelVelocity);
  CHECK(c0.move_command().wheel_velocity().front_right() == 1.0F);
  CHECK(c0.move_command().wheel_velocity().back_right() == -2.0F);
  CHECK(c0.move_command().wheel_velocity().back_left() == 3.0F);
  CHECK(c0.move_command().wheel_velocity().front_left() == -4.0F);
  CHECK(c0.kick_speed() == 5.5F);
  CHECK(c0.kick_angle() == 45.0F);
  CHECK(c0.dribbler_speed() == 1000.0F);

  const RobotCommand& c1 = control.robot_commands(1);
  CHECK(c1.id() == 1U);
  REQUIRE(c1.move_command().command_case() == RobotMoveCommand::kLocalVelocity);
  CHECK(c1.move_command().local_velocity().forward() == 1.5F);
  CHECK(c1.move_command().local_velocity().left() == -0.5F);
  CHECK(c1.move_command().local_velocity().angular() == 2.5F);
  CHECK_FALSE(c1.has_kick_speed());
  CHECK(c1.kick_angle() == 0.0F);  // the league's default: a flat kick

  const RobotCommand& c2 = control.robot_commands(2);
  REQUIRE(c2.move_command().command_case() == RobotMoveCommand::kGlobalVelocity);
  CHECK(c2.move_command().global_velocity().vel_x() == -1.25F);
  CHECK(c2.move_command().global_velocity().vel_y() == 0.75F);
  CHECK(c2.move_command().global_velocity().vel_angular() == -3.5F);

  // A local velocity without its angular part (required) fails the whole packet.
  const ProtobufLogCapture capture;
  CHECK_FALSE(control.ParseFromString(
      Wire{}.msg(1, Wire{}.varint(1, 1).msg(2, Wire{}.msg(2, Wire{}.f32(1, 1.0F).f32(2, 1.0F))))
          .str()));
  CHECK(contains(ProtobufLogCapture::take(), "robot_commands[0].move_command.local_velocity.angular"));
}

TEST_CASE("simulation robot control response with errors and feedback", "[proto][simulation]") {
  const Wire any = Wire{}.bytes(1, "type.googleapis.com/Example").bytes(2, std::string("\x08\x01", 2));
  const Wire wire = Wire{}.msg(1, Wire{}.bytes(1, "UNSUPPORTED").varint(2, 4).bytes(3, "no global"))
                        .msg(2, Wire{}.msg(1, robotId(5, 2)).boolean(2, true).msg(3, any));
  RobotControlResponse response;
  REQUIRE(response.ParseFromString(wire.str()));
  REQUIRE(response.errors_size() == 1);
  CHECK(response.errors(0).code() == "UNSUPPORTED");
  CHECK(response.errors(0).unsupported_capability() == SIMULATOR_CAPABILITY_MOVE_GLOBAL_VELOCITY);
  CHECK(response.errors(0).message() == "no global");
  REQUIRE(response.feedback_size() == 1);
  const RobotFeedback& fb = response.feedback(0);
  CHECK(fb.id().id() == 5U);
  CHECK(fb.id().team() == BLUE);
  CHECK(fb.dribbler_ball_contact());
  REQUIRE(fb.has_custom());
  CHECK(fb.custom().type_url() == "type.googleapis.com/Example");
  CHECK(fb.custom().value() == std::string("\x08\x01", 2));
}

TEST_CASE("simulator command with teleport control and config", "[proto][simulation]") {
  const Wire ball = Wire{}.f32(1, 0.5F).f32(2, -0.25F).f32(3, 0.0215F).f32(4, 2.0F).f32(5, -1.0F)
                        .f32(6, 0.5F).boolean(7, true).boolean(8, true).boolean(9, false);
  const Wire robot = Wire{}.msg(1, robotId(3, 1)).f32(2, -4.0F).f32(3, 1.5F).f32(4, 3.0F)
                         .f32(5, 0.25F).f32(6, -0.5F).f32(7, 1.25F).boolean(8, true).boolean(9, true);
  const Wire control = Wire{}.msg(1, ball).msg(2, robot).f32(3, 2.0F);
  const Wire field = Wire{}.varint(1, 9000).varint(2, 6000).varint(3, 1000).varint(4, 180)
                         .varint(5, 300);
  const Wire limits = Wire{}.f32(1, 3.0F).f32(2, 50.0F).f32(3, 6.0F).f32(4, 40.0F).f32(5, 2.5F)
                          .f32(6, 10.0F);
  const Wire wheels = Wire{}.f32(1, 1.0F).f32(2, 2.25F).f32(3, 4.0F).f32(4, 5.25F);
  const Wire any = Wire{}.bytes(1, "type.googleapis.com/RobotSpecErForce").bytes(2, "");
  const Wire specs = Wire{}.msg(1, robotId(3, 1)).f32(2, 0.085F).f32(3, 0.14F).f32(4, 2.5F)
                         .f32(7, 6.5F).f32(8, 3.0F).f32(9, 0.075F).msg(10, limits).msg(13, wheels)
                         .msg(14, any);
  const Wire config = Wire{}.msg(1, Wire{}.msg(1, field)).msg(2, specs)
                          .msg(3, Wire{}.msg(1, any)).varint(4, 10020);
  const Wire wire = Wire{}.msg(1, control).msg(2, config);

  SimulatorCommand command;
  REQUIRE(command.ParseFromString(wire.str()));
  REQUIRE(command.has_control());
  const TeleportBall& b = command.control().teleport_ball();
  CHECK(b.x() == 0.5F);
  CHECK(b.y() == -0.25F);
  CHECK(b.z() == 0.0215F);
  CHECK(b.vx() == 2.0F);
  CHECK(b.vy() == -1.0F);
  CHECK(b.vz() == 0.5F);
  CHECK(b.teleport_safely());
  CHECK(b.roll());
  REQUIRE(b.has_by_force());
  CHECK_FALSE(b.by_force());
  REQUIRE(command.control().teleport_robot_size() == 1);
  const TeleportRobot& r = command.control().teleport_robot(0);
  CHECK(r.id().id() == 3U);
  CHECK(r.id().team() == YELLOW);
  CHECK(r.x() == -4.0F);
  CHECK(r.y() == 1.5F);
  CHECK(r.orientation() == 3.0F);
  CHECK(r.v_x() == 0.25F);
  CHECK(r.v_y() == -0.5F);
  CHECK(r.v_angular() == 1.25F);
  CHECK(r.present());
  CHECK(r.by_force());
  CHECK(command.control().simulation_speed() == 2.0F);

  REQUIRE(command.has_config());
  const SimulatorConfig& cfg = command.config();
  CHECK(cfg.geometry().field().field_length() == 9000);
  CHECK(cfg.geometry().field().boundary_width() == 300);
  REQUIRE(cfg.robot_specs_size() == 1);
  const RobotSpecs& s = cfg.robot_specs(0);
  CHECK(s.id().id() == 3U);
  CHECK(s.radius() == 0.085F);
  CHECK(s.height() == 0.14F);
  CHECK(s.mass() == 2.5F);
  CHECK(s.max_linear_kick_speed() == 6.5F);
  CHECK(s.max_chip_kick_speed() == 3.0F);
  CHECK(s.center_to_dribbler() == 0.075F);
  CHECK(s.limits().acc_speedup_absolute_max() == 3.0F);
  CHECK(s.limits().acc_speedup_angular_max() == 50.0F);
  CHECK(s.limits().acc_brake_absolute_max() == 6.0F);
  CHECK(s.limits().acc_brake_angular_max() == 40.0F);
  CHECK(s.limits().vel_absolute_max() == 2.5F);
  CHECK(s.limits().vel_angular_max() == 10.0F);
  CHECK(s.wheel_angles().front_right() == 1.0F);
  CHECK(s.wheel_angles().back_right() == 2.25F);
  CHECK(s.wheel_angles().back_left() == 4.0F);
  CHECK(s.wheel_angles().front_left() == 5.25F);
  REQUIRE(s.custom_size() == 1);
  CHECK(s.custom(0).type_url() == "type.googleapis.com/RobotSpecErForce");
  REQUIRE(cfg.realism_config().custom_size() == 1);
  CHECK(cfg.vision_port() == 10020U);
  CHECK(unknownFieldCount(s) == 0);

  // Unset robot specs fall back to the league's defaults.
  RobotSpecs bare;
  REQUIRE(bare.ParseFromString(Wire{}.msg(1, robotId(1, 2)).str()));
  CHECK(bare.radius() == 0.09F);
  CHECK(bare.height() == 0.15F);

  // A teleport without the robot id (required) fails.
  const ProtobufLogCapture capture;
  TeleportRobot no_id;
  CHECK_FALSE(no_id.ParseFromString(Wire{}.f32(2, 1.0F).str()));
  CHECK(contains(ProtobufLogCapture::take(), "missing required fields: id"));

  SimulatorResponse sim_response;
  REQUIRE(sim_response.ParseFromString(Wire{}.msg(1, Wire{}.bytes(1, "E1").bytes(3, "bad")).str()));
  REQUIRE(sim_response.errors_size() == 1);
  CHECK(sim_response.errors(0).code() == "E1");
  CHECK(sim_response.errors(0).message() == "bad");
}

TEST_CASE("synchronous simulation request and response", "[proto][simulation]") {
  SimulationSyncRequest request;
  REQUIRE(request.ParseFromString(
      Wire{}.f32(1, 0.016F).msg(2, Wire{}.msg(1, Wire{}.f32(3, 1.0F)))
          .msg(3, Wire{}.msg(1, Wire{}.varint(1, 7))).str()));
  CHECK(request.sim_step() == 0.016F);
  CHECK(request.simulator_command().control().simulation_speed() == 1.0F);
  REQUIRE(request.robot_control().robot_commands_size() == 1);
  CHECK(request.robot_control().robot_commands(0).id() == 7U);

  SimulationSyncResponse response;
  REQUIRE(response.ParseFromString(Wire{}.msg(1, detectionFrame()).msg(1, detectionFrame()).str()));
  REQUIRE(response.detection_size() == 2);
  checkDetectionFrame(response.detection(1));
}

TEST_CASE("enum numbers match the specification", "[proto][enums]") {
  CHECK(SSL_SOURCE_UNKNOWN == 0);
  CHECK(SSL_SOURCE_OTHER == 1);
  CHECK(SSL_SOURCE_SSL_VISION == 2);
  CHECK(SSL_SOURCE_VISION_PROCESSOR == 3);
  CHECK(SSL_SOURCE_GRSIM == 4);
  CHECK(SSL_SOURCE_ERFORCE_SIM == 5);

  CHECK(Undefined == 0);
  CHECK(CenterCircle == 1);
  CHECK(TopTouchLine == 2);
  CHECK(BottomTouchLine == 3);
  CHECK(LeftGoalLine == 4);
  CHECK(RightGoalLine == 5);
  CHECK(HalfwayLine == 6);
  CHECK(CenterLine == 7);
  CHECK(LeftPenaltyStretch == 8);
  CHECK(RightPenaltyStretch == 9);
  CHECK(LeftFieldLeftPenaltyStretch == 10);
  CHECK(LeftFieldRightPenaltyStretch == 11);
  CHECK(RightFieldLeftPenaltyStretch == 12);
  CHECK(RightFieldRightPenaltyStretch == 13);

  CHECK(Referee::NORMAL_FIRST_HALF_PRE == 0);
  CHECK(Referee::NORMAL_FIRST_HALF == 1);
  CHECK(Referee::NORMAL_HALF_TIME == 2);
  CHECK(Referee::NORMAL_SECOND_HALF_PRE == 3);
  CHECK(Referee::NORMAL_SECOND_HALF == 4);
  CHECK(Referee::EXTRA_TIME_BREAK == 5);
  CHECK(Referee::EXTRA_FIRST_HALF_PRE == 6);
  CHECK(Referee::EXTRA_FIRST_HALF == 7);
  CHECK(Referee::EXTRA_HALF_TIME == 8);
  CHECK(Referee::EXTRA_SECOND_HALF_PRE == 9);
  CHECK(Referee::EXTRA_SECOND_HALF == 10);
  CHECK(Referee::PENALTY_SHOOTOUT_BREAK == 11);
  CHECK(Referee::PENALTY_SHOOTOUT == 12);
  CHECK(Referee::POST_GAME == 13);

  CHECK(Referee::HALT == 0);
  CHECK(Referee::STOP == 1);
  CHECK(Referee::NORMAL_START == 2);
  CHECK(Referee::FORCE_START == 3);
  CHECK(Referee::PREPARE_KICKOFF_YELLOW == 4);
  CHECK(Referee::PREPARE_KICKOFF_BLUE == 5);
  CHECK(Referee::PREPARE_PENALTY_YELLOW == 6);
  CHECK(Referee::PREPARE_PENALTY_BLUE == 7);
  CHECK(Referee::DIRECT_FREE_YELLOW == 8);
  CHECK(Referee::DIRECT_FREE_BLUE == 9);
  CHECK(Referee::INDIRECT_FREE_YELLOW == 10);
  CHECK(Referee::INDIRECT_FREE_BLUE == 11);
  CHECK(Referee::TIMEOUT_YELLOW == 12);
  CHECK(Referee::TIMEOUT_BLUE == 13);
  CHECK(Referee::GOAL_YELLOW == 14);
  CHECK(Referee::GOAL_BLUE == 15);
  CHECK(Referee::BALL_PLACEMENT_YELLOW == 16);
  CHECK(Referee::BALL_PLACEMENT_BLUE == 17);

  CHECK(UNKNOWN_MATCH == 0);
  CHECK(GROUP_PHASE == 1);
  CHECK(ELIMINATION_PHASE == 2);
  CHECK(FRIENDLY == 3);
  CHECK(HULL_COLOR_UNKNOWN == 0);
  CHECK(HULL_COLOR_DARK == 1);
  CHECK(HULL_COLOR_LIGHT == 2);
  CHECK(UNKNOWN == 0);
  CHECK(YELLOW == 1);
  CHECK(BLUE == 2);
  CHECK(DIV_UNKNOWN == 0);
  CHECK(DIV_A == 1);
  CHECK(DIV_B == 2);

  CHECK(CAPABILITY_UNKNOWN == 0);
  CHECK(CAPABILITY_DETECT_FLYING_BALLS == 1);
  CHECK(CAPABILITY_DETECT_MULTIPLE_BALLS == 2);
  CHECK(CAPABILITY_DETECT_KICKED_BALLS == 3);

  CHECK(SIMULATOR_CAPABILITY_UNKNOWN == 1);
  CHECK(SIMULATOR_CAPABILITY_MOVE_WHEEL_VELOCITY == 2);
  CHECK(SIMULATOR_CAPABILITY_MOVE_LOCAL_VELOCITY == 3);
  CHECK(SIMULATOR_CAPABILITY_MOVE_GLOBAL_VELOCITY == 4);

  CHECK(GameEvent::UNKNOWN_GAME_EVENT_TYPE == 0);
  CHECK(GameEvent::BALL_LEFT_FIELD_TOUCH_LINE == 6);
  CHECK(GameEvent::BALL_LEFT_FIELD_GOAL_LINE == 7);
  CHECK(GameEvent::GOAL == 8);
  CHECK(GameEvent::AIMLESS_KICK == 11);
  CHECK(GameEvent::POSSIBLE_GOAL == 39);
  CHECK(GameEvent::INVALID_GOAL == 42);
  CHECK(GameEvent::BOT_DROPPED_PARTS == 47);
  CHECK(GameEvent::EXCESSIVE_BOT_SUBSTITUTION == 48);
  CHECK(GameEvent::PLACEMENT_FAILED == 3);
  CHECK(GameEvent::PLACEMENT_SUCCEEDED == 5);
}
