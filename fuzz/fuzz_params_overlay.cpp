// libFuzzer target: any bytes as each parameter file a subcommand loads, through the same calls:
// a --params overlay on the compiled-in defaults (lib/params/params.hpp: loadParams), a --division
// field file (core/field_params.hpp: divisionField) and an --opponent profile file
// (predict/possession.hpp: loadOpponentProfile), the bytes given as a file (fuzz_support.hpp's
// MemoryFile). Parameters that load must write back (toJson) to an overlay that loads as the same
// parameters. Must end with parameters or an InputError: never a crash, a leak, undefined behaviour
// or a hang.
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/field_params.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/predict/possession.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const ssl::fuzz::MemoryFile file(data, size);
  if (!file.ok()) return 0;
  try {
    const ssl::Params params = ssl::loadParams(ssl::ParamsSource{"A", file.path()});
    const nlohmann::json written = ssl::toJson(params);
    const ssl::Params again = ssl::overlayParams(ssl::Params::defaults(), written, "toJson");
    ssl::fuzz::require(ssl::toJson(again) == written, "toJson(params) loads back as the same parameters");
  } catch (const ssl::InputError&) {
  }
  try {
    (void)ssl::divisionField(file.path());
  } catch (const ssl::InputError&) {
  }
  try {
    (void)ssl::loadOpponentProfile(file.path());
  } catch (const ssl::InputError&) {
  }
  return 0;
}
