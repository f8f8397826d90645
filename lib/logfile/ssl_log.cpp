#include "ssltool/logfile/ssl_log.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>

#include <fmt/format.h>

#include "ssltool/core/atomic_file.hpp"
#include "ssltool/core/error.hpp"

namespace ssl {

namespace {

constexpr char kMagic[] = "SSL_LOG_FILE";  // 12 bytes, no NUL in the file
constexpr std::size_t kMagicSize = 12;
constexpr char kIndexTrailer[] = "INDEXED";  // 7 bytes
constexpr std::size_t kIndexTrailerSize = 7;
/// Bytes of an index message besides its offsets: header, seek-back, `INDEXED`.
constexpr std::uint64_t kIndexOverhead = kLogMessageHeaderSize + 8 + kIndexTrailerSize;
constexpr std::size_t kReadBufferSize = std::size_t{1} << 20;  // 1 MiB, less for a smaller plain file
constexpr std::size_t kMinReadBufferSize = std::size_t{4} << 10;
constexpr std::size_t kSeekFillSize = std::size_t{64} << 10;
constexpr std::size_t kInflateInputSize = std::size_t{256} << 10;
constexpr std::size_t kWriteStageSize = std::size_t{256} << 10;
constexpr std::uint64_t kNoLimit = std::numeric_limits<std::uint64_t>::max();

std::uint32_t loadBe32(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  return (std::uint32_t{b[0]} << 24) | (std::uint32_t{b[1]} << 16) | (std::uint32_t{b[2]} << 8) | std::uint32_t{b[3]};
}
std::uint64_t loadBe64(const char* p) { return (std::uint64_t{loadBe32(p)} << 32) | loadBe32(p + 4); }
std::int32_t loadBeI32(const char* p) { return static_cast<std::int32_t>(loadBe32(p)); }
std::int64_t loadBeI64(const char* p) { return static_cast<std::int64_t>(loadBe64(p)); }

void storeBe32(char* p, std::uint32_t v) {
  const unsigned char b[4] = {static_cast<unsigned char>(v >> 24), static_cast<unsigned char>(v >> 16),
                              static_cast<unsigned char>(v >> 8), static_cast<unsigned char>(v)};
  std::memcpy(p, b, 4);
}
void storeBe64(char* p, std::uint64_t v) {
  storeBe32(p, static_cast<std::uint32_t>(v >> 32));
  storeBe32(p + 4, static_cast<std::uint32_t>(v));
}

struct MessageHeader {
  std::int64_t timestamp_ns;
  std::int32_t type;
  std::int32_t size;
};

MessageHeader parseHeader(const char* p) { return {loadBeI64(p), loadBeI32(p + 8), loadBeI32(p + 12)}; }

/// The first bytes of a file as a quoted string, with anything unprintable as \xNN.
std::string quoteBytes(const char* p, std::size_t n) {
  std::string s = "\"";
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(p[i]);
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
      s += static_cast<char>(c);
    } else {
      s += fmt::format("\\x{:02x}", c);
    }
  }
  return s + "\"";
}

bool endsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && std::string_view(s).substr(s.size() - suffix.size()) == suffix;
}

/// Reads exactly `n` bytes at `offset` (false on a short read or an error).
bool preadAll(int fd, char* dst, std::size_t n, std::uint64_t offset) {
  while (n > 0) {
    const ssize_t got = ::pread(fd, dst, n, static_cast<off_t>(offset));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    const auto g = static_cast<std::size_t>(got);
    dst += g;
    n -= g;
    offset += g;
  }
  return true;
}

}  // namespace

std::string logMessageTypeName(std::int32_t type) {
  switch (type) {
    case 0: return "blank";
    case 1: return "unknown";
    case 2: return "vision_2010";
    case 3: return "referee";
    case 4: return "vision_2014";
    case 5: return "tracker";
    case 6: return "index";
    default: return fmt::format("type_{}", type);
  }
}

// ------------------------------------------------------------------------------------------------
// LogReader

struct LogReader::Impl {
  std::string path;
  int fd = -1;            // the file: read directly when plain, pread for the index and probes
  bool gzip = false;      // compressed(): read through `zs`
  std::uint64_t file_size = 0;  // on-disk size (compressed size for gzip)

