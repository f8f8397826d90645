// The one registration table of ssltool's subcommands.
#include <array>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "ssltool/core/error.hpp"

namespace ssl::cli {

Runner attachPredict(CLI::App& app);
Runner attachHeatmap(CLI::App& app);
Runner attachPossession(CLI::App& app);
Runner attachDribblerSim(CLI::App& app);
Runner attachImuCalib(CLI::App& app);
Runner attachRunAi(CLI::App& app);
Runner attachFlash(CLI::App& app);
Runner attachLog(CLI::App& app);
Runner attachSim(CLI::App& app);

std::span<const Command> commands() {
  static constexpr std::array kCommands = {
      Command{"predict", "Ball pursuit and interception prediction (the paper's Algorithm 1)", attachPredict},
      Command{"heatmap", "Pursuit-time maps over a grid, OpenMP or CUDA (the paper's Fig. 6)", attachHeatmap},
      Command{"possession", "Which team gets the ball, per frame, from world states or logs", attachPossession},
      Command{"dribbler-sim", "The 2-DOF dribbler contact model: metrics, sweeps, figures", attachDribblerSim},
      Command{"imu-calib", "IMU-to-vision yaw calibration from robot logs", attachImuCalib},
      Command{"sim", "The built-in simulator offline: placement and commands in, an SSL log and the truth out", attachSim},
      Command{"run-ai", "The strategy stack on the built-in simulator or the league's UDP", attachRunAi},
      Command{"flash", "Firmware and parameters to robots", attachFlash},
      Command{"log", "SSL log files: info, cut, index, record, export (tracked world states), generate", attachLog},
  };
  return kCommands;
}

Runner notLanded(std::string_view name, std::string_view issue) {
  return [name, issue](const Context&) {
    throw NotLandedError(
        fmt::format("'{}' has not landed yet (issue {}); nothing was computed", name, issue));
  };
}

}  // namespace ssl::cli
