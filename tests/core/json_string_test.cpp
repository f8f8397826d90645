#include "ssltool/core/json_string.hpp"

#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace ssl {
namespace {

std::string asJson(std::string_view text) {
  std::string out;
  appendJsonString(out, text);
  return out;
}

}  // namespace

TEST_CASE("appendJsonString writes what nlohmann's dump() writes for valid UTF-8", "[core][json]") {
  // Quotes, backslashes, the short escapes, other control characters as \u00xx, DEL and non-ASCII
  // as they are.
  const std::string all_controls = [] {
    std::string s;
    for (char c = 1; c < 0x20; ++c) s += c;
    return s;
  }();
  for (const std::string& text : {std::string(""), std::string("plain"), std::string("a \"quoted\" \\ path"),
                                 all_controls, std::string("\x7f"), std::string("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\x80"),
                                 std::string("nul \0 inside", 12)}) {
    CAPTURE(text);
    CHECK(asJson(text) == nlohmann::json(text).dump());
  }
  CHECK(asJson("line\n\ttab\x01") == "\"line\\n\\ttab\\u0001\"");
}

TEST_CASE("appendJsonString replaces each ill-formed UTF-8 byte with U+FFFD", "[core][json]") {
  const std::string fffd = "\xEF\xBF\xBD";
  CHECK(asJson("a\xff" "b") == "\"a" + fffd + "b\"");
  CHECK(asJson("\xe2\x82") == "\"" + fffd + fffd + "\"");  // a sequence cut short: each of its bytes
  CHECK(asJson("\xc0\xaf") == "\"" + fffd + fffd + "\"");  // an overlong '/'
  // The result is valid JSON and UTF-8: nlohmann reads it back.
  CHECK(nlohmann::json::parse(asJson("got '\xf5\x80'\n")).get<std::string>() == "got '" + fffd + fffd + "'\n");
}

TEST_CASE("firstInvalidUtf8 finds the first ill-formed sequence", "[core][json]") {
  CHECK(firstInvalidUtf8("") == std::string_view::npos);
  CHECK(firstInvalidUtf8("ascii only, longer than eight bytes") == std::string_view::npos);
  CHECK(firstInvalidUtf8("\xc3\xa9\xe2\x82\xac\xf0\x9f\x9a\x80\xf4\x8f\xbf\xbf") == std::string_view::npos);  // é € 🚀 U+10FFFF
  CHECK(firstInvalidUtf8("12345678\xff") == 8);           // after the eight-byte fast path
  CHECK(firstInvalidUtf8("ab\x80") == 2);                 // a continuation byte first
  CHECK(firstInvalidUtf8("ab\xc1\xbf") == 2);             // an overlong two-byte form
  CHECK(firstInvalidUtf8("\xe0\x9f\xbf") == 0);           // an overlong three-byte form
  CHECK(firstInvalidUtf8("x\xed\xa0\x80") == 1);          // a surrogate, U+D800
  CHECK(firstInvalidUtf8("\xf4\x90\x80\x80") == 0);       // above U+10FFFF
  CHECK(firstInvalidUtf8("\xf0\x9f\x9a") == 0);           // cut short at the end
  CHECK(firstInvalidUtf8("\xe2\x28\xa1") == 0);           // a second byte that is no continuation
}

}  // namespace ssl
