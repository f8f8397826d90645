#include "ssltool/compute/pass_field.hpp"

#include <array>
#include <chrono>
#include <stdexcept>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/core/parallel_for.hpp"
#ifdef SSL_HAVE_CUDA
#include "ssltool/compute/cuda_pass.hpp"
#endif

namespace ssl {
namespace {

constexpr std::array<std::string_view, 8> kPassNames = {"margin",     "ball_time",  "receiver_time", "interception_margin",
                                                        "shot_angle", "kick_speed", "chip",          "receiver"};
constexpr std::array<std::string_view, 5> kShootNames = {"open_angle", "goal_angle", "direction", "goal_distance",
                                                         "ball_time"};
constexpr std::array<std::string_view, 5> kDribbleNames = {"margin", "carrier_time", "opponent_time", "shot_angle",
                                                           "distance"};

}  // namespace

std::string_view toString(PassFunction function) {
  switch (function) {
    case PassFunction::kPass: return "pass";
    case PassFunction::kShoot: return "shoot";
    case PassFunction::kDribble: return "dribble";
  }
  return "";
}

PassFunction passFunctionFromString(std::string_view name, std::string_view label) {
  if (name == "pass") return PassFunction::kPass;
  if (name == "shoot") return PassFunction::kShoot;
  if (name == "dribble") return PassFunction::kDribble;
  throw InputError(fmt::format("{}: expected pass, shoot or dribble, got \"{}\"", label, name));
}

std::span<const std::string_view> passPartNames(PassFunction function) {
  switch (function) {
    case PassFunction::kPass: return kPassNames;
    case PassFunction::kShoot: return kShootNames;
    case PassFunction::kDribble: return kDribbleNames;
  }
  return {};
}

PassFieldResult computePassField(const PassFrame& frame, PassFunction function, const GridSpec& grid, Backend backend,
                                 int threads, const ProgressFn& progress) {
  PassFieldResult result;
  result.backend = backend;
  if (backend == Backend::kCuda) {
#ifdef SSL_HAVE_CUDA
    result.threads = static_cast<int>(grid.cells());
    result.cells = evaluatePassFieldCuda(frame, function, grid, &result.compute_seconds);
    if (progress) progress(1.0);
    return result;
#else
    throw std::runtime_error("this build has no CUDA backend (no nvcc at build time); use the omp backend");
#endif
  }
  result.threads = backend == Backend::kSerial ? 1 : parallelThreads(threads);
  const PassContext& ctx = frame.context();
  const auto start = std::chrono::steady_clock::now();
  result.cells = evaluateGrid(
      grid, backend, result.threads, [&ctx, function](const Vec2& p) { return passFieldCell(function, ctx, p); },
      progress);
  result.compute_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<double> passScores(const std::vector<PassCellResult>& cells) {
  std::vector<double> scores(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) scores[k] = cells[k].score;
  return scores;
}

}  // namespace ssl
