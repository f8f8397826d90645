// SSL log files: the byte layout, round trips (plain and gzip), damage at every byte, the index and
// seeking (logfile/ssl_log.hpp).
#include "ssltool/logfile/ssl_log.hpp"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {
namespace fs = std::filesystem;

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeBytes(const std::string& path, const std::string& bytes) {
  // A new file each time: ext4 flushes a file truncated and rewritten on close, which made the
  // every-byte tests wait on the disk.
  std::error_code ignored;
  fs::remove(path, ignored);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(out.good());
}

std::string be32(std::uint32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[static_cast<std::size_t>(i)] = static_cast<char>((v >> (24 - 8 * i)) & 0xff);
  return s;
}
std::string be64(std::uint64_t v) { return be32(static_cast<std::uint32_t>(v >> 32)) + be32(static_cast<std::uint32_t>(v)); }

std::string fileHeader(std::uint32_t version = 1) { return "SSL_LOG_FILE" + be32(version); }

/// One message's bytes, built by hand (big-endian, as the format says).
std::string messageBytes(std::int64_t t, std::int32_t type, const std::string& payload) {
  return be64(static_cast<std::uint64_t>(t)) + be32(static_cast<std::uint32_t>(type)) +
         be32(static_cast<std::uint32_t>(payload.size())) + payload;
}

