// Atomic file output: a file appears whole at its path, or not at all (ccache's AtomicFile).
//
// Every file the tools write goes through AtomicFile: it writes a temporary beside the destination
// and renames it over the destination on commit(). Destroyed without commit() (an exception, bad
// input found half-way), it removes the temporary, so a failed run never leaves half a file.
// Several files that belong together (a heatmap's PNG, SVG, CSV and JSON) are committed with
// commitTogether(): all of them appear, or none.
//
// What is at the destination decides how (issue #15, point 1); nothing that is not a regular file is
// ever replaced:
// - nothing, or a regular file: the temporary and the rename, as above;
// - a symbolic link: the same, at the file the link resolves to, so the link stays a link;
// - a character or block device or a FIFO (/dev/null, a terminal, a pipe to another program): written
//   through, in place, as a shell's `>` would; there is no atomicity to have there, and write() as
//   well as commit() report every failure (a full device is an error);
// - a directory, a socket, a dangling link: refused before anything is written.
//
// Signals (issue #15, point 1; ccache's SignalHandler): a process killed by SIGINT or SIGTERM runs
// no destructor, so every live temporary is also listed in a small registry, and
// removeLiveTemporaries() unlinks what it lists. cli/main.cpp's handler calls it, then lets the
// signal kill the process with its default action. The registry is the one piece of process-wide
// state of the library: a signal handler can reach nothing else. It holds kLiveTemporarySlots paths
// of up to kLiveTemporaryPathBytes - 1 bytes; a temporary beyond them is still removed by its
// destructor, only not by a signal. It is lock-free (atomic slot states, paths copied into the slots),
// so it may be used from several threads and read by a handler on any of them.
#pragma once

#include <cstddef>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>

namespace ssl {

/// How many temporaries (and destinations of a commitTogether in progress) a signal can remove.
inline constexpr std::size_t kLiveTemporarySlots = 64;
/// The longest path the registry holds, its terminating NUL included (Linux's PATH_MAX).
inline constexpr std::size_t kLiveTemporaryPathBytes = 4096;

class AtomicFile {
 public:
  /// Opens a temporary next to `path`, or next to the file a link at `path` resolves to (same
  /// directory, so the rename stays on one filesystem); opens a device or FIFO at `path` itself.
  /// @throws std::runtime_error when the temporary cannot be created (missing directory, no right),
  ///         or `path` is a directory, a socket or a dangling link.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends `data`. @throws std::runtime_error on a write error.
  void write(std::string_view data);
  /// Flushes, closes and renames the temporary onto the destination.
  /// @throws std::runtime_error on failure; the destination is then left as it was.
  void commit();

  const std::string& path() const { return path_; }
  /// True when the destination is a device or a FIFO, written in place.
  bool writesThrough() const { return tmp_path_.empty(); }

 private:
  friend void commitTogether(std::span<AtomicFile* const> files);
  /// Sets the file's mode, flushes and closes it. @throws std::runtime_error on a write error.
  void close();
  /// Renames the closed temporary onto the destination. @throws std::runtime_error on failure.
  void rename();

  std::string path_;       ///< as given, for messages
  std::string tmp_path_;   ///< the temporary; empty when writing through
  std::string final_path_; ///< where the temporary is renamed to: path_, or the link's target
  std::FILE* file_ = nullptr;
  bool committed_ = false;
  int live_slot_ = -1;     ///< the registry slot naming tmp_path_, -1: none
};

/// Commits `files` (distinct, none committed yet) together. Each is flushed and closed first: a
/// failure there leaves every destination as it was. Then each temporary is renamed in turn; a
/// rename that fails removes the destinations renamed before it in this call, and a signal during
/// the renames removes them too (their destinations are in the registry meanwhile), so none of the
/// files is left without the others; a file they replaced is then gone as well. Files written
/// through (devices, FIFOs) have nothing to take back. One file is commit().
/// @throws std::runtime_error naming the file that failed; the others' temporaries are removed by
///         their destructors.
void commitTogether(std::span<AtomicFile* const> files);

/// Writes `data` to `path` atomically. @throws std::runtime_error naming the path on failure.
void writeFileAtomic(const std::string& path, std::string_view data);

/// Unlinks every path in the registry: the live temporaries, and the destinations of a
/// commitTogether in progress. Async-signal-safe (atomics and unlink only): for a signal handler,
/// which then ends the process; the slots stay as they are.
void removeLiveTemporaries() noexcept;

/// How many paths the registry holds now (for tests: 0 when no AtomicFile is open).
std::size_t liveTemporaryCount() noexcept;

}  // namespace ssl
