// libFuzzer target: any bytes as `ssltool predict --input` reads them: each line of a JSON Lines text
// (formats/json_lines.hpp's reader, every line read as with --keep-going) read as a pursuit scenario
// by both readers, simdjson's (ScenarioParser, what the batches use) and nlohmann's (scenarioFromJson
// on parseJsonText), which must read the same scenario or refuse with the same message
// (lib/predict/scenario_json.hpp), and validated on Division A's and Division B's fields
// (validateScenario, lib/predict/pursuit.hpp). Must end with a scenario or an InputError: never a
// crash, a leak, undefined behaviour or a hang. The prediction itself is not run.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/field_params.hpp"
#include "ssltool/core/json_text.hpp"
#include "ssltool/formats/json_lines.hpp"
#include "ssltool/predict/pursuit.hpp"
#include "ssltool/predict/scenario_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ssl::FieldGeometry kFieldA = ssl::divisionField("A");
  static const ssl::FieldGeometry kFieldB = ssl::divisionField("B");
  ssl::ScenarioParser parser;
  const auto readLine = [&](std::string_view text, const std::string& label) {
    std::string fast_error;
    std::optional<ssl::PursuitScenario> fast;
    try {
      fast = parser.parse(text, label);
    } catch (const ssl::InputError& e) {
      fast_error = e.what();
    }
    try {
      const ssl::PursuitScenario scenario = ssl::scenarioFromJson(ssl::parseJsonText(text, label), label);
      ssl::fuzz::require(fast && fast->ball_pos == scenario.ball_pos && fast->ball_vel == scenario.ball_vel &&
                             fast->robot_pos == scenario.robot_pos && fast->robot_vel == scenario.robot_vel,
                         "both readers read the same scenario");
      ssl::validateScenario(scenario, kFieldA, label);
      ssl::validateScenario(scenario, kFieldB, label);
    } catch (const ssl::InputError& e) {
      ssl::fuzz::require(fast || fast_error == e.what(), "both readers refuse with the same message");
    }
  };
  try {
    ssl::JsonLinesReader in = ssl::JsonLinesReader::fromText(std::string(ssl::fuzz::asText(data, size)), "--input scenarios.jsonl");
    ssl::JsonLinesBatch batch;
    while (in.read(batch)) {
      for (const ssl::JsonLine& line : batch.lines()) {
        if (line.error.empty()) readLine(line.text, in.label(line.number));
      }
    }
  } catch (const ssl::InputError&) {
  }
  return 0;
}