  // gzip: inflate by hand rather than gzread, which drops what it decoded in a call that ends in an
  // error (a bad CRC at the end of a stream would lose every message of the last read).
  z_stream zs{};
  bool zs_open = false;
  std::unique_ptr<unsigned char[]> zin;  // compressed input
  std::size_t zin_cap = 0;
  bool zin_eof = false;                  // the file has no more compressed bytes
  bool member_ended = false;             // a gzip member ended: another may follow

  std::size_t cap = 0;           // buf's size
  std::unique_ptr<char[]> buf;
  std::size_t pos = 0, end = 0;  // unread bytes are buf[pos, end)
  std::uint64_t buf_offset = 0;  // file offset of buf[0]
  std::size_t fill_size = kReadBufferSize;  // the most one fill reads: less right after a seek
  bool eof = false;              // the source has nothing more (or failed: source_error)
  std::string source_error;      // why the source failed ("gzip stream cut short", ...)

  std::optional<std::vector<std::uint64_t>> index;
  std::uint64_t limit = kNoLimit;  // messages end here: the index's offset when there is one

  enum class State { kReading, kEnd, kDamaged } state = State::kReading;
  std::optional<LogDamageError> damage;

  ~Impl() {
    if (zs_open) inflateEnd(&zs);
    if (fd >= 0) ::close(fd);
  }

  std::uint64_t here() const { return buf_offset + pos; }
  std::size_t available() const { return end - pos; }

