// What every module's parameter section (core/param_section.hpp) must satisfy, checked by the
// modules' *_params_test.cpp: its compiled-in defaults are complete and within their rules and
// ranges, every key is documented and named "SECTION.name", every range is finite and leaves values
// its rule allows, and the keys bind every member of the struct once.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "ssltool/core/param_loader.hpp"
#include "ssltool/core/param_section.hpp"

namespace ssl::test {

template <class S>
void checkParamSection(const ParamSection<S>& section) {
  CAPTURE(section.name);
  REQUIRE_FALSE(section.keys.empty());
  // Complete and valid: sectionDefaults requires every key and checks every rule.
  S defaults{};
  REQUIRE_NOTHROW(defaults = sectionDefaults(section));
  // Written back, the defaults are the file's values.
  CHECK(sectionToJson(defaults, section) == parseParamJson(section.defaults_json, section.defaults_file));

  std::size_t bound_bytes = 0;
  for (std::size_t i = 0; i < section.keys.size(); ++i) {
    const ParamKey<S>& k = section.keys[i];
    CAPTURE(k.key);
    CHECK(k.key.starts_with(std::string(section.name) + "."));
    CHECK_FALSE(k.doc.empty());
    CHECK((k.number == nullptr) != (k.list == nullptr));
    CHECK((k.list != nullptr) == (k.rule == ParamRule::kPositiveList));
    // A finite range with values the rule allows: its upper end, or its lower one (negative rules).
    CHECK(std::isfinite(k.range.lo));
    CHECK(std::isfinite(k.range.hi));
    CHECK(k.range.lo < k.range.hi);
    CHECK((satisfiesRule(k.rule, k.range.hi) || satisfiesRule(k.rule, k.range.lo)));
    for (std::size_t j = 0; j < i; ++j) {
      CHECK(section.keys[j].name() != k.name());
      if (k.number != nullptr) CHECK(section.keys[j].number != k.number);
      if (k.list != nullptr) CHECK(section.keys[j].list != k.list);
    }
    bound_bytes += k.number != nullptr ? sizeof(double) : sizeof(std::vector<double>);
  }
  // Distinct members whose sizes add up to the struct's: no member is left without a key.
  CHECK(bound_bytes == sizeof(S));
}

}  // namespace ssl::test
