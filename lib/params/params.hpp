// Every tunable parameter of ssltool: the sections the modules declare, composed, loaded from JSON
// and validated in one place.
//
// Each module owns its section (core/param_section.hpp): its struct, its keys with their units,
// rules and docs, and its defaults, data/params/SECTION.json (the field's: data/params/field-a.json
// and field-b.json); all are compiled into the library, so a binary needs no data directory. This
// module only composes them (params.cpp names the sections, in the order of paramSpecs() and of error
// messages) over core's loader (core/param_loader.hpp). A user file overlays one JSON object of
// sections on the defaults: only the keys it names change. Units are SI and are listed, with each
// key's range, by paramSpecs(). Adding a section: the module's header and .cpp, its defaults file,
// a member here and a line in params.cpp's list.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "ssltool/core/param_section.hpp"
#include "ssltool/dribbler/dribbler_params.hpp"
#include "ssltool/imu/trackline_params.hpp"
#include "ssltool/pass/pass_params.hpp"
#include "ssltool/predict/possession_params.hpp"
#include "ssltool/predict/predict_params.hpp"
#include "ssltool/sim/sim_params.hpp"
#include "ssltool/sim/referee_params.hpp"
#include "ssltool/strategy/strategy_params.hpp"
#include "ssltool/world/tracker_params.hpp"

namespace ssl {

/// Every section: the prediction's (ball, robot, pursuit, field: PredictParams, the base, so that a
/// Params is passed as is to the prediction) and the others.
struct Params : PredictParams {
  DribblerParams dribbler;
  TracklineParams trackline;
  PossessionParams possession;
  PassParams pass;
  TrackerParams tracker;
  SimParams sim;
  RefereeParams referee;
  StrategyParams strategy;

  /// The compiled-in defaults with Division A's field.
  static Params defaults();
};

/// Where a set of parameters comes from: a division (or a field file) and an optional overlay.
struct ParamsSource {
  std::string division = "A";  ///< "A", "B", or the path of a field geometry JSON file
  std::string params_file;     ///< JSON overlay; empty for none
};

/// Loads the defaults, the field of `source.division`, then overlays `source.params_file`.
/// @throws InputError naming the option, the file, the key and the value on any unreadable file,
///         invalid JSON, unknown key, wrong type or out-of-range, NaN or infinite value.
Params loadParams(const ParamsSource& source);

/// Overlays the JSON object `overlay` on `base`; `label` prefixes error messages ("--params p.json").
/// Only the keys `overlay` names change; the result is validated whole.
/// @throws InputError as loadParams.
Params overlayParams(const Params& base, const nlohmann::json& overlay, std::string_view label);

/// Checks every field of `params` against its range.
/// @throws InputError naming `label`, the key and the value.
void validateParams(const Params& params, std::string_view label);

/// The parameters as JSON, in the file schema (so a dump can be edited and passed back).
nlohmann::json toJson(const Params& params);

/// Every tunable key: the number keys of every section, then the list keys, each in its section's order.
std::span<const ParamSpec> paramSpecs();

}  // namespace ssl