  [[noreturn]] void inputError(const std::string& what) const {
    throw InputError(fmt::format("{}: {}", path, what));
  }

  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) {
    damage.emplace(fmt::format("{}: byte {}: {}", path, offset, what), offset);
    state = State::kDamaged;
    throw *damage;
  }

  /// Starts inflating; `have` compressed bytes are already at buf[0, have) (a pipe's first read).
  void openGzip(std::size_t have) {
    zin_cap = std::clamp<std::size_t>(static_cast<std::size_t>(file_size), kMinReadBufferSize, kInflateInputSize);
    zin_cap = std::max(zin_cap, have);
    zin.reset(new unsigned char[zin_cap]);
    std::memcpy(zin.get(), buf.get(), have);
    // The uncompressed size is unknown: guess 8 times the compressed one (a buffer smaller than the
    // file is only slower, never wrong).
    const std::size_t want =
        file_size == 0 ? kReadBufferSize
                       : static_cast<std::size_t>(std::clamp<std::uint64_t>(std::min<std::uint64_t>(file_size, kReadBufferSize) * 8, kSeekFillSize, kReadBufferSize));
    if (want != cap) {
      cap = want;
      buf.reset(new char[cap]);
    }
    zs = z_stream{};
    zs.next_in = zin.get();
    zs.avail_in = static_cast<uInt>(have);
    if (inflateInit2(&zs, 15 + 16) != Z_OK) inputError("cannot start gzip decompression");
    zs_open = true;
    zin_eof = false;
    member_ended = false;
  }

  /// Reads up to `n` bytes from the file into `dst`: the count, 0 at its end; sets source_error on
  /// a read error (and returns 0).
  std::size_t readFile(char* dst, std::size_t n) {
    while (true) {
      const ssize_t got = ::read(fd, dst, n);
      if (got >= 0) return static_cast<std::size_t>(got);
      if (errno == EINTR) continue;
      source_error = fmt::format("read error ({})", std::strerror(errno));
      return 0;
    }
  }

  /// Appends what the source gives to buf[end, size); sets eof (and source_error) when it ends.
  void fill() {
    const std::size_t room = std::min(cap - end, fill_size);
    fill_size = kReadBufferSize;
    if (!gzip) {
      const std::size_t got = readFile(buf.get() + end, room);
      end += got;
      if (got == 0) eof = true;
      return;
    }
    zs.next_out = reinterpret_cast<Bytef*>(buf.get() + end);
    zs.avail_out = static_cast<uInt>(room);
    while (zs.avail_out > 0 && source_error.empty()) {
      if (zs.avail_in == 0 && !zin_eof) {
        const std::size_t got = readFile(reinterpret_cast<char*>(zin.get()), zin_cap);
        if (!source_error.empty()) break;
        if (got == 0) zin_eof = true;
        zs.next_in = zin.get();
        zs.avail_in = static_cast<uInt>(got);
      }
      if (member_ended) {
        if (zs.avail_in == 0) {
          if (zin_eof) break;  // the clean end
          continue;
        }
        inflateReset(&zs);  // concatenated members, as gzip -d reads them
        member_ended = false;
      }
      if (zs.avail_in == 0 && zin_eof) {
        source_error = "gzip stream cut short";
        break;
      }
      const uInt in_before = zs.avail_in, out_before = zs.avail_out;
      const int ret = inflate(&zs, Z_NO_FLUSH);
      if (ret == Z_STREAM_END) {
        member_ended = true;
      } else if (ret == Z_BUF_ERROR && zs.avail_in == 0) {
        // needs more input: read on
      } else if (ret != Z_OK || (zs.avail_in == in_before && zs.avail_out == out_before)) {
        source_error = fmt::format("gzip data corrupt ({})", zs.msg != nullptr ? zs.msg : zError(ret));
      }
    }
    const std::size_t got = room - zs.avail_out;
    end += got;
    if (got == 0 || !source_error.empty()) eof = true;
  }

  /// Makes `n` ≤ the buffer size bytes available at buf[pos]; false when the source ends first.
  bool ensure(std::size_t n) {
    while (available() < n) {
      if (eof) return false;
      if (pos > 0) {  // keep the unread bytes at the front: they are fewer than `n`
        std::memmove(buf.get(), buf.get() + pos, available());
        buf_offset += pos;
        end -= pos;
        pos = 0;
      }
      fill();
    }
    return true;
  }

  /// Drops the buffer; the source is at `offset` (plain: seeks there).
  void resetTo(std::uint64_t offset) {
    pos = end = 0;
    buf_offset = offset;
    fill_size = kSeekFillSize;  // a seek is often followed by a few messages only
    eof = false;
    source_error.clear();
    state = State::kReading;
    damage.reset();
  }

  /// Back to the first message.
  void rewind() {
    if (gzip) {
      if (::lseek(fd, 0, SEEK_SET) < 0) inputError(fmt::format("cannot seek: {}", std::strerror(errno)));
      inflateReset(&zs);
      zs.avail_in = 0;
      zin_eof = false;
      member_ended = false;
      resetTo(0);
      if (!ensure(kLogFileHeaderSize)) inputError("log header unreadable on a second read");
      pos += kLogFileHeaderSize;
    } else {
      seekPlain(kLogFileHeaderSize);
    }
  }

  void seekPlain(std::uint64_t offset) {
    if (::lseek(fd, static_cast<off_t>(offset), SEEK_SET) < 0) {
      inputError(fmt::format("cannot seek: {}", std::strerror(errno)));
    }
    resetTo(offset);
  }

  void checkFileHeader() {
    if (!ensure(kLogFileHeaderSize)) {
      const std::size_t got = available();
      if (got == 0 && source_error.empty()) inputError("empty file, not an SSL log file");
      const char* p = buf.get() + pos;
      const std::size_t common = std::min(got, kMagicSize);
      if (std::memcmp(p, kMagic, common) != 0) {
        inputError(fmt::format("not an SSL log file (header {})", quoteBytes(p, got)));
      }
      inputError(fmt::format("log header cut short ({} of 16 bytes{})", got,
                             source_error.empty() ? "" : ", " + source_error));
    }
    const char* p = buf.get() + pos;
    if (std::memcmp(p, kMagic, kMagicSize) != 0) {
      // ssl-logtools' legacy version 0 starts with a QDataStream QString: a length of 24 and UTF-16BE.
      if (loadBe32(p) == 24 && p[4] == 0 && p[5] == 'S') {
        inputError("unsupported log version 0 (the legacy ssl-logtools format: convert it with ssl-logtools' "
                   "logconvert -f 1)");
      }
      inputError(fmt::format("not an SSL log file (header {})", quoteBytes(p, kLogFileHeaderSize)));
    }
    const std::int32_t version = loadBeI32(p + kMagicSize);
    if (version != 1) inputError(fmt::format("unsupported log version {} (only version 1 is read)", version));
    pos += kLogFileHeaderSize;
  }

  /// The index of a plain file that ends in `INDEXED`, when every check passes.
  void readIndex() {
    if (file_size < kLogFileHeaderSize + kIndexOverhead) return;
    char tail[8 + kIndexTrailerSize];
    if (!preadAll(fd, tail, sizeof tail, file_size - sizeof tail)) return;
    if (std::memcmp(tail + 8, kIndexTrailer, kIndexTrailerSize) != 0) return;
    const std::uint64_t seek_back = loadBe64(tail);
    if (seek_back < kIndexOverhead || (seek_back - kIndexOverhead) % 8 != 0) return;
    if (seek_back > file_size - kLogFileHeaderSize) return;
    if (seek_back - kLogMessageHeaderSize > static_cast<std::uint64_t>(kMaxLogPayloadSize)) return;
    const std::uint64_t index_offset = file_size - seek_back;
    char header[kLogMessageHeaderSize];
    if (!preadAll(fd, header, sizeof header, index_offset)) return;
    const MessageHeader h = parseHeader(header);
    if (h.type != static_cast<std::int32_t>(LogMessageType::kIndex) ||
        static_cast<std::uint64_t>(h.size) != seek_back - kLogMessageHeaderSize) {
      return;
    }
    const std::uint64_t n = (seek_back - kIndexOverhead) / 8;
    std::vector<std::uint64_t> offsets(static_cast<std::size_t>(n));
    if (n > 0 && !preadAll(fd, reinterpret_cast<char*>(offsets.data()), static_cast<std::size_t>(n * 8),
                           index_offset + kLogMessageHeaderSize)) {
      return;
    }
    for (std::uint64_t& o : offsets) o = loadBe64(reinterpret_cast<const char*>(&o));
    if (n == 0) {
      if (index_offset != kLogFileHeaderSize) return;
    } else {
      if (offsets.front() != kLogFileHeaderSize) return;
      for (std::size_t i = 1; i < offsets.size(); ++i) {  // rising, at least a header apart
        if (offsets[i] < offsets[i - 1] || offsets[i] - offsets[i - 1] < kLogMessageHeaderSize) return;
      }
      const std::uint64_t last = offsets.back();
      if (last + kLogMessageHeaderSize > index_offset) return;
      if (!preadAll(fd, header, sizeof header, last)) return;
      const MessageHeader lh = parseHeader(header);
      if (lh.size < 0 || last + kLogMessageHeaderSize + static_cast<std::uint64_t>(lh.size) != index_offset) return;
    }
    index = std::move(offsets);
    limit = index_offset;
  }

  /// The timestamp of the message at `offset` (plain files), read with pread.
  std::optional<std::int64_t> timestampAt(std::uint64_t offset) const {
    char header[kLogMessageHeaderSize];
    if (!preadAll(fd, header, sizeof header, offset)) return std::nullopt;
    return parseHeader(header).timestamp_ns;
  }

  /// Why the bytes at here() cannot be read as a whole message of `need` bytes.
  [[noreturn]] void failShort(std::uint64_t offset, const std::string& what) {
    if (!source_error.empty()) fail(offset, source_error);
    fail(offset, what);
  }

  /// The header of the message at here(), not consumed; false at the clean end.
  /// @throws LogDamageError for a header cut short, a bad size, or a message past the index.
  bool peekHeader(MessageHeader& h) {
    const std::uint64_t offset = here();
    if (offset >= limit) {
      if (offset != limit) fail(offset, fmt::format("message overlaps the index at byte {}", limit));
      return false;
    }
    if (!ensure(kLogMessageHeaderSize)) {
      const std::size_t got = available();
      if (got == 0 && source_error.empty()) return false;
      failShort(offset, fmt::format("message header cut short ({} of 16 bytes)", got));
    }
    h = parseHeader(buf.get() + pos);
    if (h.size < 0) fail(offset, fmt::format("negative message size {}", h.size));
    if (h.size > kMaxLogPayloadSize) {
      fail(offset, fmt::format("message size {} above the limit of {} bytes", h.size, kMaxLogPayloadSize));
    }
    if (limit != kNoLimit && offset + kLogMessageHeaderSize + static_cast<std::uint64_t>(h.size) > limit) {
      fail(offset, fmt::format("message (size {}) overlaps the index at byte {}", h.size, limit));
    }
    return true;
  }

  /// Consumes the payload of a message whose header is at buf[pos], copying it into `out` (or not).
  void takePayload(std::uint64_t offset, std::size_t size, std::string* out) {
    const std::size_t total = kLogMessageHeaderSize + size;
    if (total <= cap) {
      if (!ensure(total)) {
        failShort(offset, fmt::format("message cut short (size {}, {} bytes left)", size,
                                      available() - kLogMessageHeaderSize));
      }
      if (out != nullptr) out->assign(buf.get() + pos + kLogMessageHeaderSize, size);
      pos += total;
      return;
    }
    // Bigger than the buffer: take it in pieces.
    pos += kLogMessageHeaderSize;
    if (out != nullptr) out->clear();
    std::size_t left = size;
    while (left > 0) {
      if (available() == 0) {
        if (!ensure(1)) {
          failShort(offset, fmt::format("message cut short (size {}, {} bytes left)", size, size - left));
        }
      }
      const std::size_t take = std::min(left, available());
      if (out != nullptr) out->append(buf.get() + pos, take);
      pos += take;
      left -= take;
    }
  }

  bool atCleanEnd() { return !ensure(1) && source_error.empty(); }
};

