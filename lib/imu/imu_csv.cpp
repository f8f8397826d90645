#include "ssltool/imu/imu_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>

#include <fmt/format.h>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/formats/csv_writer.hpp"

namespace ssl {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum Column : std::size_t { kTime, kRobotId, kImuYaw, kVisionYaw, kColumnCount };
constexpr std::array<std::string_view, kColumnCount> kColumnNames = {"t", "robot_id", "imu_yaw", "vision_yaw"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::string joinColumns(std::span<const Column> columns) {
  std::string out;
  for (Column c : columns) {
    if (!out.empty()) out += ',';
    out += kColumnNames[c];
  }
  return out;
}

/// A table of rows with one field per wanted column, each with its line number.
struct Row {
  std::size_t line;
  std::array<std::string_view, kColumnCount> field;
};

class CsvReader {
 public:
  CsvReader(std::string_view text, std::string_view label, std::span<const Column> wanted)
      : label_(label), wanted_(wanted.begin(), wanted.end()) {
    std::size_t line_no = 0, start = 0;
    bool have_header = false;
    std::array<std::size_t, kColumnCount> position{};
    std::size_t width = 0;
    while (start <= text.size()) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      const std::string_view line = text.substr(start, end - start);
      start = end + 1;
      ++line_no;
      if (trim(line).empty()) continue;
      const std::vector<std::string_view> fields = splitFields(line);
      if (!have_header) {
        readHeader(fields, line_no, position);
        width = fields.size();
        have_header = true;
        continue;
      }
      if (fields.size() != width) {
        fail(line_no, fmt::format("expected {} fields ({}), got {}", width, joinColumns(wanted_), fields.size()));
      }
      Row row{line_no, {}};
      for (Column c : wanted_) row.field[c] = fields[position[c]];
      rows_.push_back(row);
    }
    if (!have_header) {
      fail(line_no == 0 ? 1 : line_no, fmt::format("missing header, expected {}", joinColumns(wanted_)));
    }
  }

  const std::vector<Row>& rows() const { return rows_; }

  [[noreturn]] void fail(std::size_t line, std::string_view message) const {
    throw InputError(fmt::format("{}: line {}: {}", label_, line, message));
  }
  [[noreturn]] void fail(const Row& row, Column c, std::string_view rule) const {
    fail(row.line, fmt::format("{}: {}, got {}", kColumnNames[c], rule, quotedValue(row.field[c])));
  }

  /// A finite number within the bounds of its column (core/bounds.hpp): a time stamp or an angle.
  double number(const Row& row, Column c) const {
    const std::string_view text = row.field[c];
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) fail(row, c, "expected a number");
    if (!std::isfinite(value)) fail(row, c, "expected a finite number");
    const bool time = c == kTime;
    const Range range = time ? Range{-kMaxTimestamp_s, kMaxTimestamp_s} : kAngleRange_rad;
    if (!range.contains(value)) {
      fail(row.line, fmt::format("{}: {}", kColumnNames[c], rangeMessage(value, range, time ? "s" : "rad")));
    }
    return value;
  }

  /// NaN for an empty field.
  double optionalNumber(const Row& row, Column c) const { return row.field[c].empty() ? kNaN : number(row, c); }

  int robotId(const Row& row) const {
    const std::string_view text = row.field[kRobotId];
    long long value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || value < 0 ||
        value > std::numeric_limits<int>::max()) {
      fail(row, kRobotId, "expected a non-negative integer");
    }
    return static_cast<int>(value);
  }

  /// Checks that `t_s` of robot `id` is after that robot's previous time.
  void checkOrder(const Row& row, int id, double t_s) {
    const auto [it, inserted] = last_.try_emplace(id, Previous{t_s, row.line});
    if (inserted) return;
    if (!(t_s > it->second.t_s)) {
      fail(row, kTime,
           fmt::format("expected a time after {} (the previous of robot {}, line {})", it->second.t_s, id,
                       it->second.line));
    }
    it->second = {t_s, row.line};
  }

 private:
  void readHeader(const std::vector<std::string_view>& fields, std::size_t line_no,
                  std::array<std::size_t, kColumnCount>& position) const {
    std::array<bool, kColumnCount> found{};
    for (std::size_t i = 0; i < fields.size(); ++i) {
      bool known = false;
      for (Column c : wanted_) {
        if (fields[i] != kColumnNames[c]) continue;
        if (found[c]) fail(line_no, fmt::format("column {} appears twice", quotedValue(fields[i])));
        found[c] = true;
        position[c] = i;
        known = true;
      }
      if (!known) {
        fail(line_no, fmt::format("unknown column {}, expected {}", quotedValue(fields[i]), joinColumns(wanted_)));
      }
    }
    for (Column c : wanted_) {
      if (!found[c]) fail(line_no, fmt::format("missing column '{}', expected {}", kColumnNames[c], joinColumns(wanted_)));
    }
  }

  struct Previous {
    double t_s;
    std::size_t line;
  };
  std::string_view label_;
  std::vector<Column> wanted_;
  std::vector<Row> rows_;
  std::map<int, Previous> last_;
};

}  // namespace

std::vector<YawSample> parseYawCsv(std::string_view text, std::string_view label) {
  constexpr std::array<Column, 4> kWanted = {kTime, kRobotId, kImuYaw, kVisionYaw};
  CsvReader reader(text, label, kWanted);
  std::vector<YawSample> out;
  out.reserve(reader.rows().size());
  for (const Row& row : reader.rows()) {
    const double t_s = reader.number(row, kTime);
    const int id = reader.robotId(row);
    const double imu = reader.number(row, kImuYaw);
    const double vision = reader.optionalNumber(row, kVisionYaw);
    reader.checkOrder(row, id, t_s);
    out.push_back({t_s, id, imu, vision, !std::isnan(vision)});
  }
  return out;
}

std::vector<ImuSample> parseImuCsv(std::string_view text, std::string_view label) {
  constexpr std::array<Column, 3> kWanted = {kTime, kRobotId, kImuYaw};
  CsvReader reader(text, label, kWanted);
  std::vector<ImuSample> out;
  out.reserve(reader.rows().size());
  for (const Row& row : reader.rows()) {
    const double t_s = reader.number(row, kTime);
    const int id = reader.robotId(row);
    const double imu = reader.number(row, kImuYaw);
    reader.checkOrder(row, id, t_s);
    out.push_back({t_s, id, imu});
  }
  return out;
}

std::vector<VisionSample> parseVisionCsv(std::string_view text, std::string_view label) {
  constexpr std::array<Column, 3> kWanted = {kTime, kRobotId, kVisionYaw};
  CsvReader reader(text, label, kWanted);
  std::vector<VisionSample> out;
  out.reserve(reader.rows().size());
  for (const Row& row : reader.rows()) {
    const double t_s = reader.number(row, kTime);
    const int id = reader.robotId(row);
    const double vision = reader.optionalNumber(row, kVisionYaw);
    reader.checkOrder(row, id, t_s);
    out.push_back({t_s, id, vision, !std::isnan(vision)});
  }
  return out;
}

void writeYawCsv(const std::string& path, std::span<const YawSample> samples) {
  CsvWriter csv(TextOutput::file(path),
                {{"t", "{:.6f}"}, {"robot_id"}, {"imu_yaw", "{:.9f}"}, {"vision_yaw", "{:.9f}"}});
  for (const YawSample& s : samples) {
    csv.row(s.t_s, s.robot_id, s.imu_yaw_rad, s.vision_seen ? std::optional<double>(s.vision_yaw_rad) : std::nullopt);
  }
  csv.commit();
}

}  // namespace ssl
