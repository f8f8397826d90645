// JSON Lines (https://jsonlines.org): one JSON value a line, the batch format of every subcommand
// (predict --input/--output, possession --input/--output, log export).
//
// Reading: the input is split at '\n'; a '\r' before it is dropped (CRLF files), and blank lines
// (nothing but spaces and tabs) are skipped but counted, so that line numbers are those an editor
// shows. The reader does not parse: each caller parses its lines into its own schema and words its
// own errors, prefixed with the line's label. Writing: one compact JSON value and '\n' a line, to a
// file written atomically or to standard output (formats/text_output.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "ssltool/formats/text_output.hpp"

namespace ssl {

/// One non-blank line of a JSON Lines input.
struct JsonLine {
  std::size_t number = 0;  ///< in the input, from 1, blank lines counted
  std::string_view text;   ///< the line without its '\n' and a '\r' before it
  std::string label;       ///< "<source>: line <number>: ", the prefix of every message about it
};

/// Calls `on_line` for each non-blank line of `text`, in order; `source` names the input in the
/// labels ("--input states.jsonl"). What `on_line` throws propagates, the lines after it unread.
void forEachJsonLine(std::string_view text, std::string_view source,
                     const std::function<void(const JsonLine&)>& on_line);

/// forEachJsonLine over the file `path` (standard input for "-") given with `option`, the source
/// being "<option> <path>". The whole input is read first.
/// @throws InputError as readTextInput() (formats/text_input.hpp) when it cannot be read.
void readJsonLines(std::string_view option, const std::string& path,
                   const std::function<void(const JsonLine&)>& on_line);

/// Writes JSON Lines to a TextOutput.
class JsonLinesWriter {
 public:
  /// To `path` atomically (the file appears on commit()), or to standard output for "-".
  /// @throws std::runtime_error naming the path when the file cannot be created.
  explicit JsonLinesWriter(const std::string& path);
  explicit JsonLinesWriter(TextOutput out);

  /// Appends `value`, compact (nlohmann's dump()), and '\n'. @throws std::runtime_error on a write error.
  void write(const nlohmann::json& value);
  /// Appends `lines`: whole lines the caller wrote by hand, one compact JSON value and '\n' each
  /// (the fast writers of `log export`). @throws std::runtime_error on a write error.
  void writeLines(std::string_view lines) { out_.write(lines); }
  /// @throws std::runtime_error as TextOutput::commit().
  void commit() { out_.commit(); }
  const TextOutput& output() const { return out_; }

 private:
  TextOutput out_;
};

}  // namespace ssl