LogReader::LogReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.path = path;
  r.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (r.fd < 0) r.inputError(fmt::format("cannot open: {}", std::strerror(errno)));
  struct stat st {};
  if (::fstat(r.fd, &st) != 0) r.inputError(fmt::format("cannot stat: {}", std::strerror(errno)));
  if (S_ISDIR(st.st_mode)) r.inputError("is a directory, not an SSL log file");
  const bool regular = S_ISREG(st.st_mode);
  r.file_size = regular ? static_cast<std::uint64_t>(st.st_size) : 0;
  // The whole file where it is smaller than 1 MiB (4 KiB at least: a file may grow while read).
  r.cap = regular ? static_cast<std::size_t>(std::clamp<std::uint64_t>(r.file_size, kMinReadBufferSize, kReadBufferSize))
                  : kReadBufferSize;
  r.buf.reset(new char[r.cap]);
  // The magic bytes, from the first read (a pipe cannot be read twice).
  while (r.end < 2 && r.source_error.empty()) {
    const std::size_t got = r.readFile(r.buf.get() + r.end, r.cap - r.end);
    if (got == 0) break;
    r.end += got;
  }
  if (!r.source_error.empty()) r.inputError(r.source_error);
  r.gzip = r.end >= 2 && static_cast<unsigned char>(r.buf[0]) == 0x1f && static_cast<unsigned char>(r.buf[1]) == 0x8b;
  if (r.gzip) {
    r.openGzip(r.end);
    r.end = 0;
  }
  r.checkFileHeader();
  if (regular && !r.gzip) r.readIndex();
}

