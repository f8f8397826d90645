#include "ssltool/core/detection_json.hpp"

#include <fmt/format.h>

#include "ssltool/core/json_vec2.hpp"

namespace ssl {
namespace {

/// `ns` nanoseconds as seconds rounded to the microsecond (half away from zero), trailing zeros
/// dropped, as appendJsonNumber writes a rounded time.
void appendRoundedSeconds(std::string& out, std::int64_t ns) {
  const bool negative = ns < 0;
  // |ns| in unsigned arithmetic: no overflow for INT64_MIN.
  const std::uint64_t magnitude = negative ? std::uint64_t{0} - static_cast<std::uint64_t>(ns) : static_cast<std::uint64_t>(ns);
  const std::uint64_t us = magnitude / 1000 + (magnitude % 1000 >= 500 ? 1 : 0);
  if (negative && us > 0) out += '-';
  appendJsonInt(out, us / 1000000);
  std::uint64_t fraction = us % 1000000;
  if (fraction == 0) return;
  char digits[7] = {'.', '0', '0', '0', '0', '0', '0'};
  for (int k = 6; k >= 1; --k, fraction /= 10) digits[k] = static_cast<char>('0' + fraction % 10);
  int end = 7;
  while (digits[end - 1] == '0') --end;
  out.append(digits, static_cast<std::size_t>(end));
}

}  // namespace

void appendCameraFrameJson(std::string& out, const CameraFrame& frame, std::int64_t receive_ns,
                           NumberPrecision precision) {
  out += "{\"balls\":[";
  for (std::size_t k = 0; k < frame.balls.size(); ++k) {
    const BallDetection& b = frame.balls[k];
    out += k == 0 ? "{\"confidence\":" : ",{\"confidence\":";
    appendJsonNumber(out, b.confidence, kConfidenceDecimals, precision);
    out += ",\"pos\":";
    appendJsonVec2(out, b.pos, kPositionDecimals, precision);
    out += ",\"z\":";
    appendJsonNumber(out, b.z, kPositionDecimals, precision);
    out += '}';
  }
  out += "],\"camera_id\":";
  appendJsonInt(out, frame.camera_id);
  out += ",\"frame_number\":";
  appendJsonInt(out, frame.frame_number);
  out += ",\"robots\":[";
  for (std::size_t k = 0; k < frame.robots.size(); ++k) {
    const RobotDetection& r = frame.robots[k];
    out += k == 0 ? "{\"confidence\":" : ",{\"confidence\":";
    appendJsonNumber(out, r.confidence, kConfidenceDecimals, precision);
    out += ",\"id\":";
    appendJsonInt(out, r.id);
    out += ",\"orientation\":";
    if (r.orientation) {
      appendJsonNumber(out, *r.orientation, kAngleDecimals, precision);
    } else {
      out += "null";
    }
    out += ",\"pos\":";
    appendJsonVec2(out, r.pos, kPositionDecimals, precision);
    out += ",\"team\":\"";
    out += toString(r.team);
    out += "\"}";
  }
  out += "],\"t_capture\":";
  appendJsonNumber(out, frame.t_capture, kTimeDecimals, precision);
  out += ",\"t_receive\":";
  if (precision == NumberPrecision::kFull) {
    appendJsonNumber(out, static_cast<double>(receive_ns) * 1e-9, kTimeDecimals, precision);
  } else {
    appendRoundedSeconds(out, receive_ns);
  }
  out += ",\"t_sent\":";
  appendJsonNumber(out, frame.t_sent, kTimeDecimals, precision);
  out += '}';
}

}  // namespace ssl
