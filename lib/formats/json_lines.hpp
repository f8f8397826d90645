// JSON Lines (https://jsonlines.org): one JSON value a line, the batch format of every subcommand
// (predict --input/--output, possession --input/--output, log export).
//
// Reading streams, in bounded memory: JsonLinesReader reads its input in chunks (256 KiB) and fills
// a batch of lines at a time (at most JsonLinesLimits' lines and bytes, and one line more), so that
// an input of any length goes through in the memory of a few batches. The input is split at '\n';
// a '\r' before it is dropped (CRLF files), and blank lines (nothing but spaces and tabs) are
// skipped but counted, so that line numbers are those an editor shows. A line is UTF-8 and at most
// kMaxJsonLineBytes long (1 MiB, core/bounds.hpp); one that is not comes out as an error of its own
// (JsonLine::error), and the reader goes on at the next '\n'. The reader does not parse: each caller
// parses its lines into its own schema and words its own errors, which convertJsonLines prefixes
// with the line's label.
//
// convertJsonLines is the batch loop of predict and possession: the lines of a batch are converted
// in parallel (core/parallel_for.hpp), and the results consumed, and errors written, in input order.
// A line that cannot be converted refuses the run (an InputError naming its line; on standard output
// the lines before it are already written, a file output is not committed and so does not appear)
// or, with keep_going, becomes the record {"error": message, "line": N} and the run goes on.
//
// Writing: one compact JSON value and '\n' a line, to a file written atomically or to standard
// output (formats/text_output.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <exception>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/parallel_for.hpp"
#include "ssltool/formats/text_output.hpp"

namespace ssl {

class InputStream;

/// One non-blank line of a JSON Lines input.
struct JsonLine {
  std::size_t number = 0;  ///< in the input, from 1, blank lines counted
  std::string_view text;   ///< the line without its '\n' and a '\r' before it; empty when `error` is set
  std::string error;       ///< why the line cannot be read (too long, not UTF-8), without its label; or empty
};

/// How much a batch holds: it ends when it has `lines` lines or `bytes` bytes of input (blank lines
/// included), whichever comes first (one line may take it past `bytes`).
struct JsonLinesLimits {
  std::size_t lines = 4096;
  std::size_t bytes = std::size_t{4} << 20;  // 4 MiB
};

/// A batch of lines and the bytes they point into, filled by JsonLinesReader::read: a batch's lines
/// stay valid while the reader fills another one.
class JsonLinesBatch {
 public:
  std::span<const JsonLine> lines() const { return lines_; }

 private:
  friend class JsonLinesReader;
  std::unique_ptr<char[]> buffer_;  // made on the first read: limits.bytes + kMaxJsonLineBytes + a read chunk
  std::vector<JsonLine> lines_;
};

class JsonLinesReader {
 public:
  /// Streams the file `path` (standard input for "-") given with `option`; "<option> <path>"
  /// names it in the labels. @throws InputError as InputStream's constructor (text_input.hpp).
  JsonLinesReader(std::string_view option, const std::string& path, JsonLinesLimits limits = {});
  /// Streams `text` (a copy), named `source` in the labels (tests, and callers that have the text
  /// already).
  static JsonLinesReader fromText(std::string text, std::string source, JsonLinesLimits limits = {}) {
    return JsonLinesReader(Text{}, std::move(text), std::move(source), limits);
  }
  ~JsonLinesReader();
  JsonLinesReader(const JsonLinesReader&) = delete;
  JsonLinesReader& operator=(const JsonLinesReader&) = delete;

  /// Fills `batch` with the next lines, in input order (what it held before goes); false, and no
  /// lines, at the end of the input. An over-long line ends its batch, and the reader skips the
  /// rest of it (to the next '\n') in the next call. Not to be called from two threads at once.
  /// @throws InputError "<label>longer than 1048576 bytes and binary (a NUL byte)" when the rest of
  ///         an over-long line holds a NUL byte, which no text file does (/dev/zero, a binary
  ///         file); std::runtime_error as InputStream::read.
  bool read(JsonLinesBatch& batch);

