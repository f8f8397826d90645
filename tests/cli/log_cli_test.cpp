// ssltool log end to end: info (text, JSON, damage, not a log), cut, index and record.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <thread>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

#include "ssltool/protocol/league_packets.hpp"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/net/udp.hpp"

namespace ssl {
namespace {

using nlohmann::json;
constexpr std::int64_t kT0_ns = 1'700'000'000'000'000'000;

// Two cameras at 60 Hz for 2 s (the first frame of camera 0 with geometry), robots yellow 1, 2 and
// blue 5, and the referee going from HALT to NORMAL_START in NORMAL_FIRST_HALF.
std::string writeSampleLog(const std::string& dir) {
  const std::string path = dir + "/sample.log";
  LogWriter writer(path);
  VisionGeometry g;
  g.field.length = 12.0;
  g.field.width = 9.0;
  g.field.goal_width = 1.8;
  g.field.goal_depth = 0.18;
  g.field.boundary_width_touch = 0.3;
  g.field.boundary_width_goal = 0.3;
  g.field.defense_depth = 1.8;
  g.field.defense_width = 3.6;
  g.field.center_circle_radius = 0.5;
  g.field.ball_radius = 0.0215;
  g.field.robot_radius = 0.09;
  g.ball_model = BallParams{-3.0, -0.26, 0.64};
  for (int k = 0; k < 120; ++k) {
    for (int cam = 0; cam < 2; ++cam) {
      CameraFrame f;
      f.camera_id = cam;
      f.frame_number = static_cast<std::uint32_t>(k);
      f.t_capture = 1700000000.0 + k / 60.0 + cam * 0.001;
      f.t_sent = f.t_capture + 0.003;
      f.balls.push_back({Vec2(0.01 * k, 0.0), 0.0, 0.9});
      f.robots.push_back({cam == 0 ? TeamColor::kYellow : TeamColor::kBlue, cam == 0 ? 1 + k % 2 : 5, Vec2(-1.0, 1.0), 0.5, 0.9});
      LogMessage m;
      m.timestamp_ns = kT0_ns + static_cast<std::int64_t>(k) * 16'666'667 + cam * 1'000'000;
      m.type = static_cast<std::int32_t>(LogMessageType::kVision2014);
      m.payload = encodeVisionPacket(f, k == 0 && cam == 0 ? &g : nullptr);
      writer.write(m);
    }
    if (k % 30 == 0) {
      RefereeMessage r;
      r.info = {"NORMAL_FIRST_HALF", k < 60 ? "HALT" : "NORMAL_START", 0, 5};
      r.command_counter = k < 60 ? 1 : 2;
      r.yellow_name = "Yellow FC";
      r.blue_name = "Blue United";
      LogMessage m;
      m.timestamp_ns = kT0_ns + static_cast<std::int64_t>(k) * 16'666'667 + 500'000;
      m.type = static_cast<std::int32_t>(LogMessageType::kReferee);
      m.payload = encodeReferee(r);
      writer.write(m);
    }
  }
  writer.close();
  return path;
}

std::uint64_t countMessages(const std::string& path) {
  LogReader reader(path);
  LogMessage m;
  std::uint64_t n = 0;
  while (reader.next(m)) ++n;
  return n;
}

TEST_CASE("log info reports messages, cameras, robots, referee and geometry") {
  const test::TempDir tmp("log_info");
  const std::string& dir = tmp.string();
  const std::string log = writeSampleLog(dir);
  const test::RunResult r = test::runSsltool("log info --json " + log);
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  CHECK(j["messages"] == 244);
  CHECK(j["messages_by_type"]["vision_2014"] == 240);
  CHECK(j["messages_by_type"]["referee"] == 4);
  CHECK(j["duration_s"].get<double>() == Approx(119 * 0.016666667 + 0.001).margin(1e-6));
  REQUIRE(j["cameras"].size() == 2);
  CHECK(j["cameras"][0]["frames"] == 120);
  CHECK(j["cameras"][1]["frame_rate_hz"].get<double>() == Approx(60.0).epsilon(1e-6));
  CHECK(j["robots"]["yellow"] == json::array({1, 2}));
  CHECK(j["robots"]["blue"] == json::array({5}));
  CHECK(j["teams"]["blue"] == "Blue United");
  CHECK(j["stages"]["NORMAL_FIRST_HALF"] == 1);
  CHECK(j["commands"]["HALT"] == 1);
  CHECK(j["commands"]["NORMAL_START"] == 1);
  CHECK(j["geometry"]["field_length_m"] == 12.0);
  CHECK(j["geometry"]["ball_model"]["acc_roll"] == -0.26);
  CHECK(j["damage"].is_null());
  CHECK(j["compressed"] == false);

  const test::RunResult text = test::runSsltool("log info " + log);
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("244 messages") != std::string::npos);
  CHECK(text.out.find("60.0 Hz") != std::string::npos);
  CHECK(text.out.find("NORMAL_START 1") != std::string::npos);
}

TEST_CASE("log info exits 1 on damage after a valid start and 2 on a file that is not a log") {
  const test::TempDir tmp("log_info_damage");
  const std::string& dir = tmp.string();
  const std::string log = writeSampleLog(dir);
  const auto size = std::filesystem::file_size(log);
  std::filesystem::copy_file(log, dir + "/cut.log");
  std::filesystem::resize_file(dir + "/cut.log", size - 10);
  const test::RunResult damaged = test::runSsltool("log info --json " + dir + "/cut.log");
  CHECK(damaged.exit_code == 1);
  const json j = json::parse(damaged.out);
  CHECK(j["messages"] == 243);
  REQUIRE(j["damage"].is_object());
  CHECK(j["damage"]["offset"].get<std::uint64_t>() > 16);
  CHECK(damaged.err.find("byte ") != std::string::npos);
  CHECK(std::count(damaged.err.begin(), damaged.err.end(), '\n') == 1);

  std::ofstream(dir + "/not.log") << "definitely not a log file";
  const test::RunResult wrong = test::runSsltool("log info " + dir + "/not.log");
  CHECK(wrong.exit_code == 2);
  CHECK(wrong.out.empty());
  CHECK(wrong.err.find("not an SSL log file") != std::string::npos);
  CHECK(test::runSsltool("log info " + dir + "/missing.log").exit_code == 2);
}

TEST_CASE("log info counts a payload that is not the type it claims as skipped") {
  const test::TempDir tmp("log_info_skipped");
  const std::string& dir = tmp.string();
  {
    LogWriter writer(dir + "/mixed.log");
    writer.write({kT0_ns, static_cast<std::int32_t>(LogMessageType::kVision2014), std::string("\x0a\x03") + "abc", 0});
    writer.write({kT0_ns + 1, static_cast<std::int32_t>(LogMessageType::kReferee), "not a referee", 0});
    writer.write({kT0_ns + 2, 99, "a type the format does not define", 0});
    writer.close();
  }
  const test::RunResult r = test::runSsltool("log info --json " + dir + "/mixed.log");
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  CHECK(j["messages"] == 3);
  CHECK(j["skipped_by_type"]["vision_2014"] == 1);
  CHECK(j["skipped_by_type"]["referee"] == 1);
  CHECK(j["messages_by_type"]["type_99"] == 1);
  CHECK(r.err.empty());  // no protobuf chatter on stderr
}

// A log whose receive time goes back (a recorder's clock set back): 0 → 3 s, back to 1 s → 2 s.
// Last − first would be 2 s; the log spans 0 to 3 s, with one jump back. A log going back only,
// 5 → 2 s, spans 3 s, not −3 s.
TEST_CASE("log info never prints a negative duration and counts where receive time goes back") {
  const test::TempDir tmp("log_info_backward");
  const std::string& dir = tmp.string();
  auto write = [&](const std::string& name, std::initializer_list<std::int64_t> seconds) {
    LogWriter writer(dir + "/" + name);
    for (std::int64_t t : seconds) writer.write({kT0_ns + t * 1'000'000'000, static_cast<std::int32_t>(LogMessageType::kBlank), "", 0});
    writer.close();
    return dir + "/" + name;
  };
  const std::string back = write("back.log", {0, 1, 3, 1, 2});
  const test::RunResult r = test::runSsltool("log info --json " + back);
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  CHECK(j["duration_s"] == 3.0);
  CHECK(j["backward_jumps"] == 1);
  const test::RunResult text = test::runSsltool("log info " + back);
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("5 messages over 3.000 s") != std::string::npos);
  CHECK(text.out.find("goes back 1 time ") != std::string::npos);

  const test::RunResult only_back = test::runSsltool("log info " + write("only_back.log", {5, 2}));
  REQUIRE(only_back.exit_code == 0);
  CHECK(only_back.out.find("2 messages over 3.000 s") != std::string::npos);  // "over -3.000 s" before
  CHECK(only_back.out.find("over -") == std::string::npos);
}

TEST_CASE("log cut keeps the messages of the range and refuses a bad one without writing") {
  const test::TempDir tmp("log_cut");
  const std::string& dir = tmp.string();
  const std::string log = writeSampleLog(dir);
  const test::RunResult r = test::runSsltool("log cut " + log + " " + dir + "/part.log.gz --from 0.5 --to 1.0");
  REQUIRE(r.exit_code == 0);
  // Expected: every message whose receive time is within [0.5, 1.0] s of the first.
  std::uint64_t expected = 0;
  {
    LogReader reader(log);
    LogMessage m;
    while (reader.next(m)) {
      const double s = static_cast<double>(m.timestamp_ns - kT0_ns) * 1e-9;
      if (s >= 0.5 && s <= 1.0) ++expected;
    }
  }
  CHECK(expected > 50);
  CHECK(countMessages(dir + "/part.log.gz") == expected);
  LogReader part(dir + "/part.log.gz");
  CHECK(part.compressed());

  const test::RunResult bad = test::runSsltool("log cut " + log + " " + dir + "/bad.log --from 2 --to 1");
  CHECK(bad.exit_code == 2);
  CHECK_FALSE(std::filesystem::exists(dir + "/bad.log"));
}

TEST_CASE("log index writes the trailing index that info then reports") {
  const test::TempDir tmp("log_index");
  const std::string& dir = tmp.string();
  const std::string log = writeSampleLog(dir);
  REQUIRE(test::runSsltool("log index " + log + " --output " + dir + "/indexed.log").exit_code == 0);
  LogReader reader(dir + "/indexed.log");
  REQUIRE(reader.index());
  CHECK(reader.index()->size() == 244);
  const json j = json::parse(test::runSsltool("log info --json " + dir + "/indexed.log").out);
  CHECK(j["indexed"] == true);
  CHECK(j["messages"] == 244);
}

TEST_CASE("log record writes every packet it received until SIGINT") {
  const test::TempDir tmp("log_record");
  const std::string& dir = tmp.string();
  const std::string log = dir + "/recorded.log";
  // Random high ports on loopback, so parallel test runs do not hear each other.
  const auto port = static_cast<std::uint16_t>(40000 + (::getpid() % 10000));
  const std::string vision = "224.5.23.2:" + std::to_string(port) + "@lo";
  const std::string referee = "224.5.23.1:" + std::to_string(port + 1) + "@lo";
  const std::string out_path = dir + "/stdout.txt";
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const int fd = ::creat(out_path.c_str(), 0644);
    ::dup2(fd, STDOUT_FILENO);
    ::execl(SSLTOOL_BINARY, SSLTOOL_BINARY, "log", "record", log.c_str(), "--vision", vision.c_str(), "--referee",
            referee.c_str(), "--no-tracker", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  UdpSender to_vision(parseEndpoint(vision));
  UdpSender to_referee(parseEndpoint(referee));
  // Until the recorder has joined, packets fall on the floor: send numbered packets for a while.
  int sent = 0;
  for (; sent < 300; ++sent) {
    to_vision.send("vision " + std::to_string(sent));
    if (sent % 10 == 0) to_referee.send("referee " + std::to_string(sent));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(child, SIGINT);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);

  LogReader reader(log);
  LogMessage m;
  int vision_count = 0, referee_count = 0, last_vision = -1;
  std::int64_t last_ns = 0;
  while (reader.next(m)) {
    CHECK(m.timestamp_ns >= last_ns);
    last_ns = m.timestamp_ns;
    if (m.type == static_cast<std::int32_t>(LogMessageType::kVision2014)) {
      REQUIRE(m.payload.rfind("vision ", 0) == 0);
      const int n = std::stoi(m.payload.substr(7));
      if (last_vision >= 0) CHECK(n == last_vision + 1);  // consecutive once joined: none lost
      last_vision = n;
      ++vision_count;
    } else {
      CHECK(m.type == static_cast<std::int32_t>(LogMessageType::kReferee));
      ++referee_count;
    }
  }
  CHECK(vision_count > 150);   // joined within the first 0.75 s of 1.5 s
  CHECK(last_vision == sent - 1);  // nothing received at the end was lost
  CHECK(referee_count > 10);
  std::ifstream report(out_path);
  const std::string line((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  const std::string total = std::to_string(vision_count + referee_count);
  CHECK(line.find(total + " packets received, " + total + " written") != std::string::npos);
}

TEST_CASE("log record binds before it touches the file: a bad interface leaves an existing log as it was") {
  const test::TempDir tmp("log_record_bind_first");
  const std::string log = writeSampleLog(tmp.string());
  auto bytes = [&] {
    std::ifstream in(log, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string before = bytes();
  REQUIRE_FALSE(before.empty());
  const test::RunResult r = test::runSsltool("log record " + log + " --interface nosuchif");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no such interface"));
  CHECK(bytes() == before);
}

}  // namespace
}  // namespace ssl