/// gzip (not zlib) compression of `bytes`.
std::string gzipBytes(const std::string& bytes) {
  z_stream zs{};
  REQUIRE(deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) == Z_OK);
  std::string out(deflateBound(&zs, static_cast<uLong>(bytes.size())) + 64, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  zs.avail_in = static_cast<uInt>(bytes.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  REQUIRE(deflate(&zs, Z_FINISH) == Z_STREAM_END);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

LogMessage msg(std::int64_t t, std::int32_t type, std::string payload) {
  LogMessage m;
  m.timestamp_ns = t;
  m.type = type;
  m.payload = std::move(payload);
  return m;
}

std::string randomBytes(std::mt19937& rng, std::size_t n) {
  std::string s(n, '\0');
  std::uniform_int_distribution<int> byte(0, 255);
  for (char& c : s) c = static_cast<char>(byte(rng));
  return s;
}

/// A small, varied set of messages: empty, binary with NULs, every defined type and an undefined one.
std::vector<LogMessage> sampleMessages() {
  std::mt19937 rng(7);
  std::vector<LogMessage> ms;
  ms.push_back(msg(1'600'000'000'000'000'000, 4, randomBytes(rng, 300)));
  ms.push_back(msg(1'600'000'000'010'000'000, 3, ""));
  ms.push_back(msg(1'600'000'000'020'000'000, 5, std::string("\0\0\xff\x01", 4)));
  ms.push_back(msg(-5, 0, "blank"));
  ms.push_back(msg(1'600'000'000'030'000'000, 42, randomBytes(rng, 1000)));
  ms.push_back(msg(1'600'000'000'040'000'000, 2, randomBytes(rng, 17)));
  return ms;
}

/// Expected offsets of `ms` in a file: 16, then each message's 16 + payload bytes after the last.
std::vector<std::uint64_t> expectedOffsets(const std::vector<LogMessage>& ms) {
  std::vector<std::uint64_t> offsets;
  std::uint64_t o = 16;
  for (const LogMessage& m : ms) {
    offsets.push_back(o);
    o += 16 + m.payload.size();
  }
  return offsets;
}

void writeLog(const std::string& path, const std::vector<LogMessage>& ms) {
  LogWriter w(path);
  for (const LogMessage& m : ms) w.write(m);
  w.close();
  CHECK(w.messagesWritten() == ms.size());
}

struct ReadResult {
  std::vector<LogMessage> messages;
  std::optional<LogDamageError> damage;
};

/// Every message up to the end or the damage; checks that next() then stays ended (or damaged).
ReadResult readAll(LogReader& reader) {
  ReadResult r;
  LogMessage m;
  try {
    while (reader.next(m)) r.messages.push_back(m);
  } catch (const LogDamageError& e) {
    r.damage = e;
  }
  for (int again = 0; again < 3; ++again) {
    if (r.damage) {
      try {
        reader.next(m);
        FAIL("next() after damage returned instead of throwing");
      } catch (const LogDamageError& e) {
        CHECK(e.offset() == r.damage->offset());
        CHECK(std::string(e.what()) == r.damage->what());
      }
    } else {
      CHECK_FALSE(reader.next(m));
    }
  }
  return r;
}

ReadResult readAll(const std::string& path) {
  LogReader reader(path);
  return readAll(reader);
}

void checkSame(const std::vector<LogMessage>& got, const std::vector<LogMessage>& want, bool offsets = true) {
  REQUIRE(got.size() == want.size());
  const std::vector<std::uint64_t> off = expectedOffsets(want);
  for (std::size_t i = 0; i < got.size(); ++i) {
    CHECK(got[i].timestamp_ns == want[i].timestamp_ns);
    CHECK(got[i].type == want[i].type);
    CHECK(got[i].payload == want[i].payload);
    if (offsets) CHECK(got[i].offset == off[i]);
  }
}

std::string inputErrorOf(const std::string& path) {
  try {
    LogReader reader(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("log message type names follow the format") {
  CHECK(logMessageTypeName(0) == "blank");
  CHECK(logMessageTypeName(1) == "unknown");
  CHECK(logMessageTypeName(2) == "vision_2010");
  CHECK(logMessageTypeName(3) == "referee");
  CHECK(logMessageTypeName(4) == "vision_2014");
  CHECK(logMessageTypeName(5) == "tracker");
  CHECK(logMessageTypeName(6) == "index");
  CHECK(logMessageTypeName(7) == "type_7");
  CHECK(logMessageTypeName(-3) == "type_-3");
}

TEST_CASE("the byte layout is big-endian as the format says: hand-built bytes read and writer output match") {
  const test::TempDir tmp("log_layout");
  const std::string& dir = tmp.string();
  const std::string bytes = fileHeader() + messageBytes(0x0102030405060708, 4, "abc") +
                            messageBytes(-1, 3, std::string("\0x", 2)) + messageBytes(7, 0x01020304, "");
  REQUIRE(bytes.substr(16, 16) == std::string("\x01\x02\x03\x04\x05\x06\x07\x08\x00\x00\x00\x04\x00\x00\x00\x03", 16));
  writeBytes(dir + "/hand.log", bytes);
  const ReadResult r = readAll(dir + "/hand.log");
  REQUIRE_FALSE(r.damage);
  REQUIRE(r.messages.size() == 3);
  CHECK(r.messages[0].timestamp_ns == 0x0102030405060708);
  CHECK(r.messages[0].type == 4);
  CHECK(r.messages[0].payload == "abc");
  CHECK(r.messages[0].offset == 16);
  CHECK(r.messages[1].timestamp_ns == -1);
  CHECK(r.messages[1].payload == std::string("\0x", 2));
  CHECK(r.messages[1].offset == 16 + 16 + 3);
  CHECK(r.messages[2].type == 0x01020304);
  CHECK(r.messages[2].payload.empty());
  CHECK(r.messages[2].offset == 16 + 19 + 18);

  // The writer produces the same bytes.
  LogWriter w(dir + "/written.log");
  for (const LogMessage& m : r.messages) w.write(m);
  CHECK(w.bytesWritten() == bytes.size());
  w.close();
  CHECK(readBytes(dir + "/written.log") == bytes);
}

TEST_CASE("a plain log round-trips timestamps types payloads and offsets") {
  const test::TempDir tmp("log_plain");
  const std::string& dir = tmp.string();
  std::vector<LogMessage> ms = sampleMessages();
  std::mt19937 rng(3);
  ms.push_back(msg(1'600'000'000'050'000'000, 4, randomBytes(rng, 3 * 1024 * 1024 + 5)));  // > the 1 MiB buffer
  ms.push_back(msg(1'600'000'000'060'000'000, 4, "after the big one"));
  writeLog(dir + "/a.log", ms);
  std::uint64_t total = 16;
  for (const LogMessage& m : ms) total += 16 + m.payload.size();
  CHECK(fs::file_size(dir + "/a.log") == total);
  LogReader reader(dir + "/a.log");
  CHECK_FALSE(reader.compressed());
  CHECK_FALSE(reader.index().has_value());
  CHECK(reader.position() == 16);
  CHECK(reader.path() == dir + "/a.log");
  const ReadResult r = readAll(reader);
  CHECK_FALSE(r.damage);
  checkSame(r.messages, ms);
}

TEST_CASE("a gzip log round-trips and is detected by its magic bytes not its name") {
  const test::TempDir tmp("log_gzip");
  const std::string& dir = tmp.string();
  std::vector<LogMessage> ms = sampleMessages();
  std::mt19937 rng(4);
  ms.push_back(msg(1'600'000'000'050'000'000, 4, randomBytes(rng, 2 * 1024 * 1024 + 1)));
  ms.push_back(msg(1'600'000'000'060'000'000, 4, std::string(5000, 'z')));
  {
    LogWriter w(dir + "/a.log.gz");
    CHECK(w.compressed());
    for (const LogMessage& m : ms) w.write(m);
    w.close();
  }
  const std::string gz = readBytes(dir + "/a.log.gz");
  REQUIRE(gz.size() > 2);
  CHECK(static_cast<unsigned char>(gz[0]) == 0x1f);
  CHECK(static_cast<unsigned char>(gz[1]) == 0x8b);
  {
    LogReader reader(dir + "/a.log.gz");
    CHECK(reader.compressed());
    CHECK_FALSE(reader.index().has_value());
    const ReadResult r = readAll(reader);
    CHECK_FALSE(r.damage);
    checkSame(r.messages, ms);
  }
  // The same gzip bytes named .log: still gzip.
  fs::copy_file(dir + "/a.log.gz", dir + "/renamed.log");
  {
    LogReader reader(dir + "/renamed.log");
    CHECK(reader.compressed());
    checkSame(readAll(reader).messages, ms);
  }
  // Plain bytes named .gz: plain.
  writeLog(dir + "/plain.log", ms);
  fs::copy_file(dir + "/plain.log", dir + "/plain-named.log.gz");
  {
    LogReader reader(dir + "/plain-named.log.gz");
    CHECK_FALSE(reader.compressed());
    checkSame(readAll(reader).messages, ms);
  }
  // A gzip stream of the plain file's bytes reads the same (independent compressor).
  writeBytes(dir + "/other.gz", gzipBytes(readBytes(dir + "/plain.log")));
  checkSame(readAll(dir + "/other.gz").messages, ms);
}

TEST_CASE("messages larger than the read buffer round-trip and are cut short in pieces") {
  // A small gzip file gets a small buffer (the uncompressed size is guessed from the file's): these
  // messages of 300 kB of zeros are read in pieces.
  const test::TempDir tmp("log_big_gzip");
  const std::string& dir = tmp.string();
  std::vector<LogMessage> ms;
  for (int i = 0; i < 3; ++i) ms.push_back(msg(i, 4, std::string(300'000, static_cast<char>(i))));
  writeLog(dir + "/big.log.gz", ms);
  REQUIRE(fs::file_size(dir + "/big.log.gz") < 10'000);
  ReadResult r = readAll(dir + "/big.log.gz");
  CHECK_FALSE(r.damage);
  checkSame(r.messages, ms);
  // Cut inside the third message: two messages, then the third cut short with what was left counted.
  LogWriter w(dir + "/cut.log.gz");
  for (const LogMessage& m : ms) w.write(m);
  w.flush();  // a sync point: the bytes before it decompress
  const std::string gz = readBytes(dir + "/cut.log.gz");
  w.close();
  writeBytes(dir + "/part.log.gz", gz);  // everything before the close: the stream ends without its trailer
  r = readAll(dir + "/part.log.gz");
  CHECK(r.messages.size() == 3);
  REQUIRE(r.damage);
  CHECK(r.damage->offset() == 16 + 3 * (16 + 300'000));
  // A plain prefix that ends 1000 bytes into the third payload.
  writeLog(dir + "/big.log", ms);
  const std::string plain = readBytes(dir + "/big.log");
  const std::uint64_t third = 16 + 2 * (16 + 300'000);
  writeBytes(dir + "/big-cut.log.gz", gzipBytes(plain.substr(0, third + 16 + 1000)));
  r = readAll(dir + "/big-cut.log.gz");
  CHECK(r.messages.size() == 2);
  REQUIRE(r.damage);
  CHECK(r.damage->offset() == third);
  CHECK_THAT(std::string(r.damage->what()), Catch::EndsWith(": message cut short (size 300000, 1000 bytes left)"));
}

TEST_CASE("a plain log cut at every byte yields the complete messages before the cut then damage at its offset") {
  const test::TempDir tmp("log_cut_plain");
  const std::string& dir = tmp.string();
  const std::vector<LogMessage> ms = {msg(100, 4, "hello"), msg(200, 3, ""), msg(300, 5, std::string(20, 'x')),
                                      msg(400, 4, "z")};
  writeLog(dir + "/full.log", ms);
  const std::string bytes = readBytes(dir + "/full.log");
  const std::vector<std::uint64_t> offsets = expectedOffsets(ms);
  REQUIRE(bytes.size() == offsets.back() + 16 + 1);
  const std::string path = dir + "/cut.log";
  for (std::size_t len = 0; len <= bytes.size(); ++len) {
    INFO("prefix of " << len << " bytes");
    writeBytes(path, bytes.substr(0, len));
    if (len < 16) {
      const std::string err = inputErrorOf(path);
      CHECK_THAT(err, Catch::Contains(path));
      CHECK_THAT(err, Catch::Contains(len == 0 ? "empty" : "cut short"));
      continue;
    }
    const ReadResult r = readAll(path);
    std::size_t complete = 0;
    while (complete < ms.size() && offsets[complete] + 16 + ms[complete].payload.size() <= len) ++complete;
    checkSame(r.messages, std::vector<LogMessage>(ms.begin(), ms.begin() + static_cast<long>(complete)));
    const std::uint64_t boundary = complete < ms.size() ? offsets[complete] : bytes.size();
    if (len == boundary) {
      CHECK_FALSE(r.damage);
      continue;
    }
    REQUIRE(r.damage);
    CHECK(r.damage->offset() == offsets[complete]);
    const std::string what = r.damage->what();
    CHECK_THAT(what, Catch::StartsWith(path + ": byte " + std::to_string(offsets[complete]) + ": "));
    const std::uint64_t left = len - offsets[complete];
    if (left < 16) {
      CHECK_THAT(what, Catch::EndsWith("message header cut short (" + std::to_string(left) + " of 16 bytes)"));
    } else {
      CHECK_THAT(what, Catch::EndsWith("message cut short (size " + std::to_string(ms[complete].payload.size()) + ", " +
                                       std::to_string(left - 16) + " bytes left)"));
    }
  }
}

TEST_CASE("a gzip log cut at every byte yields a prefix of the messages then damage at the next offset") {
  const test::TempDir tmp("log_cut_gzip");
  const std::string& dir = tmp.string();
  std::mt19937 rng(11);
  std::vector<LogMessage> ms;
  for (int i = 0; i < 12; ++i) ms.push_back(msg(1000 * i, 4, randomBytes(rng, static_cast<std::size_t>(40 + 13 * i))));
  writeLog(dir + "/full.log.gz", ms);
  const std::string gz = readBytes(dir + "/full.log.gz");
  const std::vector<std::uint64_t> offsets = expectedOffsets(ms);
  const std::uint64_t end = offsets.back() + 16 + ms.back().payload.size();
  const std::string path = dir + "/cut.log.gz";
  std::size_t with_messages = 0;
  for (std::size_t len = 0; len < gz.size(); ++len) {
    INFO("gzip prefix of " << len << " of " << gz.size() << " bytes");
    writeBytes(path, gz.substr(0, len));
    std::optional<LogReader> reader;
    try {
      reader.emplace(path);
    } catch (const InputError& e) {
      CHECK_THAT(std::string(e.what()), Catch::StartsWith(path + ": "));
      continue;
    }
    CHECK(len >= 2);
    const ReadResult r = readAll(*reader);
    REQUIRE(r.messages.size() <= ms.size());
    checkSame(r.messages, std::vector<LogMessage>(ms.begin(), ms.begin() + static_cast<long>(r.messages.size())));
    REQUIRE(r.damage);  // a gzip stream cut anywhere, even in its trailer, is damage
    CHECK(r.damage->offset() == (r.messages.size() < ms.size() ? offsets[r.messages.size()] : end));
    CHECK_THAT(std::string(r.damage->what()), Catch::StartsWith(path + ": byte "));
    if (!r.messages.empty()) ++with_messages;
  }
  CHECK(with_messages > gz.size() / 2);  // the stream decodes as it comes
  // The last byte cut away (the trailer's length): every message, then damage at the end.
  writeBytes(path, gz.substr(0, gz.size() - 1));
  const ReadResult r = readAll(path);
  CHECK(r.messages.size() == ms.size());
  REQUIRE(r.damage);
  CHECK(r.damage->offset() == end);
  CHECK_THAT(std::string(r.damage->what()), Catch::EndsWith("gzip stream cut short"));
  // And whole: clean.
  writeBytes(path, gz);
  CHECK_FALSE(readAll(path).damage);
}

TEST_CASE("a corrupt gzip stream is damage not a crash") {
  const test::TempDir tmp("log_gzip_corrupt");
  const std::string& dir = tmp.string();
  std::mt19937 rng(5);
  std::vector<LogMessage> ms;
  for (int i = 0; i < 200; ++i) ms.push_back(msg(i, 4, std::string(100, 'a') + randomBytes(rng, 50)));
  writeLog(dir + "/a.log.gz", ms);
  std::string gz = readBytes(dir + "/a.log.gz");
  for (const double at : {0.3, 0.6, 0.9}) {
    INFO("byte flipped at " << at);
    std::string bad = gz;
    bad[static_cast<std::size_t>(at * static_cast<double>(bad.size()))] ^= 0x5a;
    writeBytes(dir + "/bad.log.gz", bad);
    const ReadResult r = readAll(dir + "/bad.log.gz");
    REQUIRE(r.damage);
    CHECK(r.messages.size() < ms.size() + 1);
    CHECK_THAT(std::string(r.damage->what()), Catch::Contains("bad.log.gz: byte "));
  }
}

TEST_CASE("what is not a version 1 log is an input error naming the file") {
  const test::TempDir tmp("log_header");
  const std::string& dir = tmp.string();
  const std::string p = dir + "/x.log";
  writeBytes(p, "");
  CHECK(inputErrorOf(p) == p + ": empty file, not an SSL log file");
  writeBytes(p, "NOT_A_LOGFILE" + be32(1) + messageBytes(1, 4, "a"));
  CHECK_THAT(inputErrorOf(p), Catch::StartsWith(p + ": not an SSL log file (header \"NOT_A_LOGFIL"));
  writeBytes(p, "GIF89a\x01\x02");
  CHECK(inputErrorOf(p) == p + ": not an SSL log file (header \"GIF89a\\x01\\x02\")");
  writeBytes(p, fileHeader(0) + messageBytes(1, 4, "a"));
  CHECK_THAT(inputErrorOf(p), Catch::StartsWith(p + ": unsupported log version 0"));
  writeBytes(p, fileHeader(2));
  CHECK_THAT(inputErrorOf(p), Catch::StartsWith(p + ": unsupported log version 2"));
  // ssl-logtools' legacy format: a QDataStream QString "SSL_LOG_FILE" (length 24, UTF-16BE), int 0.
  std::string legacy = be32(24);
  for (char c : std::string("SSL_LOG_FILE")) legacy += std::string(1, '\0') + c;
  writeBytes(p, legacy + be32(0));
  CHECK_THAT(inputErrorOf(p), Catch::StartsWith(p + ": unsupported log version 0 (the legacy"));
  writeBytes(p, "SSL_LOG_FI");
  CHECK(inputErrorOf(p) == p + ": log header cut short (10 of 16 bytes)");
  CHECK_THAT(inputErrorOf(dir + "/missing.log"), Catch::StartsWith(dir + "/missing.log: cannot open: "));
  CHECK_THAT(inputErrorOf(dir), Catch::Contains("directory"));
  // gzip of something that is not a log: an input error too.
  writeBytes(p, gzipBytes("hello world, this is no log"));
  CHECK_THAT(inputErrorOf(p), Catch::StartsWith(p + ": not an SSL log file (header \"hello world, thi"));
  // A valid header and nothing else: an empty log.
  writeBytes(p, fileHeader());
  const ReadResult r = readAll(p);
  CHECK(r.messages.empty());
  CHECK_FALSE(r.damage);
}

TEST_CASE("a negative or huge size field is damage at that message") {
  const test::TempDir tmp("log_size");
  const std::string& dir = tmp.string();
  const std::string p = dir + "/x.log";
  const std::string good = messageBytes(5, 4, "good");
  const std::uint64_t bad_at = 16 + good.size();
  const auto header = [](std::int32_t size) { return be64(6) + be32(4) + be32(static_cast<std::uint32_t>(size)); };

  writeBytes(p, fileHeader() + good + header(-1) + std::string(40, 'x'));
  ReadResult r = readAll(p);
  REQUIRE(r.messages.size() == 1);
  CHECK(r.messages[0].payload == "good");
  REQUIRE(r.damage);
  CHECK(r.damage->offset() == bad_at);
  CHECK(std::string(r.damage->what()) == p + ": byte " + std::to_string(bad_at) + ": negative message size -1");

  writeBytes(p, fileHeader() + good + header(kMaxLogPayloadSize + 1) + std::string(40, 'x'));
  r = readAll(p);
  REQUIRE(r.messages.size() == 1);
  REQUIRE(r.damage);
  CHECK(r.damage->offset() == bad_at);
  CHECK_THAT(std::string(r.damage->what()), Catch::Contains("message size 67108865 above the limit"));

  // The largest size allowed, with the file ending: cut short, read in pieces, nothing huge allocated.
  writeBytes(p, fileHeader() + good + header(kMaxLogPayloadSize) + std::string(40, 'x'));
  r = readAll(p);
  REQUIRE(r.damage);
  CHECK(std::string(r.damage->what()) ==
        p + ": byte " + std::to_string(bad_at) + ": message cut short (size 67108864, 40 bytes left)");
}

TEST_CASE("writeIndexedLog writes the index byte-exact and the reader uses it") {
  const test::TempDir tmp("log_index");
  const std::string& dir = tmp.string();
  const std::vector<LogMessage> ms = sampleMessages();
  const std::uint64_t n = ms.size();
  writeLog(dir + "/a.log", ms);
  const std::string plain = readBytes(dir + "/a.log");
  writeIndexedLog(dir + "/a.log", dir + "/a.indexed.log");
  const std::string indexed = readBytes(dir + "/a.indexed.log");
  const std::uint64_t seek_back = 8 * n + 16 + 15;
  REQUIRE(indexed.size() == plain.size() + seek_back);
  CHECK(indexed.substr(0, plain.size()) == plain);
  std::string expected = be64(0) + be32(6) + be32(static_cast<std::uint32_t>(8 * n + 15));
  for (std::uint64_t o : expectedOffsets(ms)) expected += be64(o);
  expected += be64(seek_back) + "INDEXED";
  CHECK(indexed.substr(plain.size()) == expected);

  LogReader reader(dir + "/a.indexed.log");
  REQUIRE(reader.index().has_value());
  CHECK(*reader.index() == expectedOffsets(ms));
  const ReadResult r = readAll(reader);
  CHECK_FALSE(r.damage);
  checkSame(r.messages, ms);  // the index message is not among them

  // From a gzip input: the same plain indexed bytes.
  writeLog(dir + "/a.log.gz", ms);
  writeIndexedLog(dir + "/a.log.gz", dir + "/from-gz.log");
  CHECK(readBytes(dir + "/from-gz.log") == indexed);

  // Rewriting an indexed file in place replaces its index (no second index, same bytes).
  fs::copy_file(dir + "/a.indexed.log", dir + "/again.log");
  writeIndexedLog(dir + "/again.log", dir + "/again.log");
  CHECK(readBytes(dir + "/again.log") == indexed);
  // Nothing left beside it.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  CHECK(files == 5);

  // A .gz output is refused; damage in the input writes nothing.
  CHECK_THROWS_AS(writeIndexedLog(dir + "/a.log", dir + "/out.log.gz"), InputError);
  writeBytes(dir + "/damaged.log", plain.substr(0, plain.size() - 3));
  CHECK_THROWS_AS(writeIndexedLog(dir + "/damaged.log", dir + "/out.log"), LogDamageError);
  CHECK_FALSE(fs::exists(dir + "/out.log"));

  // An empty log indexes too: N = 0.
  writeLog(dir + "/empty.log", {});
  writeIndexedLog(dir + "/empty.log", dir + "/empty.log");
  CHECK(readBytes(dir + "/empty.log") == fileHeader() + be64(0) + be32(6) + be32(15) + be64(31) + "INDEXED");
  LogReader empty(dir + "/empty.log");
  REQUIRE(empty.index().has_value());
  CHECK(empty.index()->empty());
  CHECK(readAll(empty).messages.empty());
}

TEST_CASE("a broken index is ignored and the file reads as unindexed") {
  const test::TempDir tmp("log_bad_index");
  const std::string& dir = tmp.string();
  const std::vector<LogMessage> ms = sampleMessages();
  writeLog(dir + "/a.log", ms);
  writeIndexedLog(dir + "/a.log", dir + "/i.log");
  const std::string good = readBytes(dir + "/i.log");
  const std::size_t n = ms.size();
  const std::size_t index_at = good.size() - (8 * n + 31);
  const std::size_t seek_back_at = good.size() - 15;
  struct Breakage {
    const char* what;
    std::size_t at;
    std::string bytes;
  };
  const std::vector<Breakage> breakages = {
      {"seek-back off by 8", seek_back_at, be64(8 * n + 31 + 8)},
      {"seek-back beyond the file", seek_back_at, be64(1'000'000)},
      {"seek-back not 31 + 8 N", seek_back_at, be64(8 * n + 30)},
      {"first offset not 16", index_at + 16, be64(17)},
      {"offsets falling", index_at + 16 + 8, be64(16)},
      {"last offset equal to the one before", index_at + 16 + 8 * (n - 1), be64(expectedOffsets(ms)[n - 2])},
      {"last offset off by one", index_at + 16 + 8 * (n - 1), be64(expectedOffsets(ms)[n - 1] + 1)},
      {"last offset past the index", index_at + 16 + 8 * (n - 1), be64(index_at + 100)},
  };
  for (const Breakage& b : breakages) {
    INFO(b.what);
    std::string bad = good;
    bad.replace(b.at, b.bytes.size(), b.bytes);
    writeBytes(dir + "/bad.log", bad);
    LogReader reader(dir + "/bad.log");
    CHECK_FALSE(reader.index().has_value());
    const ReadResult r = readAll(reader);
    CHECK_FALSE(r.damage);
    checkSame(r.messages, ms);  // the trailing index is still not returned
    reader.seekToTime(ms[2].timestamp_ns);  // and seeking scans
    LogMessage m;
    REQUIRE(reader.next(m));
    CHECK(m.timestamp_ns == ms[2].timestamp_ns);
  }
  // The index message's size one short: no index, and the stream ends in a type-6 message (not ending
  // in `INDEXED`, so a message) and one byte of damage.
  std::string resized = good;
  resized.replace(index_at + 12, 4, be32(static_cast<std::uint32_t>(8 * n + 14)));
  writeBytes(dir + "/resized.log", resized);
  {
    LogReader reader(dir + "/resized.log");
    CHECK_FALSE(reader.index().has_value());
    const ReadResult r = readAll(reader);
    REQUIRE(r.messages.size() == n + 1);
    CHECK(r.messages.back().type == 6);
    REQUIRE(r.damage);
    CHECK(r.damage->offset() == good.size() - 1);
  }
  // The index message's type changed: then it is a message like any other.
  std::string retyped = good;
  retyped.replace(index_at + 8, 4, be32(7));
  writeBytes(dir + "/retyped.log", retyped);
  const ReadResult r = readAll(dir + "/retyped.log");
  CHECK_FALSE(r.damage);
  REQUIRE(r.messages.size() == n + 1);
  CHECK(r.messages.back().type == 7);
  // An indexed file gzip-compressed: no index() (random access is for plain files), no index message.
  writeBytes(dir + "/i.log.gz", gzipBytes(good));
  LogReader gz(dir + "/i.log.gz");
  CHECK(gz.compressed());
  CHECK_FALSE(gz.index().has_value());
  checkSame(readAll(gz).messages, ms);
}

TEST_CASE("seekToTime lands on the first message at or after the time with and without an index") {
  const test::TempDir tmp("log_seek");
  const std::string& dir = tmp.string();
  std::vector<LogMessage> ms;
  for (int i = 0; i < 50; ++i) ms.push_back(msg(1000 + 100 * i, i % 2 == 0 ? 4 : 3, std::string(static_cast<std::size_t>(i), 'p')));
  writeLog(dir + "/plain.log", ms);
  writeLog(dir + "/plain.log.gz", ms);
  writeIndexedLog(dir + "/plain.log", dir + "/indexed.log");
  const std::vector<std::uint64_t> offsets = expectedOffsets(ms);
  for (const std::string name : {"plain.log", "plain.log.gz", "indexed.log"}) {
    INFO(name);
    LogReader reader(dir + "/" + name);
    CHECK(reader.index().has_value() == (name == "indexed.log"));
    LogMessage m;
    const auto landsOn = [&](std::int64_t t, std::optional<std::size_t> want) {
      INFO("seek to " << t);
      reader.seekToTime(t);
      if (!want) {
        CHECK_FALSE(reader.next(m));
        return;
      }
      CHECK(reader.position() == offsets[*want]);
      REQUIRE(reader.next(m));
      CHECK(m.timestamp_ns == ms[*want].timestamp_ns);
      CHECK(m.payload == ms[*want].payload);
      CHECK(m.offset == offsets[*want]);
      if (*want + 1 < ms.size()) {
        REQUIRE(reader.next(m));
        CHECK(m.timestamp_ns == ms[*want + 1].timestamp_ns);
      }
    };
    landsOn(2550, 16);
    landsOn(2600, 16);
    landsOn(1000, 0);
    landsOn(-1'000'000, 0);
    landsOn(5900, 49);
    landsOn(5901, std::nullopt);
    landsOn(1001, 1);  // backwards after the end
    // After reading to the end, a seek reads again.
    while (reader.next(m)) {
    }
    landsOn(3000, 20);
  }
  // Out-of-order timestamps tell a binary search from a scan: [10, 50, 20, 60, 70], seek 30.
  const std::vector<LogMessage> shuffled = {msg(10, 4, "a"), msg(50, 4, "b"), msg(20, 4, "c"), msg(60, 4, "d"),
                                            msg(70, 4, "e")};
  writeLog(dir + "/shuffled.log", shuffled);
  writeIndexedLog(dir + "/shuffled.log", dir + "/shuffled-indexed.log");
  LogMessage m;
  LogReader scan(dir + "/shuffled.log");
  scan.seekToTime(30);
  REQUIRE(scan.next(m));
  CHECK(m.payload == "b");  // the first at or after 30 in file order
  LogReader search(dir + "/shuffled-indexed.log");
  search.seekToTime(30);
  REQUIRE(search.next(m));
  CHECK(m.payload == "d");  // bisection over the index: 20 < 30 at the middle, then 60
}

TEST_CASE("a seek scan that meets damage throws it") {
  const test::TempDir tmp("log_seek_damage");
  const std::string& dir = tmp.string();
  writeBytes(dir + "/x.log", fileHeader() + messageBytes(10, 4, "a") + messageBytes(20, 4, "bb").substr(0, 10));
  LogReader reader(dir + "/x.log");
  CHECK_THROWS_AS(reader.seekToTime(15), LogDamageError);
  LogMessage m;
  CHECK_THROWS_AS(reader.next(m), LogDamageError);
  reader.seekToTime(5);  // before the damage: fine
  REQUIRE(reader.next(m));
  CHECK(m.payload == "a");
  CHECK_THROWS_AS(reader.next(m), LogDamageError);
}

TEST_CASE("a flushed writer leaves a readable file while it stays open") {
  const test::TempDir tmp("log_flush");
  const std::string& dir = tmp.string();
  const std::vector<LogMessage> ms = {msg(1, 4, "one"), msg(2, 4, "two"), msg(3, 3, "three")};
  for (const std::string name : {"rec.log", "rec.log.gz"}) {
    INFO(name);
    const std::string p = dir + "/" + name;
    LogWriter w(p);
    for (const LogMessage& m : ms) w.write(m);
    w.flush();
    const ReadResult live = readAll(p);
    checkSame(live.messages, ms);
    // A gzip stream without its end reads as cut short after the last flushed message; plain is whole.
    CHECK(live.damage.has_value() == (name == "rec.log.gz"));
    if (live.damage) CHECK(live.damage->offset() == expectedOffsets(ms).back() + 16 + 5);
    w.write(msg(4, 4, "four"));
    w.close();
    CHECK_NOTHROW(w.close());  // a second close does nothing
    CHECK_THROWS_AS(w.write(msg(5, 4, "late")), std::runtime_error);
    const ReadResult done = readAll(p);
    CHECK_FALSE(done.damage);
    CHECK(done.messages.size() == 4);
  }
}

TEST_CASE("writer modes: a direct file that cannot be created throws and an atomic one appears only on close") {
  const test::TempDir tmp("log_writer");
  const std::string& dir = tmp.string();
  try {
    LogWriter w(dir + "/no/such/dir/x.log");
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains(dir + "/no/such/dir/x.log"));
  }
  for (const std::string name : {"a.log", "a.log.gz"}) {
    INFO(name);
    const std::string p = dir + "/" + name;
    {
      LogWriter w(p, LogWriteMode::kAtomic);
      w.write(msg(1, 4, "x"));
      w.flush();
      CHECK_FALSE(fs::exists(p));
    }  // destroyed without close: nothing
    CHECK(fs::is_empty(dir));
    {
      LogWriter w(p, LogWriteMode::kAtomic);
      w.write(msg(1, 4, "x"));
      w.close();
    }
    const ReadResult r = readAll(p);
    CHECK_FALSE(r.damage);
    REQUIRE(r.messages.size() == 1);
    CHECK(LogReader(p).compressed() == (name == "a.log.gz"));
    fs::remove(p);
  }
  // A direct writer closes itself on destruction (and on being assigned over).
  {
    LogWriter w(dir + "/d.log");
    w.write(msg(1, 4, "x"));
    LogWriter other(dir + "/e.log.gz");
    other.write(msg(2, 4, "y"));
    w = std::move(other);
    w.write(msg(3, 4, "z"));
  }
  CHECK(readAll(dir + "/d.log").messages.size() == 1);
  const ReadResult e = readAll(dir + "/e.log.gz");
  CHECK_FALSE(e.damage);
  CHECK(e.messages.size() == 2);
  CHECK_THROWS_AS(LogWriter(dir + "/big.log").write(msg(1, 4, std::string(static_cast<std::size_t>(kMaxLogPayloadSize) + 1, 'x'))),
                  std::runtime_error);
}

}  // namespace ssl
