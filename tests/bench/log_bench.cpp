// Benchmark of SSL log reading and writing (logfile/ssl_log.hpp): a synthetic log of four cameras at
// 60, 65, 70 and 75 Hz (vision-sized SSL_WrapperPacket payloads, hand-encoded in the protobuf wire
// format: frame fields, a ball and 5-12 robots a camera, about 290-520 bytes), 10 minutes long,
// written plain and gzip to a temporary folder (removed at exit), on one thread.
// BM_LogWrite, BM_LogRead, BM_LogReadDecode ("read + decode": every payload through
// decodeVisionPacket to the tracker's CameraFrame in SI units, as `log export` and `possession --log`
// do) and BM_LogIndex (writeIndexedLog of the plain file): each iteration is the whole log. Counters:
// log_messages, messages/s and MB/s (uncompressed bytes, 10^6); the write benchmarks also give the
// file's size (file_MB). Time is wall clock, the CPU column this thread's CPU time. BM_LogSeek: one
// iteration is a seekToTime to a random time and a next(), with the index and without (a scan).
// The files are freshly written, so reading runs from the page cache: it measures the reader, not the disk.
// Usage: build/bench/log_bench [Google Benchmark flags]   (5 repetitions unless told)
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bench_main.hpp"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/protocol/league_packets.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {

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

constexpr std::int64_t kT0_ns = 1'700'000'000'000'000'000;

/// The synthetic log of `minutes`, in memory and as plain, gzip and indexed files.
struct LogFiles {
  std::vector<LogMessage> messages;
  std::uint64_t bytes = 0;  ///< the log uncompressed: file header, message headers, payloads
  double duration_s = 0;
  test::TempDir dir{"log_bench"};
  std::string plain = dir.string() + "/bench.log";
  std::string gz = dir.string() + "/bench.log.gz";
  std::string indexed = dir.string() + "/bench.indexed.log";
};

void writeLog(const std::string& path, const std::vector<LogMessage>& messages) {
  LogWriter w(path);
  for (const LogMessage& m : messages) w.write(m);
  w.close();
}

std::unique_ptr<LogFiles> makeLog(double minutes) {
  auto log = std::make_unique<LogFiles>();
  // The frames in time order: each camera at its rate, with a little jitter.
  std::mt19937 rng(2024);
  const double rates[4] = {60.0, 65.0, 70.0, 75.0};
  log->duration_s = minutes * 60.0;
  std::vector<std::pair<std::int64_t, std::uint32_t>> events;  // (timestamp, camera)
  std::uniform_real_distribution<double> jitter(-0.0005, 0.0005);
  for (std::uint32_t cam = 0; cam < 4; ++cam) {
    for (double t = 0.001 * cam; t < log->duration_s; t += 1.0 / rates[cam]) {
      events.emplace_back(kT0_ns + static_cast<std::int64_t>((t + jitter(rng) + 0.001) * 1e9), cam);
    }
  }
  std::sort(events.begin(), events.end());
  std::vector<Robot> yellow(11), blue(11);
  std::uniform_real_distribution<float> field_x(-6000.0f, 6000.0f), field_y(-4500.0f, 4500.0f);
  for (Robot& r : yellow) r = {field_x(rng), field_y(rng), 0.0f};
  for (Robot& r : blue) r = {field_x(rng), field_y(rng), 1.0f};
  std::uniform_int_distribution<int> seen(5, 12);
  log->messages.resize(events.size());
  std::uint32_t frames[4] = {0, 0, 0, 0};
  log->bytes = 16;
  for (std::size_t i = 0; i < events.size(); ++i) {
    for (Robot& r : yellow) r.x += 0.5f, r.phi += 0.01f;
    for (Robot& r : blue) r.y -= 0.5f, r.phi -= 0.01f;
    const int robots = seen(rng);
    const int per_team = robots / 2 + (robots % 2);
    LogMessage& m = log->messages[i];
    m.timestamp_ns = events[i].first;
    m.type = static_cast<std::int32_t>(LogMessageType::kVision2014);
    const std::uint32_t cam = events[i].second;
    m.payload = visionFrame(rng, frames[cam]++, cam, static_cast<double>(m.timestamp_ns) * 1e-9, yellow, blue, per_team);
    log->bytes += 16 + m.payload.size();
  }
  writeLog(log->plain, log->messages);
  writeLog(log->gz, log->messages);
  writeIndexedLog(log->plain, log->indexed);
  return log;
}

