// CSV logs of the IMU yaw calibration: matched samples, or the IMU and vision streams apart.
//
// Formats (comma-separated, one header line naming the columns in any order, then one row per
// sample; times in s (|t| <= 1e10), yaw in rad (|yaw| <= 1e6), robot ids non-negative integers; blank lines and a CR before
// each newline are ignored, spaces around a field are trimmed):
//   matched:  t,robot_id,imu_yaw,vision_yaw   (vision_yaw empty where vision did not see the robot)
//   IMU:      t,robot_id,imu_yaw
//   vision:   t,robot_id,vision_yaw           (vision_yaw empty where vision did not see the robot)
// Each robot's times must increase strictly down the file. Not handled: quoting, other
// separators, units other than s and rad. Written (writeYawCsv, through formats/csv_writer.hpp) in
// the matched format, the column order above, t with 6 decimals and yaws with 9.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ssltool/imu/yaw_calibration.hpp"

namespace ssl {

/// Parses a matched log; an empty vision_yaw gives vision_seen = false, vision_yaw_rad = NaN.
/// @throws InputError `<label>: line <n>: <column>: <rule>, got '<text>'` for a missing, unknown or
///         repeated column, a row with the wrong number of fields, a field that is not a finite
///         number (robot_id: not a non-negative integer), a time or yaw outside its bounds (|t| <=
///         1e10 s, |yaw| <= 1e6 rad, core/bounds.hpp), or a time not after the robot's previous.
std::vector<YawSample> parseYawCsv(std::string_view text, std::string_view label);

/// Parses an IMU stream. @throws InputError as parseYawCsv().
std::vector<ImuSample> parseImuCsv(std::string_view text, std::string_view label);

/// Parses a vision stream; an empty vision_yaw gives vision_seen = false, vision_yaw_rad = NaN.
/// @throws InputError as parseYawCsv().
std::vector<VisionSample> parseVisionCsv(std::string_view text, std::string_view label);

/// Writes `samples` to `path` atomically as a matched log that parseYawCsv reads back (times and
/// yaws rounded to 6 and 9 decimals). @throws std::runtime_error naming the path on failure.
void writeYawCsv(const std::string& path, std::span<const YawSample> samples);

}  // namespace ssl
