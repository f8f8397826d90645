#include "ssltool/core/json_text.hpp"

#include <string>

#include <fmt/format.h>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"

namespace ssl {

void checkJsonDepth(std::string_view text, std::string_view prefix) {
  int depth = 0;
  bool in_string = false, escaped = false;
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = i + 1;
    }
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        throw InputError(fmt::format("{}JSON nested deeper than {} levels (line {}, column {})", prefix, kMaxJsonDepth,
                                     line, i - line_start + 1));
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

nlohmann::json parseJsonText(std::string_view text, std::string_view prefix) {
  checkJsonDepth(text, prefix);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's message carries the line and column of the problem.
    throw InputError(fmt::format("{}not valid JSON: {}", prefix, shownJsonError(e.what())));
  } catch (const nlohmann::json::exception& e) {
    // out_of_range.406: a number too large for a double (1e999), which would be infinite.
    throw InputError(fmt::format("{}not a finite number: {}", prefix, shownJsonError(e.what())));
  }
}

}  // namespace ssl
