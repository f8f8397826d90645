// Tests of the generic parameter machinery (core/param_section.hpp, core/param_loader.hpp) on a
// section of the test's own: reading, overlaying, validating in passes and writing back, and the
// messages every module's keys share.
#include "ssltool/core/param_section.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/core/param_loader.hpp"
#include "support/input_error.hpp"

namespace ssl {
namespace {

using nlohmann::json;

struct Toy {
  double a = 0;           // [m], > 0, at most 10
  double b = 0;           // [-], finite, at most a, at least -5
  std::vector<double> l;  // [kg], each > 0, at most 100
};

constexpr ParamKey<Toy> kToyKeys[] = {
    {"toy.a", ParamRule::kPositive, Range{0, 10}, "m", "a length", &Toy::a},
    {"toy.b", ParamRule::kFinite, Range{-5, 5}, "", "a ratio", &Toy::b},
    {"toy.l", Range{0, 100}, "kg", "masses", &Toy::l},
};

void toyRelations(const Toy& t, std::string_view label) {
  if (t.b > t.a) failParam(label, "toy.b", "expected at most toy.a");
}

constexpr ParamSection<Toy> kToy{"toy", kToyKeys, "data/params/toy.json", R"({"a": 2, "b": 0.5, "l": [1, 3]})",
                                 &toyRelations};

std::string overlayError(const char* text) {
  return test::inputErrorOf([&] {
    Toy t = sectionDefaults(kToy);
    applySection(t, kToy, json::parse(text), "f.json", /*require_all=*/false);
    validateSection(t, kToy, "f.json");
  });
}

}  // namespace

TEST_CASE("a section's defaults are read whole and written back", "[core][params]") {
  const Toy t = sectionDefaults(kToy);
  CHECK(t.a == 2.0);
  CHECK(t.b == 0.5);
  CHECK(t.l == std::vector<double>{1.0, 3.0});
  CHECK(sectionToJson(t, kToy) == json::parse(kToy.defaults_json));
  CHECK(sectionKeyNames(kToy) == "a, b, l");
  CHECK(kToyKeys[2].name() == "l");
  CHECK(kToyKeys[0].spec().rule == "a positive number");
  CHECK(kToyKeys[2].spec().rule == "a non-empty list of positive numbers");
  CHECK(kToyKeys[0].spec().range.hi == 10.0);
}

TEST_CASE("every key's range is checked after its rule, naming the bound with its unit", "[core][params]") {
  // The rule's message comes first (a is positive), then the range's (at most 10 m).
  CHECK(overlayError(R"({"a": -1})") == "f.json: toy.a: expected a positive number, got -1");
  CHECK(overlayError(R"({"a": 1e200})") == "f.json: toy.a: expected at most 10 m, got 1e+200");
  CHECK(overlayError(R"({"a": 10})") == "(no error)");  // the ends are in
  CHECK(overlayError(R"({"b": -6})") == "f.json: toy.b: expected at least -5, got -6");
  CHECK(overlayError(R"({"l": [1, 101]})") == "f.json: toy.l[1]: expected at most 100 kg, got 101");
}

TEST_CASE("an overlay sets only the keys it names, with the shared messages", "[core][params]") {
  Toy t = sectionDefaults(kToy);
  applySection(t, kToy, json::parse(R"({"b": -1})"), "f.json", /*require_all=*/false);
  CHECK(t.a == 2.0);
  CHECK(t.b == -1.0);
  CHECK(overlayError(R"({"c": 1})") == "f.json: toy.c: unknown key (toy has: a, b, l)");
  CHECK(overlayError(R"({"a": "x"})") == "f.json: toy.a: expected a positive number, got \"x\"");
  CHECK(overlayError(R"({"l": 1})") == "f.json: toy.l: expected a non-empty list of positive numbers, got 1");
  CHECK(overlayError(R"({"l": [1, "x"]})") == "f.json: toy.l: expected a non-empty list of positive numbers, got \"x\"");
  CHECK(overlayError(R"({"l": [1, 0]})") == "f.json: toy.l[1]: expected a positive number, got 0");
  CHECK(overlayError("3") == "f.json: toy: expected an object, got 3");
  CHECK(test::inputErrorOf([] { readSection(json::parse(R"({"a": 1, "l": [1]})"), kToy, "g.json"); }) == "g.json: toy.b: missing key");
}

TEST_CASE("validation checks numbers, then lists, then relations", "[core][params]") {
  // b > a breaks the relation, l[0] its list rule and a its number rule: each pass reports its own.
  CHECK(overlayError(R"({"a": -1, "b": 5, "l": [-1]})") == "f.json: toy.a: expected a positive number, got -1");
  CHECK(overlayError(R"({"b": 5, "l": [-1]})") == "f.json: toy.l[0]: expected a positive number, got -1");
  CHECK(overlayError(R"({"b": 5})") == "f.json: toy.b: expected at most toy.a");
  Toy t = sectionDefaults(kToy);
  t.b = std::numeric_limits<double>::quiet_NaN();
  CHECK(test::inputErrorOf([&] { checkSection(t, kToy, "code", ParamCheck::kNumbers); }) ==
        "code: toy.b: expected a finite number, got NaN");
  t.b = 0;
  t.l.clear();
  CHECK(test::inputErrorOf([&] { checkSection(t, kToy, "code", ParamCheck::kNumbers); }) == "(no error)");
  CHECK(test::inputErrorOf([&] { checkSection(t, kToy, "code", ParamCheck::kLists); }) ==
        "code: toy.l: expected a non-empty list of positive numbers, got []");
}

TEST_CASE("rules refuse NaN and infinities, and numbers print as in the messages", "[core][params]") {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (ParamRule rule : {ParamRule::kPositive, ParamRule::kNegative, ParamRule::kNonNegative, ParamRule::kUnitInterval,
                         ParamRule::kFinite, ParamRule::kPositiveList}) {
    CAPTURE(ruleText(rule));
    CHECK_FALSE(satisfiesRule(rule, std::nan("")));
    CHECK_FALSE(satisfiesRule(rule, kInf));
    CHECK_FALSE(satisfiesRule(rule, -kInf));
  }
  CHECK(satisfiesRule(ParamRule::kUnitInterval, 1.0));
  CHECK_FALSE(satisfiesRule(ParamRule::kUnitInterval, 1.5));
  CHECK_FALSE(satisfiesRule(ParamRule::kNonNegative, -1e-300));
  CHECK(showParamNumber(-kInf) == "-inf");
  CHECK(showParamNumber(0.1) == "0.1");
  constexpr std::array<std::string_view, 3> kNames = {"a", "b", "c"};
  CHECK(joinWithOr(kNames) == "a, b or c");
  CHECK(joinWithOr(std::span(kNames).first(1)) == "a");
}

}  // namespace ssl
