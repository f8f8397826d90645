// libFuzzer target: any bytes as world states in JSON (lib/core/world_state_json.hpp), read as
// `ssltool possession` reads them: the whole text as one --state file, and each line of it as an
// --input line (formats/json_lines.hpp's reader, every line read as with --keep-going), then each
// state that reads prepared as possession prepares it (goalies marked, validatePossessionState, with
// --team where the state names no team of ours). Both readers, simdjson's (WorldStateParser, what the
// batches use) and nlohmann's (worldStateFromJson on parseJsonText), must read the same state or
// refuse with the same message; what reads must write back (toJson) to JSON that reads as the same
// state. Must end with a state or an InputError: never a crash, a leak, undefined behaviour or a
// hang. The possession model itself is not run.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/field_params.hpp"
#include "ssltool/core/json_text.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "ssltool/formats/json_lines.hpp"
#include "ssltool/predict/possession.hpp"

namespace {

const ssl::FieldGeometry kField = ssl::divisionField("A");  // possession's default field

void readState(ssl::WorldStateParser& parser, std::string_view text, std::string_view label) {
  std::string fast_error;
  std::optional<ssl::WorldState> fast;
  try {
    fast = parser.parse(text, label);
  } catch (const ssl::InputError& e) {
    fast_error = e.what();
  }
  try {
    ssl::WorldState state = ssl::worldStateFromJson(ssl::parseJsonText(text, label), label);
    ssl::fuzz::require(fast && ssl::toJson(*fast) == ssl::toJson(state), "both readers read the same state");
    const nlohmann::json written = ssl::toJson(state);
    const ssl::WorldState again = ssl::worldStateFromJson(written, label);
    ssl::fuzz::require(ssl::toJson(again) == written, "toJson(state) reads back as the same state");
    if (!state.ours) state.ours = ssl::TeamColor::kBlue;  // as --team blue
    ssl::markGoalies(state, ssl::GoalieIds{1, 0});        // as --goalie yellow:1 --goalie blue:0
    ssl::validatePossessionState(state, kField, label);
  } catch (const ssl::InputError& e) {
    ssl::fuzz::require(fast || fast_error == e.what(), "both readers refuse with the same message");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ssl::fuzz::asText(data, size);
  ssl::WorldStateParser parser;
  readState(parser, text, "--state s.json: ");
  try {
    ssl::JsonLinesReader in = ssl::JsonLinesReader::fromText(std::string(text), "--input states.jsonl");
    ssl::JsonLinesBatch batch;
    while (in.read(batch)) {
      for (const ssl::JsonLine& line : batch.lines()) {
        if (line.error.empty()) readState(parser, line.text, in.label(line.number));
      }
    }
  } catch (const ssl::InputError&) {
  }
  return 0;
}
