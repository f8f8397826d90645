// Atomic file output: a file appears whole at its path, or not at all (ccache's AtomicFile).
//
// Every file the tools write goes through AtomicFile: it writes a temporary beside the destination
// and renames it over the destination on commit(). Destroyed without commit() (an exception, bad
// input found half-way), it removes the temporary, so a failed run never leaves half a file.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace ssl {

class AtomicFile {
 public:
  /// Opens a temporary next to `path` (same directory, so the rename stays on one filesystem).
  /// @throws std::runtime_error when the temporary cannot be created (missing directory, no right).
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

 private:
  std::string path_;
  std::string tmp_path_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

/// Writes `data` to `path` atomically. @throws std::runtime_error naming the path on failure.
void writeFileAtomic(const std::string& path, std::string_view data);

}  // namespace ssl
