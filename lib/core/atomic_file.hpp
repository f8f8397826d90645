// Atomic file output: a file appears whole at its path, or not at all (ccache's AtomicFile).
//
// Every file the tools write goes through AtomicFile: it writes a temporary beside the destination
// and renames it over the destination on commit(). Destroyed without commit() (an exception, bad
// input found half-way), it removes the temporary, so a failed run never leaves half a file.
//
// What is at the destination decides how (issue #15, point 1); nothing that is not a regular file is
// ever replaced:
// - nothing, or a regular file: the temporary and the rename, as above;
// - a symbolic link: the same, at the file the link resolves to, so the link stays a link;
// - a character or block device or a FIFO (/dev/null, a terminal, a pipe to another program): written
//   through, in place, as a shell's `>` would; there is no atomicity to have there, and write() as
//   well as commit() report every failure (a full device is an error);
// - a directory, a socket, a dangling link: refused before anything is written.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace ssl {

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
  std::string path_;       ///< as given, for messages
  std::string tmp_path_;   ///< the temporary; empty when writing through
  std::string final_path_; ///< where the temporary is renamed to: path_, or the link's target
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

/// Writes `data` to `path` atomically. @throws std::runtime_error naming the path on failure.
void writeFileAtomic(const std::string& path, std::string_view data);

}  // namespace ssl
