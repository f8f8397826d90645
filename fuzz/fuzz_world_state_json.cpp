// libFuzzer target: any bytes as world states in JSON (lib/core/world_state_json.hpp), read as
// `ssltool possession` reads them: the whole text as one --state file, and each line of it as an
// --input line (formats/json_lines.hpp, every line read as with --keep-going), then each state that
// reads prepared as possession prepares it (goalies marked, validatePossessionState, with --team where
// the state names no team of ours). What reads must write back (toJson) to JSON that reads as the
// same state. Must end with a state or an InputError: never a crash, a leak, undefined behaviour or
// a hang. The possession model itself is not run.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "ssltool/formats/json_lines.hpp"
#include "ssltool/predict/possession.hpp"

namespace {

void readState(std::string_view text, std::string_view label) {
  try {
    ssl::WorldState state = ssl::parseWorldState(text, label);
    const nlohmann::json written = ssl::toJson(state);
    const ssl::WorldState again = ssl::worldStateFromJson(written, label);
    ssl::fuzz::require(ssl::toJson(again) == written, "toJson(state) reads back as the same state");
    if (!state.ours) state.ours = ssl::TeamColor::kBlue;  // as --team blue
    ssl::markGoalies(state, ssl::GoalieIds{1, 0});        // as --goalie yellow:1 --goalie blue:0
    ssl::validatePossessionState(state, label);
  } catch (const ssl::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ssl::fuzz::asText(data, size);
  readState(text, "--state s.json: ");
  try {
    ssl::forEachJsonLine(text, "--input states.jsonl", [](const ssl::JsonLine& line) { readState(line.text, line.label); });
  } catch (const ssl::InputError&) {
  }
  return 0;
}
