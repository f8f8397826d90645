// One section of the parameters (ball, robot, field...): the keys a module lets users tune, each
// with its rule, unit and doc and bound to a member of the module's struct, and the module's
// compiled-in defaults.
//
// A module declares its section beside its struct (model/ball_params.hpp declares BallParams and
// ballParamsSection(); the key table and the embedded defaults are in its .cpp). Core reads,
// overlays, validates and writes any section (core/param_loader.hpp); lib/params/ composes the
// sections into Params. Nothing registers itself: the sections are named in one list, in the
// order of paramSpecs() and of error messages. This header holds no JSON, so that the structs' headers
// stay light (and nvcc compiles them for the CUDA kernel).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ssltool/core/bounds.hpp"

namespace ssl {

/// What a key's value must be. Every rule refuses NaN and ±∞. Besides its rule every key has a
/// range (core/bounds.hpp), its plausibility bounds: a positive time step is also at least 1e-9 s.
enum class ParamRule { kPositive, kNegative, kNonNegative, kUnitInterval, kFinite, kPositiveList };

/// The rule in words, as error messages write it: "a positive number".
std::string_view ruleText(ParamRule rule);

/// True when `value` satisfies `rule` (for kPositiveList: one element of the list).
bool satisfiesRule(ParamRule rule, double value);

/// One tunable key: its dotted name, unit, rule and range, for documentation and --help.
struct ParamSpec {
  std::string_view key;   ///< e.g. "robot.v_max"
  std::string_view unit;  ///< e.g. "m/s"; "" for dimensionless
  std::string_view rule;  ///< e.g. "a positive number"
  std::string_view doc;   ///< what it means and where its default comes from
  Range range;            ///< the plausible values (of each element, for a list), ends included
};

/// One key of the section of struct S, bound to a number member or (rule kPositiveList) to a list
/// member of S.
template <class S>
struct ParamKey {
  std::string_view key;                     ///< dotted: "ball.acc_slide"
  ParamRule rule = ParamRule::kFinite;
  Range range;                              ///< plausibility bounds, checked after the rule
  std::string_view unit;                    ///< "" for dimensionless
  std::string_view doc;                     ///< what it means and where its default comes from
  double S::*number = nullptr;              ///< the member of a number key, else null
  std::vector<double> S::*list = nullptr;   ///< the member of a list key, else null

  /// A number key.
  constexpr ParamKey(std::string_view key_, ParamRule rule_, Range range_, std::string_view unit_,
                     std::string_view doc_, double S::*member)
      : key(key_), rule(rule_), range(range_), unit(unit_), doc(doc_), number(member) {}
  /// A list key: a non-empty list of positive numbers, each within `range_`.
  constexpr ParamKey(std::string_view key_, Range range_, std::string_view unit_, std::string_view doc_,
                     std::vector<double> S::*member)
      : key(key_), rule(ParamRule::kPositiveList), range(range_), unit(unit_), doc(doc_), list(member) {}

  /// The key within its section: "acc_slide".
  constexpr std::string_view name() const { return key.substr(key.find('.') + 1); }
  ParamSpec spec() const { return ParamSpec{key, unit, ruleText(rule), doc, range}; }
};

/// The section of struct S: what a module declares so that its parameters are loaded, overlaid by
/// --params, validated, written by --json and documented.
template <class S>
struct ParamSection {
  using Struct = S;
  std::string_view name;              ///< the key of its JSON object in a --params file: "ball"
  std::span<const ParamKey<S>> keys;  ///< in the order of paramSpecs() and of "unknown key" messages
  std::string_view defaults_file;     ///< where the defaults come from: "data/params/ball.json"
  std::string_view defaults_json;     ///< that file's text, compiled in: a complete section object
  /// Rules between keys (a goal no wider than the field), checked once every key satisfies its own
  /// rule; throws through failParam. Null when there are none.
  void (*check_relations)(const S& section, std::string_view label) = nullptr;
};

/// @throws InputError "LABEL: KEY: MESSAGE", the form of every parameter error.
[[noreturn]] void failParam(std::string_view label, std::string_view key, std::string_view message);

/// A number as parameter errors write it: shortest round trip, "NaN", "inf", "-inf".
std::string showParamNumber(double value);

}  // namespace ssl
