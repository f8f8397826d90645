// ssltool imu-calib: IMU-to-vision yaw calibration from robot logs.
//
// Its issue, #6, has not landed yet: the subcommand parses the shared options, so a bad
// --params file is refused like everywhere else, then says it has not landed and exits 1.
#include "cli/command.hpp"

namespace ssl::cli {

Runner attachImuCalib(CLI::App& app) {
  app.footer("This subcommand has not landed yet: issue #6.");
  return notLanded("imu-calib", "#6");
}

}  // namespace ssl::cli
