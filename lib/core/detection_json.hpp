// JSON of a camera detection frame (core/detection.hpp) as `ssltool log export --raw` writes it: one
// object a frame, untracked, SI units, field frame F. The keys, sorted:
//
//   {"balls": [{"confidence": 0..1, "pos": [x, y] m, "z": m (0 when not estimated)}, ...],
//    "camera_id": int, "frame_number": int,
//    "robots": [{"confidence": 0..1, "id": 0..15, "orientation": rad or null (no heading),
//                "pos": [x, y] m, "team": "blue" | "yellow"}, ...],
//    "t_capture": s, "t_receive": s since the Unix epoch, "t_sent": s}
//
// Numbers per core/json_number.hpp: rounded (positions and z to 0.1 mm, orientations to 1 mrad,
// times to 1 µs, confidences to 0.001) or in full. Written by hand for speed (issue #15, point 6).
#pragma once

#include <cstdint>
#include <string>

#include "ssltool/core/detection.hpp"
#include "ssltool/core/json_number.hpp"

namespace ssl {

/// Appends `frame`, received at `receive_ns` [ns since the Unix epoch], as one compact line of JSON
/// (without the '\n'). Rounded, t_receive is the nanoseconds rounded to the microsecond exactly (a
/// double near 1.7e9 s holds only about 0.2 µs); in full, receive_ns·1e-9 as a double.
void appendCameraFrameJson(std::string& out, const CameraFrame& frame, std::int64_t receive_ns,
                           NumberPrecision precision);

}  // namespace ssl
