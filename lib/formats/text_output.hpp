// Text output of a subcommand: a file written atomically, standard output, or a string in memory.
//
// A file appears whole at its path on commit(), or not at all (core/atomic_file.hpp): destroyed
// without commit() (an exception, bad input found half-way), it leaves the path as it was.
// Standard output cannot be taken back: what was written before a failure stays written. Writes
// are buffered (64 KiB) and reach the destination on commit() at the latest; a write of 64 KiB or
// more into an empty buffer goes to the destination as it is, without a copy.
#pragma once

#include <memory>
#include <string>
#include <string_view>

namespace ssl {

class AtomicFile;

class TextOutput {
 public:
  /// The file `path`, written atomically ("-" is a file named "-").
  /// @throws std::runtime_error naming the path when its temporary cannot be created.
  static TextOutput file(const std::string& path);
  /// Standard output for "-", else file(path): what every --output option means.
  /// @throws std::runtime_error as file().
  static TextOutput fileOrStdout(const std::string& path);
  /// A string, read back with text(): for callers that return the text, and for tests.
  static TextOutput memory();

  TextOutput(TextOutput&&) noexcept;
  TextOutput& operator=(TextOutput&&) noexcept;
  ~TextOutput();

  /// Appends `data`. @throws std::runtime_error on a write error ("<path>: write failed: <reason>",
  /// "stdout: write failed: <reason>").
  void write(std::string_view data);
  /// Writes what is buffered; a file is then renamed into place, standard output flushed.
  /// @pre not committed yet. @throws std::runtime_error on failure (a file's path is left as it was).
  void commit();

  bool toStdout() const { return kind_ == Kind::kStdout; }
  /// What was written so far. @pre made by memory().
  const std::string& text() const;

 private:
  enum class Kind { kFile, kStdout, kMemory };
  explicit TextOutput(Kind kind);
  void flush();
  void flush(std::string_view data);  ///< writes `data` to the file or stdout, unbuffered

  Kind kind_;
  std::unique_ptr<AtomicFile> file_;  // kFile
  std::string buffer_;                // kFile, kStdout: not yet written; kMemory: everything
  bool committed_ = false;
};

}  // namespace ssl
