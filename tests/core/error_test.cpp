#include "ssltool/core/error.hpp"

#include <string>

#include <catch2/catch.hpp>

namespace ssl {

TEST_CASE("shownValue keeps a short clean value as it is", "[core][error]") {
  CHECK(shownValue("") == "");
  CHECK(shownValue("fast") == "fast");
  CHECK(shownValue("0,1.5") == "0,1.5");
  CHECK(shownValue("Δθ über") == "Δθ über");  // valid UTF-8 stays
  CHECK(quotedValue("nan,0") == "'nan,0'");
}

TEST_CASE("shownValue escapes control bytes and bytes that are not UTF-8", "[core][error]") {
  CHECK(shownValue(std::string("a\nb\tc\x7f", 6)) == "a\\x0ab\\x09c\\x7f");
  CHECK(shownValue(std::string("a\0b", 3)) == "a\\x00b");
  CHECK(shownValue("\xff") == "\\xff");                  // never a UTF-8 byte
  CHECK(shownValue("\xc3") == "\\xc3");                  // a lead byte with nothing after it
  CHECK(shownValue("\xc0\xaf") == "\\xc0\\xaf");         // an overlong '/'
  CHECK(shownValue("\xed\xa0\x80") == "\\xed\\xa0\\x80");  // a surrogate, U+D800
  CHECK(shownValue("\xf4\x90\x80\x80") == "\\xf4\\x90\\x80\\x80");  // above U+10FFFF
  CHECK(shownValue("\xe2\x82") == "\\xe2\\x82");        // a sequence cut short
  CHECK(shownValue("x\xe2\x82\xacy") == "x\xe2\x82\xacy");  // the euro sign, whole
  // Escaping what is already escaped changes nothing: main escapes the whole line again.
  const std::string once = shownValue("a\x01\xff");
  CHECK(shownValue(once) == once);
}

TEST_CASE("shownValue cuts a long value and says how long it was", "[core][error]") {
  const std::string big(10 * 1024 * 1024, 'A');
  const std::string shown = shownValue(big);
  CHECK(shown == std::string(kShownValueChars, 'A') + "…(10485760 bytes)");
  CHECK(quotedValue(big) == "'" + std::string(kShownValueChars, 'A') + "'…(10485760 bytes)");
  // Exactly the limit is not cut; one more character is.
  CHECK(shownValue(std::string(kShownValueChars, 'b')) == std::string(kShownValueChars, 'b'));
  CHECK(shownValue(std::string(kShownValueChars + 1, 'b')) == std::string(kShownValueChars, 'b') + "…(81 bytes)");
  // An escape counts as its four characters and is never split; a UTF-8 character is never split.
  CHECK(shownValue("abc\x01", 5) == "abc…(4 bytes)");
  CHECK(shownValue("abcdé", 4) == "abcd…(6 bytes)");
  CHECK(shownValue("ééééé", 3) == "ééé…(10 bytes)");
  // Another limit, as main uses for a whole line.
  CHECK(shownValue(std::string(500, 'z'), 400) == std::string(400, 'z') + "…(500 bytes)");
}

}  // namespace ssl
