// Benchmark of SSL log reading and writing (logfile/ssl_log.hpp): a synthetic log of four cameras at
// 60, 65, 70 and 75 Hz (vision-sized SSL_WrapperPacket payloads, hand-encoded in the protobuf wire
// format: frame fields, a ball and 5-12 robots a camera, about 290-520 bytes), written plain and gzip to
// a temporary directory, then read back `repetitions` times each on one thread. Prints seconds
// (mean, stddev, worst), messages/s and MB/s (uncompressed bytes, 10^6), the time to index the
// plain file and the time of a seekToTime with the index and without (scan). The files are freshly
// written, so reading runs from the page cache: it measures the reader, not the disk.
// Usage: build/bench/log_bench [repetitions=5] [minutes=10]
#include <unistd.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "bench_stats.hpp"
#include "ssltool/protocol/league_packets.hpp"
#include "ssltool/logfile/ssl_log.hpp"

namespace {

using namespace ssl;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// CPU seconds of this thread: on a loaded machine, closer to what the code costs than wall time.
double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Wall and CPU seconds of the repetitions of one thing.
struct Times {
  std::vector<double> wall, cpu;
  template <class F>
  void time(F&& f) {
    const auto t = Clock::now();
    const double c = cpuNow();
    f();
    cpu.push_back(cpuNow() - c);
    wall.push_back(since(t));
  }
};

// A minimal protobuf wire-format encoder: enough for a detection frame.
struct Pb {
  std::string s;
  void varint(std::uint64_t v) {
    while (v >= 0x80) {
      s += static_cast<char>((v & 0x7f) | 0x80);
      v >>= 7;
    }
    s += static_cast<char>(v);
  }
  void tag(int field, int wire) { varint(static_cast<std::uint64_t>(field) << 3 | static_cast<std::uint64_t>(wire)); }
  void u32(int field, std::uint32_t v) {
    tag(field, 0);
    varint(v);
  }
  void f32(int field, float v) {
    tag(field, 5);
    char b[4];
    std::memcpy(b, &v, 4);
    s.append(b, 4);
  }
  void f64(int field, double v) {
    tag(field, 1);
    char b[8];
    std::memcpy(b, &v, 8);
    s.append(b, 8);
  }
  void sub(int field, const Pb& m) {
    tag(field, 2);
    varint(m.s.size());
    s += m.s;
  }
};

struct Robot {
  float x, y, phi;
};

/// One camera frame: SSL_WrapperPacket{detection: SSL_DetectionFrame{...}}.
std::string visionFrame(std::mt19937& rng, std::uint32_t frame, std::uint32_t camera, double t,
                        const std::vector<Robot>& yellow, const std::vector<Robot>& blue, int seen_per_team) {
  std::uniform_real_distribution<float> noise(-2.0f, 2.0f);
  Pb det;
  det.u32(1, frame);
  det.f64(2, t - 0.004);
  det.f64(3, t);
  det.u32(4, camera);
  Pb ball;
  ball.f32(1, 0.93f);
  ball.u32(2, 80 + frame % 20);
  ball.f32(3, 1234.5f + noise(rng));
  ball.f32(4, -567.8f + noise(rng));
  ball.f32(6, 300.0f + noise(rng));
  ball.f32(7, 200.0f + noise(rng));
  det.sub(5, ball);
  const auto robots = [&](int field, const std::vector<Robot>& team) {
    for (int i = 0; i < seen_per_team; ++i) {
      const Robot& r = team[static_cast<std::size_t>(i)];
      Pb m;
      m.f32(1, 0.9f + 0.01f * noise(rng));
      m.u32(2, static_cast<std::uint32_t>(i));
      m.f32(3, r.x + noise(rng));
      m.f32(4, r.y + noise(rng));
      m.f32(5, r.phi + 0.001f * noise(rng));
      m.f32(6, 0.1f * r.x + 400.0f);
      m.f32(7, 0.1f * r.y + 300.0f);
      m.f32(8, 150.0f);
      det.sub(field, m);
    }
  };
  robots(6, yellow);
  robots(7, blue);
  Pb wrapper;
  wrapper.sub(1, det);
  return std::move(wrapper.s);
}

struct Run {
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;  // uncompressed: headers and payloads
  std::uint64_t check = 0;
};

Run readAll(const std::string& path) {
  Run r;
  r.bytes = 16;  // the file header
  LogReader reader(path);
  LogMessage m;
  while (reader.next(m)) {
    ++r.messages;
    r.bytes += 16 + m.payload.size();
    r.check += static_cast<unsigned char>(m.payload.empty() ? 0 : m.payload[m.payload.size() / 2]);
  }
  return r;
}

// Reading and decoding: each payload through decodeVisionPacket, to the tracker's CameraFrame in
// SI units (protobuf parse + conversion), as `log export` and `possession --log` do.
Run readAndDecodeAll(const std::string& path) {
  Run r;
  r.bytes = 16;
  LogReader reader(path);
  LogMessage m;
  while (reader.next(m)) {
    ++r.messages;
    r.bytes += 16 + m.payload.size();
    const std::optional<VisionPacket> packet = decodeVisionPacket(m.payload);
    if (packet && packet->detection) r.check += packet->detection->robots.size() + packet->detection->balls.size();
  }
  return r;
}

void row(const char* what, const Times& t, std::uint64_t messages, std::uint64_t bytes) {
  const bench::Stats st = bench::summarize(t.wall, bench::Worst::kLargest);
  const bench::Stats cpu = bench::summarize(t.cpu, bench::Worst::kLargest);
  std::printf("%-24s %9.4f %9.4f %9.4f %13.0f %9.1f %9.4f %13.0f %9.1f\n", what, st.mean, st.stddev, st.worst,
              static_cast<double>(messages) / st.mean, static_cast<double>(bytes) / st.mean * 1e-6, cpu.mean,
              static_cast<double>(messages) / cpu.mean, static_cast<double>(bytes) / cpu.mean * 1e-6);
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const double minutes = argc > 2 ? std::atof(argv[2]) : 10.0;
  const fs::path dir = fs::temp_directory_path() / ("ssl_log_bench_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  struct RemoveDir {
    fs::path dir;
    ~RemoveDir() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  } remove_dir{dir};
  const std::string plain = (dir / "bench.log").string();
  const std::string gz = (dir / "bench.log.gz").string();
  const std::string indexed = (dir / "bench.indexed.log").string();

  // The frames in time order: each camera at its rate, with a little jitter.
  std::mt19937 rng(2024);
  const double rates[4] = {60.0, 65.0, 70.0, 75.0};
  const double duration_s = minutes * 60.0;
  const std::int64_t t0_ns = 1'700'000'000'000'000'000;
  std::vector<std::pair<std::int64_t, std::uint32_t>> events;  // (timestamp, camera)
  std::uniform_real_distribution<double> jitter(-0.0005, 0.0005);
  for (std::uint32_t cam = 0; cam < 4; ++cam) {
    for (double t = 0.001 * cam; t < duration_s; t += 1.0 / rates[cam]) {
      events.emplace_back(t0_ns + static_cast<std::int64_t>((t + jitter(rng) + 0.001) * 1e9), cam);
    }
  }
  std::sort(events.begin(), events.end());
  std::vector<Robot> yellow(11), blue(11);
  std::uniform_real_distribution<float> field_x(-6000.0f, 6000.0f), field_y(-4500.0f, 4500.0f);
  for (Robot& r : yellow) r = {field_x(rng), field_y(rng), 0.0f};
  for (Robot& r : blue) r = {field_x(rng), field_y(rng), 1.0f};
  std::uniform_int_distribution<int> seen(5, 12);
  std::vector<LogMessage> messages(events.size());
  std::uint32_t frames[4] = {0, 0, 0, 0};
  std::uint64_t payload_bytes = 0;
  std::size_t smallest = SIZE_MAX, largest = 0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    for (Robot& r : yellow) r.x += 0.5f, r.phi += 0.01f;
    for (Robot& r : blue) r.y -= 0.5f, r.phi -= 0.01f;
    const int robots = seen(rng);
    const int per_team = robots / 2 + (robots % 2);
    LogMessage& m = messages[i];
    m.timestamp_ns = events[i].first;
    m.type = static_cast<std::int32_t>(LogMessageType::kVision2014);
    const std::uint32_t cam = events[i].second;
    m.payload = visionFrame(rng, frames[cam]++, cam, static_cast<double>(m.timestamp_ns) * 1e-9, yellow, blue, per_team);
    payload_bytes += m.payload.size();
    smallest = std::min(smallest, m.payload.size());
    largest = std::max(largest, m.payload.size());
  }
  const std::uint64_t n = messages.size();
  const std::uint64_t log_bytes = 16 + 16 * n + payload_bytes;

