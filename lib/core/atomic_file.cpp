#include "ssltool/core/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <pthread.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ssl {
namespace {

std::runtime_error ioError(std::string_view what, const std::string& path) {
  return std::runtime_error(fmt::format("{}: {}: {}", path, what, std::strerror(errno)));
}

// ------------------------------------------------------------------------------------------------
// The registry of live temporaries (see the header): a slot is free, being filled by the thread that
// claimed it, or live; a signal handler reads only live slots, whose paths no thread writes.

enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };

struct LiveSlot {
  std::atomic<int> state{kFree};
  char path[kLiveTemporaryPathBytes];
};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only read lock-free atomics");

// Process-wide by necessity: the one thing a signal handler can reach (the header says why).
LiveSlot g_live[kLiveTemporarySlots];

/// Lists `path` in the registry: its slot, or -1 when the path is too long or every slot is taken.
int registerLive(const std::string& path) noexcept {
  if (path.size() >= kLiveTemporaryPathBytes) return -1;
  for (std::size_t i = 0; i < kLiveTemporarySlots; ++i) {
    int expected = kFree;
    if (g_live[i].state.compare_exchange_strong(expected, kFilling, std::memory_order_acquire)) {
      std::memcpy(g_live[i].path, path.c_str(), path.size() + 1);
      g_live[i].state.store(kLive, std::memory_order_release);
      return static_cast<int>(i);
    }
  }
  return -1;
}

void releaseLive(int& slot) noexcept {
  if (slot >= 0) g_live[slot].state.store(kFree, std::memory_order_release);
  slot = -1;
}

/// Blocks this thread's signals while it lives, so that no signal falls between the creation of a
/// temporary and its registration.
class SignalsBlocked {
 public:
  SignalsBlocked() {
    sigset_t all;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, &old_);
  }
  ~SignalsBlocked() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SignalsBlocked(const SignalsBlocked&) = delete;
  SignalsBlocked& operator=(const SignalsBlocked&) = delete;

 private:
  sigset_t old_;
};

}  // namespace

void removeLiveTemporaries() noexcept {
  for (LiveSlot& slot : g_live) {
    if (slot.state.load(std::memory_order_acquire) == kLive) ::unlink(slot.path);
  }
}

std::size_t liveTemporaryCount() noexcept {
  std::size_t n = 0;
  for (const LiveSlot& slot : g_live) n += slot.state.load(std::memory_order_acquire) == kLive ? 1 : 0;
  return n;
}

// ------------------------------------------------------------------------------------------------

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), final_path_(path_) {
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    // Replace the file the link names, never the link.
    char* resolved = ::realpath(path_.c_str(), nullptr);
    if (resolved == nullptr) {
      throw ioError("is a symbolic link that resolves to no file", path_);
    }
    final_path_ = resolved;
    std::free(resolved);
  }
  if (::stat(final_path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) || S_ISFIFO(st.st_mode)) {
      file_ = std::fopen(final_path_.c_str(), "wb");  // in place, as a shell's `>`
      if (file_ == nullptr) {
        throw ioError("cannot open file", path_);
      }
      return;
    }
    errno = S_ISDIR(st.st_mode) ? EISDIR : EINVAL;
    throw ioError("cannot write there (not a regular file)", path_);
  }
  std::string pattern = final_path_ + ".tmp.XXXXXX";
  int fd = -1;
  {
    const SignalsBlocked blocked;
    fd = ::mkstemp(pattern.data());
    if (fd >= 0) live_slot_ = registerLive(pattern);
  }
  if (fd < 0) {
    throw ioError("cannot create file", path_);
  }
  tmp_path_ = pattern;
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    ::close(fd);
    ::unlink(tmp_path_.c_str());
    releaseLive(live_slot_);
    throw ioError("cannot open file", path_);
  }
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
  if (!committed_ && !tmp_path_.empty()) {
    ::unlink(tmp_path_.c_str());
  }
  releaseLive(live_slot_);  // after the unlink: a signal in between unlinks nothing
}

void AtomicFile::write(std::string_view data) {
  if (file_ == nullptr || std::fwrite(data.data(), 1, data.size(), file_) != data.size()) {
    throw ioError("write failed", path_);
  }
}

void AtomicFile::close() {
  if (file_ == nullptr) {
    throw std::runtime_error(fmt::format("{}: commit of a closed file", path_));
  }
  if (!writesThrough()) {
    // mkstemp creates 0600; a result file should be readable like any other the user writes.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(::fileno(file_), 0666 & ~mask);
  }
  const bool flushed = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) {
    throw ioError("write failed", path_);
  }
}

void AtomicFile::rename() {
  if (!writesThrough() && std::rename(tmp_path_.c_str(), final_path_.c_str()) != 0) {
    throw ioError("cannot rename into place", path_);
  }
  committed_ = true;
  releaseLive(live_slot_);  // after the rename: a signal in between unlinks a name that is gone
}

void AtomicFile::commit() {
  close();
  rename();
}

void commitTogether(std::span<AtomicFile* const> files) {
  if (files.size() == 1) {
    files[0]->commit();
    return;
  }
  for (AtomicFile* file : files) file->close();
  // The destinations renamed so far, each in the registry until all are in place.
  struct Renamed {
    const AtomicFile* file;
    int slot;
  };
  std::vector<Renamed> renamed;
  renamed.reserve(files.size());
  const auto release = [&renamed](bool remove) {
    for (Renamed& r : renamed) {
      if (remove) ::unlink(r.file->final_path_.c_str());
      releaseLive(r.slot);
    }
  };
  for (AtomicFile* file : files) {
    if (file->writesThrough()) {
      file->rename();  // nothing to rename, nothing to take back
      continue;
    }
    // Listed before the rename: a signal in between removes the destination too, not half the set.
    renamed.push_back({file, registerLive(file->final_path_)});
    try {
      file->rename();
    } catch (...) {
      releaseLive(renamed.back().slot);  // its destination is as it was: keep it
      renamed.pop_back();
      release(true);
      throw;
    }
  }
  release(false);
}

void writeFileAtomic(const std::string& path, std::string_view data) {
  AtomicFile file(path);
  file.write(data);
  file.commit();
}

}  // namespace ssl
