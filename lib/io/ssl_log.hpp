// SSL log files (ssl-logtools / ssl-go-tools format, version 1): read, write, index, seek.
//
// Layout, all big-endian (ssl-facts.md §1d): the 12 ASCII bytes `SSL_LOG_FILE` and an int32 version
// (1); then per message an int64 receive timestamp [ns], an int32 type (LogMessageType), an int32
// payload size and the payload (a serialized protobuf). An optional index is the last message: type
// 6, timestamp 0, payload = N int64 message offsets + an int64 seek-back (the index message's total
// size, header included) + the 7 ASCII bytes `INDEXED`. Whole files may be gzip-compressed: a name
// ending in `.gz` when writing; the gzip magic bytes when reading (the name is not trusted).
//
// Reading streams in constant memory. Damage (a file cut short, a negative or huge size field) ends
// the stream: every complete message before it is returned, then LogDamageError names the file and
// the byte offset of the broken message (offsets count uncompressed bytes from the file start).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ssl {

/// The message types of the log format.
enum class LogMessageType : std::int32_t {
  kBlank = 0,          ///< to be ignored
  kUnknown = 1,        ///< guess by parsing
  kVisionLegacy = 2,   ///< MESSAGE_SSL_VISION_2010: the pre-2018 wrapper
  kReferee = 3,        ///< MESSAGE_SSL_REFBOX_2013: the game controller's Referee
  kVision2014 = 4,     ///< MESSAGE_SSL_VISION_2014: SSL_WrapperPacket
  kTracker = 5,        ///< MESSAGE_SSL_VISION_TRACKER_2020: TrackerWrapperPacket
  kIndex = 6,          ///< MESSAGE_INDEX_2021: the trailing index
};

/// "vision_2014", "referee", ... ("type_<n>" for a number the format does not define).
std::string_view logMessageTypeName(std::int32_t type);

/// Payloads larger than this are taken for damage, not data [bytes] (the biggest real message, a
/// geometry packet with eight camera calibrations, is a few kB).
inline constexpr std::int32_t kMaxLogPayloadSize = 64 * 1024 * 1024;

struct LogMessage {
  std::int64_t timestamp_ns = 0;  ///< receive time [ns since the Unix epoch]
  std::int32_t type = 0;          ///< a LogMessageType, or any other number the file holds
  std::string payload;            ///< the serialized protobuf
  std::uint64_t offset = 0;       ///< where its 16-byte header starts in the (uncompressed) file [bytes]
};

/// The file is readable as a log up to `offset`, then broken. The CLI exits 1 on it (a valid start
/// was found); a file that is not a log at all is an InputError (exit 2).
class LogDamageError : public std::runtime_error {
 public:
  LogDamageError(const std::string& message, std::uint64_t offset)
      : std::runtime_error(message), offset_(offset) {}
  std::uint64_t offset() const { return offset_; }

 private:
  std::uint64_t offset_;
};

/// Streams the messages of a log file (plain or gzip), in file order. The index message, when the
/// file has one, is not returned by next(): index() gives it.
class LogReader {
 public:
  /// Opens and checks the header. @throws InputError naming the file when it cannot be opened, is
  /// empty, does not start with `SSL_LOG_FILE`, or has a version other than 1.
  explicit LogReader(const std::string& path);
  ~LogReader();
  LogReader(LogReader&&) noexcept;
  LogReader& operator=(LogReader&&) noexcept;

  /// The next message into `message`; false at the clean end of the file.
  /// @throws LogDamageError after the last complete message when the rest is broken.
  bool next(LogMessage& message);

  /// Whether the file is gzip-compressed.
  bool compressed() const;

  /// The message offsets of the trailing index, when the file is plain and ends in `INDEXED`.
  const std::optional<std::vector<std::uint64_t>>& index() const;

  /// Positions the reader on the first message whose timestamp is ≥ `timestamp_ns` (the log's
  /// messages are taken to be in time order). With an index, a binary search over the indexed
  /// offsets; without one (or gzip), a scan from the start.
  void seekToTime(std::int64_t timestamp_ns);

  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes a log: header on open, one message a write(). A `.gz` name writes gzip. flush() pushes
/// what was written to the file (recording calls it so a killed process loses nothing received).
class LogWriter {
 public:
  /// @throws std::runtime_error naming the file when it cannot be created.
  explicit LogWriter(const std::string& path);
  ~LogWriter();  ///< closes (errors on this last close are swallowed: call close() to see them)
  LogWriter(LogWriter&&) noexcept;
  LogWriter& operator=(LogWriter&&) noexcept;

  void write(const LogMessage& message);  ///< `message.offset` is ignored
  void flush();
  void close();                            ///< @throws std::runtime_error on a failed write or close
  std::uint64_t messagesWritten() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes a copy of the log at `in_path` to `out_path` with the trailing index (replacing an index
/// it had), atomically (core/atomic_file.hpp). The output is plain: the format indexes only plain
/// files. @throws InputError / LogDamageError as LogReader.
void writeIndexedLog(const std::string& in_path, const std::string& out_path);

}  // namespace ssl