  Times write_plain, write_gz;
  for (int r = 0; r < std::min(reps, 3); ++r) {
    for (const auto& [path, times] : {std::pair{plain, &write_plain}, std::pair{gz, &write_gz}}) {
      times->time([&, p = path] {
        LogWriter w(p);
        for (const LogMessage& m : messages) w.write(m);
        w.close();
      });
    }
  }
  std::printf("log benchmark: %.1f min, 4 cameras at 60/65/70/75 Hz: %llu vision messages, payload %zu-%zu bytes "
              "(mean %.0f); plain %.1f MB, gzip %.1f MB (%.2fx); %d repetitions, one thread\n",
              minutes, static_cast<unsigned long long>(n), smallest, largest,
              static_cast<double>(payload_bytes) / static_cast<double>(n), static_cast<double>(log_bytes) * 1e-6,
              static_cast<double>(fs::file_size(gz)) * 1e-6,
              static_cast<double>(log_bytes) / static_cast<double>(fs::file_size(gz)), reps);
  messages.clear();
  messages.shrink_to_fit();
  std::printf("%-24s %9s %9s %9s %13s %9s %9s %13s %9s\n", "", "wall [s]", "stddev", "worst", "messages/s", "MB/s",
              "cpu [s]", "msg/cpu-s", "MB/cpu-s");
  row("write plain", write_plain, n, log_bytes);
  row("write gzip", write_gz, n, log_bytes);

