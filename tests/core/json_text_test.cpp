// Tests of the bounded JSON parse (core/json_text.hpp): the depth check before the parser, which
// never prints the value, and the messages of invalid text.
#include "ssltool/core/json_text.hpp"

#include <string>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "support/input_error.hpp"

namespace ssl {
namespace {

std::string nested(int depth) { return std::string(static_cast<std::size_t>(depth), '[') + std::string(static_cast<std::size_t>(depth), ']'); }

using test::inputErrorOf;

}  // namespace

TEST_CASE("JSON nested up to 64 levels parses; deeper is refused before the parser", "[core][json]") {
  CHECK(parseJsonText(nested(64), "f: ").is_array());
  CHECK(inputErrorOf([] { parseJsonText(nested(65), "f: "); }) == "f: JSON nested deeper than 64 levels (line 1, column 65)");
  // 100,000 levels: nlohmann's parser would overflow the stack (it recurses a level at a time).
  CHECK(inputErrorOf([] { parseJsonText(nested(100000), "--params p.json: "); }) ==
        "--params p.json: JSON nested deeper than 64 levels (line 1, column 65)");
  // Objects count as arrays do, and the position is that of the bracket past the limit.
  std::string objects = "\n";
  for (int i = 0; i < 65; ++i) objects += "{\"a\":";
  CHECK(inputErrorOf([&] { checkJsonDepth(objects, ""); }) == "JSON nested deeper than 64 levels (line 2, column 321)");
}

TEST_CASE("brackets inside strings do not nest, escaped quotes included", "[core][json]") {
  const std::string text = R"({"a": "[[[[\"{{{{", "b": [1]})";
  std::string deep = "\"" + std::string(200, '[') + "\"";
  CHECK_NOTHROW(checkJsonDepth(text, ""));
  CHECK(parseJsonText(text, "")["b"][0] == 1);
  CHECK(parseJsonText(deep, "").get<std::string>().size() == 200);
}

TEST_CASE("invalid JSON names the input, and nlohmann's message is cut", "[core][json]") {
  CHECK_THAT(inputErrorOf([] { parseJsonText("{\"a\": ", "line 3: "); }), Catch::StartsWith("line 3: not valid JSON: "));
  CHECK_THAT(inputErrorOf([] { parseJsonText("[1e999]", "f: "); }), Catch::StartsWith("f: not a finite number: "));
  // A long unterminated string is the parser's "last read" token: the message stays short.
  const std::string message = inputErrorOf([] { parseJsonText("\"" + std::string(100000, 'x'), "f: "); });
  CHECK_THAT(message, Catch::StartsWith("f: not valid JSON: "));
  CHECK(message.size() <= std::string("f: not valid JSON: ").size() + 4 * kShownValueChars);
}

}  // namespace ssl
