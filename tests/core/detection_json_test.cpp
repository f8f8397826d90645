#include "ssltool/core/detection_json.hpp"

#include <cstdint>
#include <limits>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace ssl {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

CameraFrame testFrame() {
  CameraFrame f;
  f.camera_id = 3;
  f.frame_number = 4294967295U;  // the largest frame counter
  f.t_capture = 12.3456789;
  f.t_sent = 12.35;
  f.balls = {{{1.23456789, -2.0}, 0.021, 0.93000000715}, {{0, 0}, 0, 1}};
  RobotDetection with;
  with.team = TeamColor::kBlue;
  with.id = 15;
  with.pos = {-4.5, 0.00004};
  with.orientation = -3.14159265;
  with.confidence = 0.8766;
  RobotDetection without;
  without.id = 2;
  f.robots = {with, without};
  return f;
}

std::string text(const CameraFrame& f, std::int64_t ns, NumberPrecision precision) {
  std::string out;
  appendCameraFrameJson(out, f, ns, precision);
  return out;
}

}  // namespace

TEST_CASE("appendCameraFrameJson writes the raw frame's keys sorted, rounded to the quanta", "[io][detection]") {
  const std::int64_t ns = 1'700'000'000'123'456'789;
  CHECK(text(testFrame(), ns, NumberPrecision::kRounded) ==
        R"({"balls":[{"confidence":0.93,"pos":[1.2346,-2],"z":0.021},{"confidence":1,"pos":[0,0],"z":0}],)"
        R"("camera_id":3,"frame_number":4294967295,"robots":[{"confidence":0.877,"id":15,"orientation":-3.142,)"
        R"("pos":[-4.5,0],"team":"blue"},{"confidence":1,"id":2,"orientation":null,"pos":[0,0],"team":"yellow"}],)"
        R"("t_capture":12.345679,"t_receive":1700000000.123457,"t_sent":12.35})");
}

TEST_CASE("appendCameraFrameJson in full reads back to the frame's doubles", "[io][detection]") {
  const CameraFrame f = testFrame();
  const std::int64_t ns = 1'700'000'000'123'456'789;
  const ordered_json j = ordered_json::parse(text(f, ns, NumberPrecision::kFull));
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  CHECK(keys == std::vector<std::string>{"balls", "camera_id", "frame_number", "robots", "t_capture", "t_receive", "t_sent"});
  CHECK(j["balls"][0]["pos"][0].get<double>() == f.balls[0].pos.x());
  CHECK(j["balls"][0]["confidence"].get<double>() == f.balls[0].confidence);
  CHECK(j["robots"][0]["orientation"].get<double>() == *f.robots[0].orientation);
  CHECK(j["robots"][1]["orientation"].is_null());
  CHECK(j["t_capture"].get<double>() == f.t_capture);
  CHECK(j["t_receive"].get<double>() == static_cast<double>(ns) * 1e-9);
}

TEST_CASE("t_receive rounds the nanoseconds to the microsecond exactly", "[io][detection]") {
  const CameraFrame f;
  const auto receive = [&](std::int64_t ns) {  // the text after "t_receive":
    const std::string all = text(f, ns, NumberPrecision::kRounded);
    const std::size_t from = all.find("\"t_receive\":") + 12;
    return all.substr(from, all.find(',', from) - from);
  };
  CHECK(receive(1'700'000'000'000'000'000) == "1700000000");
  CHECK(receive(1'700'000'000'000'000'499) == "1700000000");
  CHECK(receive(1'700'000'000'000'000'500) == "1700000000.000001");  // half a microsecond rounds away
  CHECK(receive(1'700'000'000'100'000'000) == "1700000000.1");
  CHECK(receive(-1'500) == "-0.000002");
  CHECK(receive(-400) == "0");  // never -0
  CHECK(receive(std::numeric_limits<std::int64_t>::min()) == "-9223372036.854776");
}

}  // namespace ssl
