// The grSim recording the tests run on where it is present: ../shared/data/logs/ beside the
// repository (its README there says what it holds: 4,704 vision packets of 4 cameras, 1,176 capture
// times, every camera's calibration in its own geometry packet). Tests skip with a message without it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace ssl::test {

/// The recording's path, or nullopt when it is not there (a checkout without ../shared).
inline std::optional<std::string> grsimLog() {
  const std::string path = std::string(SSL_SOURCE_DIR) + "/../shared/data/logs/grsim-11v11-drive-and-roll.log.gz";
  if (!std::filesystem::is_regular_file(path)) return std::nullopt;
  return path;
}

/// What the recording's README says of it.
inline constexpr int kGrsimCameras = 4;
inline constexpr int kGrsimCaptureTimes = 1176;  ///< distinct t_capture: 1,176 frames of each camera
inline constexpr int kGrsimVisionPackets = 4704;

/// The message a test prints when it skips for want of the recording.
inline std::string grsimLogMissing() {
  return "skipped: no grSim recording at " + std::string(SSL_SOURCE_DIR) +
         "/../shared/data/logs/grsim-11v11-drive-and-roll.log.gz";
}

}  // namespace ssl::test