/// The log of `minutes` minutes, made on first use; its folder goes when the process exits.
const LogFiles& logOf(double minutes) {
  static std::map<double, std::unique_ptr<LogFiles>> logs;
  std::unique_ptr<LogFiles>& log = logs[minutes];
  if (!log) log = makeLog(minutes);
  return *log;
}

void countMessages(benchmark::State& state, const LogFiles& log) {
  const auto n = static_cast<double>(log.messages.size());
  state.counters["log_messages"] = n;
  state.counters["messages"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["MB"] = benchmark::Counter(static_cast<double>(log.bytes) * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

double minutesOf(const benchmark::State& state) { return static_cast<double>(state.range(0)); }

/// Args: minutes. Writes to a file of its own, beside the log's.
void BM_LogWrite(benchmark::State& state, bool gzip) {
  const LogFiles& log = logOf(minutesOf(state));
  const std::string path = log.dir.string() + (gzip ? "/write.log.gz" : "/write.log");
  for (auto _ : state) writeLog(path, log.messages);
  countMessages(state, log);
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) * 1e-6;
}

enum class File { kPlain, kGzip, kIndexed };

const std::string& pathOf(const LogFiles& log, File file) {
  return file == File::kPlain ? log.plain : file == File::kGzip ? log.gz : log.indexed;
}

void timeReading(benchmark::State& state, File file, Run (*read)(const std::string&)) {
  const LogFiles& log = logOf(minutesOf(state));
  for (auto _ : state) {
    const Run run = read(pathOf(log, file));
    benchmark::DoNotOptimize(run.check);
    if (run.messages != log.messages.size() || run.bytes != log.bytes) {
      state.SkipWithError("the log read back is not the one written");
      break;
    }
  }
  countMessages(state, log);
}

/// Args: minutes.
void BM_LogRead(benchmark::State& state, File file) { timeReading(state, file, readAll); }

/// Args: minutes.
void BM_LogReadDecode(benchmark::State& state, File file) { timeReading(state, file, readAndDecodeAll); }

/// Args: minutes.
void BM_LogIndex(benchmark::State& state) {
  const LogFiles& log = logOf(minutesOf(state));
  const std::string path = log.dir.string() + "/index.indexed.log";
  for (auto _ : state) writeIndexedLog(log.plain, path);
  countMessages(state, log);
}

/// Args: minutes. Each iteration seeks to a random time of the log and reads the message there.
void BM_LogSeek(benchmark::State& state, File file) {
  const LogFiles& log = logOf(minutesOf(state));
  LogReader reader(pathOf(log, file));
  LogMessage m;
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::int64_t> when(kT0_ns, kT0_ns + static_cast<std::int64_t>(log.duration_s * 1e9));
  for (auto _ : state) {
    const std::int64_t target = when(rng);
    reader.seekToTime(target);
    if (!reader.next(m) || m.timestamp_ns < target) {
      state.SkipWithError("a seek landed wrong");
      break;
    }
  }
}

void tenMinutes(benchmark::internal::Benchmark* b) {
  b->Arg(10)->ArgName("minutes");
  bench::withWorst(b);
  b->UseRealTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK_CAPTURE(BM_LogWrite, plain, false)->Apply(tenMinutes);
BENCHMARK_CAPTURE(BM_LogWrite, gzip, true)->Apply(tenMinutes);
BENCHMARK_CAPTURE(BM_LogRead, plain, File::kPlain)->Apply(tenMinutes);
BENCHMARK_CAPTURE(BM_LogRead, gzip, File::kGzip)->Apply(tenMinutes);
BENCHMARK_CAPTURE(BM_LogReadDecode, plain, File::kPlain)->Apply(tenMinutes);
BENCHMARK(BM_LogIndex)->Apply(tenMinutes);
BENCHMARK_CAPTURE(BM_LogSeek, indexed, File::kIndexed)->Apply(tenMinutes)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LogSeek, plain_scan, File::kPlain)->Apply(tenMinutes)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LogSeek, gzip_scan, File::kGzip)->Apply(tenMinutes)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ssl

int main(int argc, char** argv) { return ssl::bench::run(argc, argv, 5); }
