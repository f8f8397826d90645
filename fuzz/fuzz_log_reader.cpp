// libFuzzer target: any bytes as an SSL log file (plain or gzip) through the reader, the index,
// seeking and the summary that decodes every payload. Must end with messages, InputError or
// LogDamageError: never a crash, a leak, undefined behaviour or a hang.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/logfile/log_summary.hpp"
#include "ssltool/logfile/ssl_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const ssl::fuzz::MemoryFile file(data, size);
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