  /// "<source>: line <number>: ", the prefix of every message about that line.
  std::string label(std::size_t number) const;
  const std::string& source() const { return source_; }

 private:
  struct Text {};
  JsonLinesReader(Text, std::string text, std::string source, JsonLinesLimits limits);
  std::size_t readSome(char* data, std::size_t size);
  void fill(JsonLinesBatch& batch);
  bool skipRestOfLine(char* buffer);

  std::string source_;
  JsonLinesLimits limits_;
  std::unique_ptr<InputStream> stream_;  // or, for the text constructor:
  std::string text_;                     // the text
  std::size_t text_read_ = 0;            // how much of it was read
  std::size_t capacity_ = 0;             // of a batch's buffer
  std::string carry_;       // bytes read past the last batch's last line: the next batch starts with them
  std::size_t begin_ = 0;   // in the batch being filled: the first byte not handed out yet
  std::size_t scan_ = 0;    // searched for '\n' up to here
  std::size_t end_ = 0;     // bytes in it
  bool eof_ = false;
  bool skipping_ = false;   // the rest of an over-long line comes next
  std::size_t number_ = 0;  // the last line's number
};

/// Writes JSON Lines to a TextOutput.
class JsonLinesWriter {
 public:
  /// To `path` atomically (the file appears on commit()), or to standard output for "-".
  /// @throws std::runtime_error naming the path when the file cannot be created.
  explicit JsonLinesWriter(const std::string& path);
  explicit JsonLinesWriter(TextOutput out);

  /// Appends `value`, compact (nlohmann's dump()), and '\n'. @throws std::runtime_error on a write error.
  void write(const nlohmann::json& value);
  /// Appends `line`, one JSON value written by the caller, and '\n'. @pre no '\n' in `line`.
  /// @throws std::runtime_error on a write error.
  void writeLine(std::string_view line);
  /// Appends the error record {"error": message, "line": number} (keys in nlohmann's order).
  void writeError(std::size_t number, std::string_view message);
  /// Appends `lines`: whole lines the caller wrote by hand, one compact JSON value and '\n' each
  /// (the fast writers of `log export`). @throws std::runtime_error on a write error.
  void writeLines(std::string_view lines) { out_.write(lines); }
  /// @throws std::runtime_error as TextOutput::commit().
  void commit() { out_.commit(); }
  const TextOutput& output() const { return out_; }

