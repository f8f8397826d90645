// libFuzzer target: any bytes as `ssltool predict --input` reads them: each line of a JSON Lines text
// (formats/json_lines.hpp, every line read as with --keep-going) parsed, read as a pursuit scenario
// (lib/predict/scenario_json.hpp) and validated on Division A's and Division B's fields
// (validateScenario, lib/predict/pursuit.hpp). Must end with a scenario or an InputError: never a
// crash, a leak, undefined behaviour or a hang. The prediction itself is not run.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/field_params.hpp"
#include "ssltool/formats/json_lines.hpp"
#include "ssltool/predict/pursuit.hpp"
#include "ssltool/predict/scenario_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ssl::FieldGeometry kFieldA = ssl::divisionField("A");
  static const ssl::FieldGeometry kFieldB = ssl::divisionField("B");
  const auto readLine = [](const ssl::JsonLine& line) {
    try {
      nlohmann::json object;
      try {
        object = nlohmann::json::parse(line.text);
      } catch (const nlohmann::json::exception&) {
        return;  // predict: "not valid JSON"
      }
      const ssl::PursuitScenario scenario = ssl::scenarioFromJson(object, line.label);
      ssl::validateScenario(scenario, kFieldA, line.label);
      ssl::validateScenario(scenario, kFieldB, line.label);
    } catch (const ssl::InputError&) {
    }
  };
  try {
    ssl::forEachJsonLine(ssl::fuzz::asText(data, size), "--input scenarios.jsonl", readLine);
  } catch (const ssl::InputError&) {
  }
  return 0;
}
