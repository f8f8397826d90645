// SSL log files (ssl-logtools / ssl-go-tools format, version 1): read, write, index, seek.
//
// Layout, all big-endian (ssl-facts.md §1d): the 12 ASCII bytes `SSL_LOG_FILE` and an int32 version
// (1); then per message an int64 receive timestamp [ns], an int32 type (LogMessageType), an int32
// payload size and the payload (a serialized protobuf). An optional index is the last message: type
// 6, timestamp 0, payload = N int64 message offsets + an int64 seek-back (the index message's total
// size, header included: 8·N + 16 + 15) + the 7 ASCII bytes `INDEXED`. Whole files may be
// gzip-compressed: a name ending in `.gz` when writing; the gzip magic bytes (1f 8b) when reading
// (the name is not trusted).
//
// Reading streams in constant memory (one read buffer of 1 MiB, or the file's size when smaller; a
// message's payload reuses the capacity of LogMessage::payload; gzip is inflated by hand with zlib).
// Damage (a file cut short, a negative or huge size field, a gzip stream cut short or corrupt, bytes
// after the end of the gzip stream, a read error) ends the stream: every complete message before it
// is returned, then LogDamageError names the file and the byte offset of the broken message
// (offsets count uncompressed bytes from the file start), e.g.
// `x.log: byte 1234: message cut short (size 512, 100 bytes left)`. A gzip stream's CRC is checked
// at its end, so messages of a corrupt stream may come out before the damage is known.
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

/// "blank", "unknown", "vision_2010", "referee", "vision_2014", "tracker", "index" ("type_<n>" for a
/// number the format does not define).
std::string logMessageTypeName(std::int32_t type);

/// Payloads larger than this are taken for damage, not data [bytes] (the biggest real message, a
/// geometry packet with eight camera calibrations, is a few kB). It also bounds the index: at most
/// (kMaxLogPayloadSize - 15) / 8 ≈ 8.4 million messages can be indexed.
inline constexpr std::int32_t kMaxLogPayloadSize = 64 * 1024 * 1024;

/// Bytes before the first message: `SSL_LOG_FILE` and the version.
inline constexpr std::uint64_t kLogFileHeaderSize = 16;
/// Bytes of a message header: timestamp, type, size.
inline constexpr std::uint64_t kLogMessageHeaderSize = 16;

/// (later_ns − earlier_ns) in seconds, exact to the nanosecond where the difference fits an int64
/// and without overflow where it does not (a damaged file's timestamps may be anything).
inline double secondsBetween(std::int64_t earlier_ns, std::int64_t later_ns) {
  std::int64_t difference_ns = 0;
  if (__builtin_sub_overflow(later_ns, earlier_ns, &difference_ns)) {
    return (static_cast<double>(later_ns) - static_cast<double>(earlier_ns)) * 1e-9;
  }
  return static_cast<double>(difference_ns) * 1e-9;
}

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
/// file has one, is not returned by next(): index() gives its offsets. (A type-6 message whose
/// payload ends in `INDEXED` and that ends the file is taken for the index even where index() is
/// empty: a gzip file, or a plain one whose index failed the checks.)
class LogReader {
 public:
  /// Opens and checks the header; reads the index of a plain file that ends in `INDEXED`. An index
  /// that fails the checks (seek-back, the index message's header, offsets: the first 16, rising,
  /// the last message ending where the index starts) is ignored: the file reads as unindexed.
  /// @throws InputError naming the file when it cannot be opened, is empty, is cut short inside the
  /// 16-byte file header, does not start with `SSL_LOG_FILE`, or has a version other than 1.
  explicit LogReader(const std::string& path);
  ~LogReader();
  LogReader(LogReader&&) noexcept;
  LogReader& operator=(LogReader&&) noexcept;

  /// The next message into `message`; false at the clean end of the file (and on every call after).
  /// @throws LogDamageError after the last complete message when the rest is broken; every later
  /// call throws the same error again (never a loop, never a message past the damage).
  bool next(LogMessage& message);

  /// Whether the file is gzip-compressed.
  bool compressed() const;

  /// The message offsets of the trailing index, when the file is plain and ends in a valid index.
  const std::optional<std::vector<std::uint64_t>>& index() const;

  /// Positions the reader on the first message whose timestamp is ≥ `timestamp_ns` (the log's
  /// messages are taken to be in time order), or on the end. With an index, a binary search over
  /// the indexed offsets (reading 16 bytes per probe); without one (or gzip), a scan from the start
  /// that skips payloads without copying them. Clears the end-of-file and damage state.
  /// @throws LogDamageError when a scan meets damage before it reaches the time.
  void seekToTime(std::int64_t timestamp_ns);

  /// Where the next message starts in the uncompressed file [bytes] (16 right after opening).
  std::uint64_t position() const;

  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// How a LogWriter puts its file in place.
enum class LogWriteMode {
  kDirect,  ///< writes straight to the path: what was flushed survives a kill (`log record`)
  kAtomic,  ///< writes a temporary beside it, renamed onto the path by close() (core/atomic_file.hpp);
            ///< destroyed without close(), nothing appears (`log cut`, any whole file produced)
};

/// Writes a log: header on open, one message a write(). A `.gz` name writes gzip (deflate, level 6).
/// flush() pushes what was written to the file (recording calls it so a killed process loses nothing
/// received; for gzip a Z_SYNC_FLUSH, so the bytes on disk decompress up to the last flush).
class LogWriter {
 public:
  /// @throws std::runtime_error naming the file when it cannot be created.
  explicit LogWriter(const std::string& path, LogWriteMode mode = LogWriteMode::kDirect);
  ~LogWriter();  ///< kDirect: closes (errors on this last close are swallowed: call close() to see
                 ///< them); kAtomic without close(): removes the temporary
  LogWriter(LogWriter&&) noexcept;
  LogWriter& operator=(LogWriter&&) noexcept;

  /// `message.offset` is ignored. @throws std::runtime_error on a write error, a payload above
  /// kMaxLogPayloadSize, or a closed writer.
  void write(const LogMessage& message);
  void flush();                            ///< @throws std::runtime_error on a write error
  void close();                            ///< @throws std::runtime_error on a failed write or close
  std::uint64_t messagesWritten() const;
  /// Uncompressed bytes written so far, the file header included: the offset the next message gets.
  std::uint64_t bytesWritten() const;
  bool compressed() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes a copy of the log at `in_path` to `out_path` with the trailing index (replacing an index
/// it had), atomically (core/atomic_file.hpp); `out_path` may be `in_path`. The output is plain: the
/// format indexes only plain files, and an `out_path` ending in `.gz` is an InputError.
/// @throws InputError / LogDamageError as LogReader (nothing is written then); std::runtime_error
/// when the output cannot be written or the log has more messages than an index can hold.
void writeIndexedLog(const std::string& in_path, const std::string& out_path);

}  // namespace ssl
