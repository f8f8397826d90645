// Reading, overlaying, validating and writing parameter sections (core/param_section.hpp) as
// JSON: the one loader every module's section goes through, so that every parameter file and
// every key has the same rules and the same error messages ("LABEL: KEY: MESSAGE").
//
// A section object is {"name": value, ...}. The defaults and a field file are complete
// descriptions (every key); a --params overlay names only the keys it changes. Validation runs in
// three passes over a set of sections (numbers, then lists, then relations between keys), so that
// relations see only keys within their own rules and a file with several faults is reported by the
// same first fault whatever the sections' order. Units and frames are the sections' own.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/core/param_section.hpp"

namespace ssl {

/// Parses `text` (core/json_text.hpp: nesting bounded). @throws InputError "LABEL: not valid JSON: ..."
/// (or "not a finite number", or "JSON nested deeper than 64 levels").
nlohmann::json parseParamJson(std::string_view text, std::string_view label);

/// Reads (core/text_file.hpp: size bounded, no directory) and parses the file `path`.
/// @throws InputError "LABEL: cannot read the file: <reason>", or as readTextFile and parseParamJson.
nlohmann::json readParamFile(const std::string& path, std::string_view label);

/// "a, b, c or d": how "unknown section" messages list the sections.
std::string joinWithOr(std::span<const std::string_view> names);

namespace detail {
/// A number of key `key`: `value` must be a JSON number. @throws InputError naming the rule.
double readParamNumber(const nlohmann::json& value, std::string_view label, std::string_view key, ParamRule rule);
/// `number` must satisfy `rule`, then lie in `range`. @throws InputError naming the key, the rule or
/// the bound (with `unit`), and the value.
void checkParamNumber(double number, std::string_view label, std::string_view key, ParamRule rule, const Range& range,
                      std::string_view unit);
/// `list` must be non-empty and each element satisfy `rule` and lie in `range`. @throws InputError naming the index.
void checkParamList(const std::vector<double>& list, std::string_view label, std::string_view key, ParamRule rule,
                    const Range& range, std::string_view unit);
/// @throws InputError when `object` is not a JSON object.
void checkSectionObject(const nlohmann::json& object, std::string_view label, std::string_view section);
}  // namespace detail

/// The keys of `section`, as "unknown key" messages list them: "acc_slide, acc_roll, k_switch".
template <class S>
std::string sectionKeyNames(const ParamSection<S>& section) {
  std::string names;
  for (const ParamKey<S>& k : section.keys) {
    names += names.empty() ? "" : ", ";
    names += k.name();
  }
  return names;
}

/// Sets the members of `s` that the section object `object` names. With `require_all`, every key of
/// the section must appear (a complete description). Checks types, not rules (validate after).
/// @throws InputError naming `label` and the key on a non-object, an unknown or missing key or a wrong type.
template <class S>
void applySection(S& s, const ParamSection<S>& section, const nlohmann::json& object, std::string_view label,
                  bool require_all) {
  detail::checkSectionObject(object, label, section.name);
  for (const auto& [name, value] : object.items()) {
    const ParamKey<S>* found = nullptr;
    for (const ParamKey<S>& k : section.keys) {
      if (k.name() == name) found = &k;
    }
    if (found == nullptr) {
      failParam(label, std::string(section.name) + "." + name,
                "unknown key (" + std::string(section.name) + " has: " + sectionKeyNames(section) + ")");
    }
    if (found->number != nullptr) {
      s.*(found->number) = detail::readParamNumber(value, label, found->key, found->rule);
      continue;
    }
    if (!value.is_array() || value.empty()) {
      failParam(label, found->key, "expected " + std::string(ruleText(found->rule)) + ", got " + shownValue(value.dump()));
    }
    std::vector<double> list;
    for (const nlohmann::json& item : value) {
      list.push_back(detail::readParamNumber(item, label, found->key, found->rule));
    }
    s.*(found->list) = std::move(list);
  }
  if (require_all) {
    for (const ParamKey<S>& k : section.keys) {
      if (!object.contains(std::string(k.name()))) failParam(label, k.key, "missing key");
    }
  }
}

/// The three validation passes, one section at a time (see the header comment).
enum class ParamCheck { kNumbers, kLists, kRelations };

/// Runs one validation pass over `s`. @throws InputError naming `label`, the key and the value.
template <class S>
void checkSection(const S& s, const ParamSection<S>& section, std::string_view label, ParamCheck check) {
  if (check == ParamCheck::kRelations) {
    if (section.check_relations != nullptr) section.check_relations(s, label);
    return;
  }
  for (const ParamKey<S>& k : section.keys) {
    if (check == ParamCheck::kNumbers && k.number != nullptr) {
      detail::checkParamNumber(s.*(k.number), label, k.key, k.rule, k.range, k.unit);
    }
    if (check == ParamCheck::kLists && k.list != nullptr) {
      detail::checkParamList(s.*(k.list), label, k.key, k.rule, k.range, k.unit);
    }
  }
}

/// Every pass over one section. @throws InputError as checkSection.
template <class S>
void validateSection(const S& s, const ParamSection<S>& section, std::string_view label) {
  for (ParamCheck check : {ParamCheck::kNumbers, ParamCheck::kLists, ParamCheck::kRelations}) {
    checkSection(s, section, label, check);
  }
}

/// A complete description of the section (every key, as applySection with `require_all`), validated.
/// @throws InputError as applySection and validateSection.
template <class S>
S readSection(const nlohmann::json& object, const ParamSection<S>& section, std::string_view label) {
  S s{};
  applySection(s, section, object, label, /*require_all=*/true);
  validateSection(s, section, label);
  return s;
}

/// The section's compiled-in defaults. @throws InputError (a broken build) naming the defaults file.
template <class S>
S sectionDefaults(const ParamSection<S>& section) {
  const std::string label = "built-in defaults (" + std::string(section.defaults_file) + ")";
  return readSection(parseParamJson(section.defaults_json, label), section, label);
}

/// The section object of `s`: every key, in the file schema.
template <class S>
nlohmann::json sectionToJson(const S& s, const ParamSection<S>& section) {
  nlohmann::json out = nlohmann::json::object();
  for (const ParamKey<S>& k : section.keys) {
    if (k.number != nullptr) {
      out[std::string(k.name())] = s.*(k.number);
    } else {
      out[std::string(k.name())] = s.*(k.list);
    }
  }
  return out;
}

}  // namespace ssl