 private:
  TextOutput out_;
};

/// How convertJsonLines runs.
struct JsonLinesRun {
  int threads = 0;                 ///< OpenMP threads (0: all)
  bool keep_going = false;         ///< a bad line becomes an error record instead of refusing the run
  std::size_t lines_per_task = 16; ///< lines a task converts, one thread with one worker, before the next
};

/// What convertJsonLines read.
struct JsonLinesCount {
  std::size_t lines = 0;   ///< non-blank lines
  std::size_t errors = 0;  ///< of them, written as error records (keep_going)
};

/// The batch loop: for every line of `in`, `convert(worker, line)` (parallel, on run.threads
/// threads, run.lines_per_task lines a task; `worker` from `make_worker()`, one a task of a batch,
/// kept from batch to batch, for what is reused from line to line, e.g. a parser) returns an item,
/// or throws InputError with a message that this function prefixes with the line's label; then, in
/// input order and one at a time,
/// `consume(item)` for each item, and for each bad line (a JsonLine::error or an InputError) either
/// an error record in `out` (run.keep_going) or, after the lines before it, the InputError
/// "<label><message>". On standard output the lines before it are then already written (`out` is
/// committed first); a file output is left uncommitted. Other exceptions propagate (parallelFor's
/// rule: the lowest task's).
///
/// Two batches are in hand at a time: while one is converted, the one before it is consumed and the
/// one after it read, as tasks of the same parallelFor, so that reading and writing overlap the
/// work. `consume` may thus run beside conversions (never beside itself): it must touch nothing
/// `convert` touches.
/// @throws InputError as above and as JsonLinesReader::read(), in input order: the lines before a
///         reader's error are consumed first.
template <class MakeWorker, class Convert, class Consume>
JsonLinesCount convertJsonLines(JsonLinesReader& in, JsonLinesWriter& out, const JsonLinesRun& run,
                                MakeWorker&& make_worker, Convert&& convert, Consume&& consume) {
  using Worker = std::invoke_result_t<MakeWorker&>;
  using Item = std::invoke_result_t<Convert&, Worker&, const JsonLine&>;
  SSL_DEMAND(run.lines_per_task > 0);
  // A batch with what its lines became: the item or the error message of each, and its number.
  struct Slot {
    JsonLinesBatch batch;
    std::vector<std::optional<Item>> items;
    std::vector<std::string> errors;
    std::vector<std::size_t> numbers;
  };
  JsonLinesCount count;
  const auto consumeSlot = [&](Slot& slot) {
    for (std::size_t i = 0; i < slot.items.size(); ++i) {
      ++count.lines;
      if (slot.items[i]) {
        consume(*slot.items[i]);
        continue;
      }
      if (!run.keep_going) {
        if (out.output().toStdout()) out.commit();  // what is before the bad line is out
        throw InputError(slot.errors[i]);
      }
      ++count.errors;
      out.writeError(slot.numbers[i], slot.errors[i]);
    }
    slot.items.clear();
  };
  std::vector<std::optional<Worker>> workers;  // task k of every batch uses workers[k]
  const auto convertTask = [&](Slot& slot, std::size_t task) {
    std::optional<Worker>& made = workers[task];
    if (!made) made.emplace(make_worker());
    Worker& worker = *made;
    const std::span<const JsonLine> lines = slot.batch.lines();
    const std::size_t end = std::min(lines.size(), (task + 1) * run.lines_per_task);
    for (std::size_t i = task * run.lines_per_task; i < end; ++i) {
      const JsonLine& line = lines[i];
      if (!line.error.empty()) {
        slot.errors[i] = in.label(line.number) + line.error;
        continue;
      }
      try {
        slot.items[i].emplace(convert(worker, line));
      } catch (const InputError& e) {
        slot.errors[i] = in.label(line.number) + e.what();
      }
    }
  };
  std::array<Slot, 2> slots;
  std::size_t now = 0;  // the slot being converted; the other holds the batch before it, then after it
  bool more = in.read(slots[now].batch);
  std::exception_ptr read_error;
  while (more) {
    Slot& slot = slots[now];
    Slot& other = slots[1 - now];
    const std::size_t n = slot.batch.lines().size();
    slot.items.resize(n);
    slot.errors.assign(n, std::string());
    slot.numbers.resize(n);
    for (std::size_t i = 0; i < n; ++i) slot.numbers[i] = slot.batch.lines()[i].number;
    const std::size_t tasks = (n + run.lines_per_task - 1) / run.lines_per_task;
    if (workers.size() < tasks) workers.resize(tasks);  // before the tasks: they only use their own
    bool next = false;
    // Task 0 consumes the batch before (it refuses first, as it comes first); task 1 reads the next
    // batch into the slot that batch leaves (its items, not its lines, are what task 0 reads).
    parallelFor<1>(tasks + 2, run.threads, [&](std::size_t task) {
      if (task == 0) {
        consumeSlot(other);
      } else if (task == 1) {
        try {
          next = in.read(other.batch);
        } catch (...) {
          read_error = std::current_exception();  // after this batch is consumed
        }
      } else {
        convertTask(slot, task - 2);
      }
    });
    if (read_error) break;
    more = next;
    now = 1 - now;
  }
  consumeSlot(slots[read_error ? now : 1 - now]);  // the last batch converted
  if (read_error) std::rethrow_exception(read_error);
  return count;
}

}  // namespace ssl