LogReader::~LogReader() = default;
LogReader::LogReader(LogReader&&) noexcept = default;
LogReader& LogReader::operator=(LogReader&&) noexcept = default;

bool LogReader::next(LogMessage& message) {
  Impl& r = *impl_;
  if (r.state == Impl::State::kDamaged) throw *r.damage;
  if (r.state == Impl::State::kEnd) return false;
  const std::uint64_t offset = r.here();
  MessageHeader h{};
  if (!r.peekHeader(h)) {
    r.state = Impl::State::kEnd;
    return false;
  }
  r.takePayload(offset, static_cast<std::size_t>(h.size), &message.payload);
  message.timestamp_ns = h.timestamp_ns;
  message.type = h.type;
  message.offset = offset;
  if (h.type == static_cast<std::int32_t>(LogMessageType::kIndex) && r.limit == kNoLimit &&
      message.payload.size() >= kIndexTrailerSize &&
      std::memcmp(message.payload.data() + message.payload.size() - kIndexTrailerSize, kIndexTrailer,
                  kIndexTrailerSize) == 0 &&
      r.atCleanEnd()) {
    r.state = Impl::State::kEnd;  // the trailing index of a file read unindexed
    return false;
  }
  return true;
}

bool LogReader::compressed() const { return impl_->gzip; }

const std::optional<std::vector<std::uint64_t>>& LogReader::index() const { return impl_->index; }

