// CSV output: a header line naming the columns, then one row a record, cells separated by ',' and
// rows ended by '\n' (no '\r', no quoting, no trailing separator). Every CSV file ssltool writes
// goes through CsvWriter: the possession timeline, the heatmap cells, the dribbler states and the
// IMU calibration logs.
//
// Each column keeps its own number formatting, a fmt format string of one argument ("{:.4f}",
// "{:.9e}"; "{}" by default: the shortest text that reads back as the same number); a missing
// value (std::nullopt) is an empty cell. Cells are numbers and plain words: a cell or a column
// name holding ',', '"', '\r' or '\n' is a programmer error (SSL_DEMAND), since it would need
// quoting that ssltool's readers (imu/imu_csv.hpp) do not do.
//
// A column of format "{:.Nf}" (N a single digit) writes its floating-point values through
// core/json_number.hpp's appendFixed, the same text several times faster (the heatmap's 361,201
// rows of a 6 x 6 m map at 1 cm, issue #15 point 6). A file formatted in parts on several threads
// gives each part after the first a writer made with kNoHeader, and joins their texts in order.
#pragma once

#include <initializer_list>
#include <iterator>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/core/json_number.hpp"
#include "ssltool/formats/text_output.hpp"

namespace ssl {

/// A column; its strings are viewed, not copied: literals, or strings that outlive the writer.
struct CsvColumn {
  std::string_view name;          ///< the header cell
  std::string_view format = "{}";  ///< how the column's values are written (fmt syntax, one argument)
};

class CsvWriter {
 public:
  /// Whether the writer starts with the header line.
  enum class Header { kWrite, kNoHeader };

  /// Writes the header line to `out` (unless kNoHeader). @pre at least one column; names as the
  /// file comment says. @throws std::runtime_error on a write error.
  CsvWriter(TextOutput out, std::initializer_list<CsvColumn> columns, Header header = Header::kWrite);
  /// The same with columns known at run time (a pass field's parts, compute/heatmap_files.hpp).
  CsvWriter(TextOutput out, std::span<const CsvColumn> columns, Header header = Header::kWrite);

  /// Appends one row, cell k formatted by column k (an empty cell for std::nullopt).
  /// @pre one cell a column; each value formattable by its column's format (fmt::format_error
  /// otherwise). @throws std::runtime_error on a write error.
  template <typename... Cells>
  void row(const Cells&... cells) {
    SSL_DEMAND(sizeof...(Cells) == columns_.size());
    line_.clear();
    std::size_t k = 0;
    (appendCell(k++, cells), ...);
    endRow();
  }

  /// Appends one row of numbers, one a column (an empty cell for std::nullopt). @pre
  /// cells.size() = the columns'. @throws std::runtime_error on a write error.
  void rowOf(std::span<const std::optional<double>> cells) {
    SSL_DEMAND(cells.size() == columns_.size());
    line_.clear();
    for (std::size_t k = 0; k < cells.size(); ++k) appendCell(k, cells[k]);
    endRow();
  }

  /// @throws std::runtime_error as TextOutput::commit().
  void commit() { out_.commit(); }
  const TextOutput& output() const { return out_; }

 private:
  template <typename T>
  void appendCell(std::size_t k, const std::optional<T>& cell) {
    if (k > 0) line_ += ',';
    if (cell) formatCell(k, *cell);
  }
  template <typename T>
  void appendCell(std::size_t k, const T& cell) {
    if (k > 0) line_ += ',';
    formatCell(k, cell);
  }
  template <typename T>
  void formatCell(std::size_t k, const T& value) {
    if constexpr (std::is_floating_point_v<T>) {
      if (fixed_decimals_[k] >= 0) {  // digits and a point, nothing to check
        appendFixed(line_, static_cast<double>(value), fixed_decimals_[k]);
        return;
      }
    }
    const std::size_t start = line_.size();
    fmt::vformat_to(std::back_inserter(line_), columns_[k].format, fmt::make_format_args(value));
    SSL_DEMAND(isPlain(std::string_view(line_).substr(start)));
  }
  static bool isPlain(std::string_view text);
  void endRow();

  TextOutput out_;
  std::vector<CsvColumn> columns_;
  std::vector<int> fixed_decimals_;  ///< N of a column of format "{:.Nf}", else -1
  std::string line_;
};

}  // namespace ssl
