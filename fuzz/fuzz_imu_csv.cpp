// libFuzzer target: any bytes as each CSV stream `ssltool imu-calib` reads (lib/imu/imu_csv.hpp): a
// matched log (--input), an IMU stream (--imu) and a vision stream (--vision). What reads must keep
// the readers' promises: finite times and IMU yaws, non-negative robot ids, each robot's times
// strictly increasing, a vision yaw NaN exactly where it was not seen. Must end with samples or an
// InputError: never a crash, a leak, undefined behaviour or a hang. The calibration is not run.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/imu/imu_csv.hpp"

namespace {

// Each robot's times strictly increase down the samples; the ids are non-negative, times finite.
template <typename Sample>
void checkTimes(const std::vector<Sample>& samples) {
  std::map<int, double> last;
  for (const Sample& s : samples) {
    ssl::fuzz::require(s.robot_id >= 0 && std::isfinite(s.t_s), "a sample has a finite time and an id >= 0");
    const auto [it, first] = last.try_emplace(s.robot_id, s.t_s);
    ssl::fuzz::require(first || s.t_s > it->second, "each robot's times increase strictly");
    it->second = s.t_s;
  }
}

void checkSeen(bool seen, double vision_yaw_rad) {
  ssl::fuzz::require(seen ? std::isfinite(vision_yaw_rad) : std::isnan(vision_yaw_rad),
                     "a vision yaw is finite where seen, NaN where not");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ssl::fuzz::asText(data, size);
  try {
    const std::vector<ssl::YawSample> matched = ssl::parseYawCsv(text, "--input log.csv");
    checkTimes(matched);
    for (const ssl::YawSample& s : matched) {
      ssl::fuzz::require(std::isfinite(s.imu_yaw_rad), "an IMU yaw is finite");
      checkSeen(s.vision_seen, s.vision_yaw_rad);
    }
  } catch (const ssl::InputError&) {
  }
  try {
    const std::vector<ssl::ImuSample> imu = ssl::parseImuCsv(text, "--imu imu.csv");
    checkTimes(imu);
    for (const ssl::ImuSample& s : imu) ssl::fuzz::require(std::isfinite(s.imu_yaw_rad), "an IMU yaw is finite");
  } catch (const ssl::InputError&) {
  }
  try {
    const std::vector<ssl::VisionSample> vision = ssl::parseVisionCsv(text, "--vision vision.csv");
    checkTimes(vision);
    for (const ssl::VisionSample& s : vision) checkSeen(s.vision_seen, s.vision_yaw_rad);
  } catch (const ssl::InputError&) {
  }
  return 0;
}