void LogReader::seekToTime(std::int64_t timestamp_ns) {
  Impl& r = *impl_;
  if (r.index) {
    const std::vector<std::uint64_t>& offsets = *r.index;
    std::size_t lo = 0, hi = offsets.size();
    bool probes_ok = true;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      const std::optional<std::int64_t> t = r.timestampAt(offsets[mid]);
      if (!t) {
        probes_ok = false;
        break;
      }
      if (*t < timestamp_ns) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    if (probes_ok) {
      r.seekPlain(lo < offsets.size() ? offsets[lo] : r.limit);
      return;
    }
  }
  r.rewind();
  MessageHeader h{};
  while (true) {
    const std::uint64_t offset = r.here();
    if (!r.peekHeader(h) || h.timestamp_ns >= timestamp_ns) return;
    r.takePayload(offset, static_cast<std::size_t>(h.size), nullptr);
  }
}

std::uint64_t LogReader::position() const { return impl_->here(); }

const std::string& LogReader::path() const { return impl_->path; }

// ------------------------------------------------------------------------------------------------
// LogWriter

struct LogWriter::Impl {
  std::string path;
  bool gzip = false;
  std::FILE* file = nullptr;                 // kDirect
  std::unique_ptr<AtomicFile> atomic_file;   // kAtomic
  z_stream zs{};
  bool zs_open = false;
  std::vector<char> stage = std::vector<char>(kWriteStageSize);
  std::size_t staged = 0;
  std::vector<unsigned char> zout;
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
  bool closed = false;

  ~Impl() {
    if (zs_open) deflateEnd(&zs);
    if (file != nullptr) std::fclose(file);
    // atomic_file's destructor removes an uncommitted temporary.
  }

  [[noreturn]] void ioError(const std::string& what, int err) const {
    throw std::runtime_error(fmt::format("{}: {}: {}", path, what, std::strerror(err)));
  }

  void sink(const char* p, std::size_t n) {
    if (n == 0) return;
    if (atomic_file) {
      atomic_file->write(std::string_view(p, n));
    } else if (std::fwrite(p, 1, n, file) != n) {
      ioError("write failed", errno);
    }
  }

  /// Compresses `n` bytes with `flush` (Z_NO_FLUSH, Z_SYNC_FLUSH, Z_FINISH) and sinks the output.
  void deflateBytes(const char* p, std::size_t n, int flush) {
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(p));
    zs.avail_in = static_cast<uInt>(n);
    while (true) {
      zs.next_out = zout.data();
      zs.avail_out = static_cast<uInt>(zout.size());
      const int ret = deflate(&zs, flush);
      if (ret == Z_STREAM_ERROR) throw std::runtime_error(fmt::format("{}: gzip compression failed", path));
      sink(reinterpret_cast<const char*>(zout.data()), zout.size() - zs.avail_out);
      if (flush == Z_FINISH ? ret == Z_STREAM_END : (zs.avail_in == 0 && zs.avail_out != 0)) break;
    }
  }

  /// Pushes the staged bytes out (through deflate for gzip).
  void drain(int flush) {
    if (gzip) {
      if (staged > 0 || flush != Z_NO_FLUSH) deflateBytes(stage.data(), staged, flush);
    } else {
      sink(stage.data(), staged);
    }
    staged = 0;
  }

  void put(const char* p, std::size_t n) {
    bytes += n;
    if (staged + n <= stage.size()) {
      std::memcpy(stage.data() + staged, p, n);
      staged += n;
      return;
    }
    drain(Z_NO_FLUSH);
    if (n <= stage.size()) {
      std::memcpy(stage.data(), p, n);
      staged = n;
    } else if (gzip) {
      deflateBytes(p, n, Z_NO_FLUSH);
    } else {
      sink(p, n);
    }
  }

  void demandOpen() const {
    if (closed) throw std::runtime_error(fmt::format("{}: write to a closed log", path));
  }
};

LogWriter::LogWriter(const std::string& path, LogWriteMode mode) : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.path = path;
  w.gzip = endsWith(path, ".gz");
  if (mode == LogWriteMode::kAtomic) {
    w.atomic_file = std::make_unique<AtomicFile>(path);
  } else {
    w.file = std::fopen(path.c_str(), "wb");
    if (w.file == nullptr) w.ioError("cannot create file", errno);
  }
  if (w.gzip) {
    w.zout.resize(kWriteStageSize);
    // windowBits 15 + 16: a gzip wrapper, as gzopen "wb" writes.
    if (deflateInit2(&w.zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
      throw std::runtime_error(fmt::format("{}: cannot start gzip compression", path));
    }
    w.zs_open = true;
  }
  char header[kLogFileHeaderSize];
  std::memcpy(header, kMagic, kMagicSize);
  storeBe32(header + kMagicSize, 1);
  w.put(header, sizeof header);
}

