#include "ssltool/formats/json_lines.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ssltool/formats/text_input.hpp"

namespace ssl {

void forEachJsonLine(std::string_view text, std::string_view source,
                     const std::function<void(const JsonLine&)>& on_line) {
  JsonLine line;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    line.text = text.substr(pos, end - pos);
    pos = end + 1;
    ++line.number;
    if (!line.text.empty() && line.text.back() == '\r') line.text.remove_suffix(1);
    if (line.text.find_first_not_of(" \t") == std::string_view::npos) continue;  // blank lines carry nothing
    line.label = fmt::format("{}: line {}: ", source, line.number);
    on_line(line);
  }
}

void readJsonLines(std::string_view option, const std::string& path,
                   const std::function<void(const JsonLine&)>& on_line) {
  const std::string text = readTextInput(option, path);
  forEachJsonLine(text, fmt::format("{} {}", option, path), on_line);
}

JsonLinesWriter::JsonLinesWriter(const std::string& path) : out_(TextOutput::fileOrStdout(path)) {}
JsonLinesWriter::JsonLinesWriter(TextOutput out) : out_(std::move(out)) {}

void JsonLinesWriter::write(const nlohmann::json& value) {
  std::string line = value.dump();
  line += '\n';
  out_.write(line);
}

}  // namespace ssl
