// ssltool log generate: the sample log, a scripted scene seen through the camera model.
#include <cstdint>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "cli/log/verbs.hpp"
#include "cli/options.hpp"
#include "ssltool/synth/sample_log.hpp"

namespace ssl::cli {
namespace {

struct Options {
  std::string out;
  std::uint64_t seed = 1;
  double duration = 15;  ///< [s] of scene, in (0, 3600]
};

constexpr const char* kFooter = R"(The log: the scripted scene of issue #8 (22 robots driving, yellow 0 leaving every
camera's view and coming back, blue 0 switched off in [5, 6.5) s, the ball kicked at 0.5, 3.5, 6
and 9 s and stopping) seen by 4 cameras at 75 Hz (2 mm noise, dropouts, false balls, lost and
reordered packets), referee messages at 10 Hz (HALT, STOP, PREPARE_KICKOFF_YELLOW, NORMAL_START,
STOP, FORCE_START, HALT; goalkeepers yellow 1, blue 2) and a geometry packet with the ball model
every 3 s. t_capture is the scene's clock (0 at its start). The same seed and duration give the
same bytes; data/logs/sample.log.gz is `log generate data/logs/sample.log.gz` (scripts/make-sample-log).)";

void run(const Options& o, const Params& params) {
  SampleLogOptions options;
  options.seed = o.seed;
  options.duration = o.duration;
  const std::uint64_t written = writeSampleLog(o.out, params.field, params.ball, options);
  fmt::print(stderr, "{}: sample log of {} s (seed {}): {} messages written\n", o.out, o.duration, o.seed, written);
}

}  // namespace

Runner attachLogGenerate(CLI::App& verb) {
  auto o = std::make_shared<Options>();
  verb.add_option("OUT", o->out, "The log to write (gzip when it ends in .gz)")->required();
  verb.add_option("--seed", o->seed, "The camera model's seed")
      ->transform(numberIn<std::uint64_t>(kAnyNumber))
      ->capture_default_str();
  // Its range, (0, 3600] s, is writeSampleLog's to check (lib/synth/sample_log.hpp).
  verb.add_option("--duration", o->duration, "Seconds of scene, in (0, 3600]")
      ->transform(numberIn<double>(kAnyNumber))
      ->capture_default_str();
  verb.footer(kFooter);
  return [o](const Context& ctx) { run(*o, ctx.params); };
}

}  // namespace ssl::cli