LogWriter::~LogWriter() {
  if (impl_ && !impl_->closed && !impl_->atomic_file) {
    try {
      close();
    } catch (...) {  // NOLINT(bugprone-empty-catch): documented, close() reports
    }
  }
}

LogWriter::LogWriter(LogWriter&&) noexcept = default;

LogWriter& LogWriter::operator=(LogWriter&& other) noexcept {
  if (this != &other) {
    if (impl_ && !impl_->closed && !impl_->atomic_file) {
      try {
        close();
      } catch (...) {  // as the destructor
      }
    }
    impl_ = std::move(other.impl_);
  }
  return *this;
}

void LogWriter::write(const LogMessage& message) {
  Impl& w = *impl_;
  w.demandOpen();
  if (message.payload.size() > static_cast<std::size_t>(kMaxLogPayloadSize)) {
    throw std::runtime_error(fmt::format("{}: message payload of {} bytes above the limit of {} bytes", w.path,
                                         message.payload.size(), kMaxLogPayloadSize));
  }
  char header[kLogMessageHeaderSize];
  storeBe64(header, static_cast<std::uint64_t>(message.timestamp_ns));
  storeBe32(header + 8, static_cast<std::uint32_t>(message.type));
  storeBe32(header + 12, static_cast<std::uint32_t>(message.payload.size()));
  w.put(header, sizeof header);
  w.put(message.payload.data(), message.payload.size());
  ++w.messages;
}

void LogWriter::flush() {
  Impl& w = *impl_;
  w.demandOpen();
  w.drain(Z_SYNC_FLUSH);
  if (w.file != nullptr && std::fflush(w.file) != 0) w.ioError("write failed", errno);
}

void LogWriter::close() {
  Impl& w = *impl_;
  if (w.closed) return;
  w.closed = true;
  w.drain(Z_FINISH);
  if (w.zs_open) {
    deflateEnd(&w.zs);
    w.zs_open = false;
  }
  if (w.atomic_file) {
    w.atomic_file->commit();
    return;
  }
  const bool flushed = std::fflush(w.file) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(w.file) == 0;
  const int close_errno = errno;
  w.file = nullptr;
  if (!flushed) w.ioError("write failed", flush_errno);
  if (!closed) w.ioError("close failed", close_errno);
}

std::uint64_t LogWriter::messagesWritten() const { return impl_->messages; }
std::uint64_t LogWriter::bytesWritten() const { return impl_->bytes; }
bool LogWriter::compressed() const { return impl_->gzip; }

// ------------------------------------------------------------------------------------------------

void writeIndexedLog(const std::string& in_path, const std::string& out_path) {
  if (endsWith(out_path, ".gz")) {
    throw InputError(fmt::format("{}: an indexed log is plain (the format indexes only uncompressed files): "
                                 "choose a name without .gz",
                                 out_path));
  }
  LogReader reader(in_path);
  LogWriter writer(out_path, LogWriteMode::kAtomic);
  std::vector<std::uint64_t> offsets;
  LogMessage message;
  while (reader.next(message)) {
    offsets.push_back(writer.bytesWritten());
    writer.write(message);
  }
  const std::uint64_t n = offsets.size();
  if (n * 8 + 8 + kIndexTrailerSize > static_cast<std::uint64_t>(kMaxLogPayloadSize)) {
    throw std::runtime_error(
        fmt::format("{}: {} messages are more than an index can hold ({})", in_path, n, (kMaxLogPayloadSize - 15) / 8));
  }
  LogMessage index;
  index.timestamp_ns = 0;
  index.type = static_cast<std::int32_t>(LogMessageType::kIndex);
  index.payload.resize(static_cast<std::size_t>(n * 8 + 8 + kIndexTrailerSize));
  char* p = index.payload.data();
  for (std::uint64_t o : offsets) {
    storeBe64(p, o);
    p += 8;
  }
  storeBe64(p, n * 8 + kIndexOverhead);
  std::memcpy(p + 8, kIndexTrailer, kIndexTrailerSize);
  writer.write(index);
  writer.close();
}

}  // namespace ssl
