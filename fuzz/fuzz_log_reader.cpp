// libFuzzer target: any bytes as an SSL log file (plain or gzip) through the reader, the index,
// seeking and the summary that decodes every payload. Must end with messages, InputError or
// LogDamageError: never a crash, a leak, undefined behaviour or a hang.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "ssltool/core/error.hpp"
#include "ssltool/logfile/log_summary.hpp"
#include "ssltool/logfile/ssl_log.hpp"

namespace {

// The input as a file without touching the disk: a memfd, opened by its /proc path.
class MemoryFile {
 public:
  MemoryFile(const std::uint8_t* data, std::size_t size) : fd_(::memfd_create("fuzz_log", 0)) {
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  MemoryFile file(data, size);
  if (!file.ok()) return 0;
  try {
    ssl::LogReader reader(file.path());
    ssl::LogMessage message;
    std::int64_t last_ns = 0;
    try {
      while (reader.next(message)) last_ns = message.timestamp_ns;
    } catch (const ssl::LogDamageError&) {
    }
    try {
      reader.seekToTime(last_ns);
      while (reader.next(message)) {
      }
    } catch (const ssl::LogDamageError&) {
    }
    (void)ssl::summarizeLog(file.path());
  } catch (const ssl::InputError&) {
  }
  return 0;
}
