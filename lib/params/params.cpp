#include "ssltool/params/params.hpp"

#include <array>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/core/field_params.hpp"
#include "ssltool/core/param_loader.hpp"
#include "ssltool/predict/pursuit.hpp"

namespace ssl {
namespace {

using nlohmann::json;

// The composition: every section with its member, in the order of paramSpecs(), of validation and of the
// "unknown section" message. `f` is called as f(section struct, its ParamSection). P is Params or
// const Params.
template <class P, class F>
void forEachSection(P& params, F&& f) {
  f(params.ball, ballParamsSection());
  f(params.robot, robotParamsSection());
  f(params.pursuit, pursuitParamsSection());
  f(params.field, fieldParamsSection());
  f(params.dribbler, dribblerParamsSection());
  f(params.trackline, tracklineParamsSection());
  f(params.possession, possessionParamsSection());
  f(params.pass, passParamsSection());
  f(params.tracker, trackerParamsSection());
  f(params.sim, simParamsSection());
  f(params.referee, refereeParamsSection());
  f(params.strategy, strategyParamsSection());
}

std::vector<std::string_view> sectionNames() {
  std::vector<std::string_view> names;
  Params params;
  forEachSection(params, [&](auto&, const auto& section) { names.push_back(section.name); });
  return names;
}

}  // namespace

void validateParams(const Params& params, std::string_view label) {
  for (ParamCheck check : {ParamCheck::kNumbers, ParamCheck::kLists, ParamCheck::kRelations}) {
    forEachSection(params, [&](const auto& s, const auto& section) { checkSection(s, section, label, check); });
  }
  // Between sections, once each is within its own rules: the pursuit search's steps (ball and pursuit).
  validatePredictParams(params, label);
}

Params overlayParams(const Params& base, const json& overlay, std::string_view label) {
  if (!overlay.is_object()) {
    throw InputError(std::string(label) + ": expected a JSON object at the top level, got " + shownValue(overlay.dump()));
  }
  Params params = base;
  for (const auto& item : overlay.items()) {
    // Named, not structured bindings: clang before 16 (the fuzz build's) cannot capture those.
    const std::string& name = item.key();
    const json& object = item.value();
    bool known = false;
    forEachSection(params, [&](auto& s, const auto& section) {
      if (section.name != name) return;
      known = true;
      applySection(s, section, object, label, /*require_all=*/false);
    });
    if (!known) {
      const std::vector<std::string_view> names = sectionNames();
      failParam(label, name, "unknown section (expected " + joinWithOr(names) + ")");
    }
  }
  validateParams(params, label);
  return params;
}

Params Params::defaults() {
  // Parsed once; an immutable value, not state.
  static const Params kDefaults = [] {
    Params params;
    forEachSection(params, [](auto& s, const auto& section) { s = sectionDefaults(section); });
    validateParams(params, "built-in defaults");
    return params;
  }();
  return kDefaults;
}

Params loadParams(const ParamsSource& source) {
  Params params = Params::defaults();
  params.field = divisionField(source.division);
  if (!source.params_file.empty()) {
    const std::string label = "--params " + source.params_file;
    params = overlayParams(params, readParamFile(source.params_file, label), label);
  }
  return params;
}

json toJson(const Params& params) {
  json out = json::object();
  forEachSection(params, [&](const auto& s, const auto& section) {
    out[std::string(section.name)] = sectionToJson(s, section);
  });
  return out;
}

std::span<const ParamSpec> paramSpecs() {
  // Built once from the sections' constant tables.
  static const std::vector<ParamSpec> kSpecs = [] {
    std::vector<ParamSpec> specs;
    Params params;
    for (const bool lists : {false, true}) {
      forEachSection(params, [&](auto&, const auto& section) {
        for (const auto& k : section.keys) {
          if ((k.list != nullptr) == lists) specs.push_back(k.spec());
        }
      });
    }
    return specs;
  }();
  return kSpecs;
}

}  // namespace ssl
