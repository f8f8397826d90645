// What the fuzz targets share: the input as a file without touching the disk (for readers that take
// a path), a protobuf message's decode-and-round-trip, and the one way a target reports a broken
// invariant (an abort, which libFuzzer records as a crash with its input).
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "ssltool/protocol/parse_message.hpp"

namespace ssl::fuzz {

/// Aborts with `what` on stderr when `ok` is false: an invariant of the code under test is broken.
inline void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

/// The fuzzer's bytes as text.
inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// The input as a file: a memfd, opened by its /proc path (which contains '/', so that readers
/// taking "a name or a path" take it as a path).
class MemoryFile {
 public:
  MemoryFile(const std::uint8_t* data, std::size_t size) : fd_(::memfd_create("fuzz_input", 0)) {
    std::size_t done = 0;
    while (fd_ >= 0 && done < size) {
      const ssize_t n = ::write(fd_, data + done, size - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
  }
  ~MemoryFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  bool ok() const { return fd_ >= 0; }
  std::string path() const { return "/proc/self/fd/" + std::to_string(fd_); }

 private:
  int fd_;
};

/// Decodes `bytes` as `Message` the way our receivers do (ssl::parseWhole), and where it decodes,
/// checks the round trip: what it serializes to parses back and serializes to the same bytes.
/// Also parses partially (a message with missing required fields, as a lenient reader would).
template <typename Message>
void decodeRoundTrip(std::string_view bytes) {
  Message message;
  if (parseWhole(message, bytes)) {
    std::string once;
    require(message.SerializeToString(&once), "a parsed message serializes");
    Message back;
    require(parseWhole(back, once), "a serialized message parses back");
    std::string twice;
    require(back.SerializeToString(&twice) && twice == once, "parse(serialize(m)) serializes to the same bytes");
  }
  Message partial;
  (void)partial.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size()));  // -max_len keeps it small
}

}  // namespace ssl::fuzz