  std::uint64_t check = 0;
  using Reader = Run (*)(const std::string&);
  for (const auto& [name, path, read] : {std::tuple<const char*, std::string, Reader>{"read plain", plain, readAll},
                                         std::tuple<const char*, std::string, Reader>{"read gzip", gz, readAll},
                                         std::tuple<const char*, std::string, Reader>{"read + decode plain", plain,
                                                                                      readAndDecodeAll}}) {
    Times times;
    for (int r = 0; r < reps; ++r) {
      Run run;
      times.time([&, p = path, f = read] { run = f(p); });
      if (run.messages != n || run.bytes != log_bytes) {
        std::fprintf(stderr, "%s: read %llu messages, expected %llu\n", path.c_str(),
                     static_cast<unsigned long long>(run.messages), static_cast<unsigned long long>(n));
        return 1;
      }
      check += run.check;
    }
    row(name, times, n, log_bytes);
  }

  {
    Times times;
    for (int r = 0; r < std::min(reps, 3); ++r) times.time([&] { writeIndexedLog(plain, indexed); });
    row("index (writeIndexedLog)", times, n, log_bytes);
  }

  // Seeks to random times: bisection over the index, and scans (plain unindexed, gzip).
  std::uniform_int_distribution<std::int64_t> when(t0_ns, t0_ns + static_cast<std::int64_t>(duration_s * 1e9));
  std::printf("%-24s %12s %12s %8s\n", "seekToTime + next()", "wall [us]", "cpu [us]", "seeks");
  for (const auto& [name, path, seeks] : {std::tuple{"indexed", indexed, 2000}, std::tuple{"plain (scan)", plain, 20},
                                          std::tuple{"gzip (scan)", gz, 5}}) {
    LogReader reader(path);
    LogMessage m;
    const auto t = Clock::now();
    const double c = cpuNow();
    for (int i = 0; i < seeks; ++i) {
      const std::int64_t target = when(rng);
      reader.seekToTime(target);
      if (!reader.next(m) || m.timestamp_ns < target) {
        std::fprintf(stderr, "%s: seek to %lld landed wrong\n", path.c_str(), static_cast<long long>(target));
        return 1;
      }
    }
    const double cpu = cpuNow() - c;
    std::printf("%-24s %12.1f %12.1f %8d\n", name, since(t) / seeks * 1e6, cpu / seeks * 1e6, seeks);
  }
  std::printf("(checksum %llu)\n", static_cast<unsigned long long>(check));
  return 0;
}
