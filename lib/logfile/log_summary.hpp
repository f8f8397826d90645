// What an SSL log holds, and cutting one: the library side of `ssltool log info` and `log cut`.
//
// summarizeLog reads a log once, streaming (logfile/ssl_log.hpp), decodes each payload as the type its
// header claims (ssl-vision wrapper, referee, tracker) and counts what it finds. A payload that does
// not decode as its type is counted as skipped, never fatal; damage to the file itself ends the
// summary where it starts and is reported in it (LogSummary::damage), with everything before it.
//
// Receive time: a log is written in the order its messages arrived, so their timestamps rise. Where
// one goes back (a recorder's clock set back, logs joined out of order, sources stamped apart) it
// is counted, and the duration is the span the log covers, latest − earliest timestamp: never
// negative, last − first for a log in time order, and a message a little out of order changes
// nothing. Cameras calibrated: ssl-vision sends every calibration in
// each geometry packet, grSim each camera's in its own; a camera counts once, by camera_id, in any.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "ssltool/protocol/league_packets.hpp"

namespace ssl {

/// One camera of the vision messages.
struct LogCamera {
  std::uint32_t id = 0;
  std::uint64_t frames = 0;      ///< detection frames
  double frame_rate_hz = 0;      ///< (frames − 1) / the t_capture span; 0 with fewer than two frames
};

struct LogDamage {
  std::uint64_t offset = 0;  ///< byte offset of the broken message
  std::string message;       ///< the reader's error
};

struct LogSummary {
  std::string path;
  bool compressed = false;
  bool indexed = false;
  std::uint64_t messages = 0;                          ///< all messages (the index not counted)
  std::int64_t first_timestamp_ns = 0, last_timestamp_ns = 0;
  double duration_s = 0;                               ///< latest − earliest receive timestamp [s], ≥ 0
  std::uint64_t backward_jumps = 0;                    ///< messages received before the message before them
  std::map<std::string, std::uint64_t> messages_by_type;  ///< logMessageTypeName → count
  std::map<std::string, std::uint64_t> skipped_by_type;   ///< payloads that did not decode as their type
  std::vector<LogCamera> cameras;                      ///< by id
  std::set<std::uint32_t> yellow_robot_ids, blue_robot_ids;  ///< ids in detections or tracked frames
  std::string yellow_team_name, blue_team_name;        ///< from the referee's team infos
  std::map<std::string, std::uint64_t> stages;         ///< referee stage name → times entered
  std::map<std::string, std::uint64_t> commands;       ///< referee command name → times issued
  std::optional<VisionGeometry> geometry;              ///< the last geometry packet
  std::set<std::uint32_t> calibrated_camera_ids;       ///< cameras calibrated in any geometry packet
  std::optional<LogDamage> damage;                     ///< where the file breaks, if it does
};

/// Reads the whole log at `path`. @throws InputError when it is not a log (wrong header...);
/// damage after a valid start is not thrown but reported in the summary.
LogSummary summarizeLog(const std::string& path);

/// The summary as JSON: path, compressed, indexed, messages, duration_s, backward_jumps,
/// first_timestamp_ns, last_timestamp_ns, messages_by_type, skipped_by_type, cameras [{id, frames,
/// frame_rate_hz}], robots {yellow: [ids], blue: [ids]}, teams {yellow, blue}, stages, commands,
/// geometry (or null; its cameras_calibrated and calibrated_camera_ids count every geometry
/// packet's), damage (null or {offset, message}).
nlohmann::json toJson(const LogSummary& summary);

/// Writes the messages of `in_path` received in [from_s, to_s] seconds after its first message to
/// `out_path` (plain, or gzip for a `.gz` name), atomically: `out_path` appears whole or not at all.
/// Returns the number of messages written. @throws InputError for a bad range or a file that is not
/// a log; LogDamageError when the input breaks inside the range (nothing is written then).
std::uint64_t cutLog(const std::string& in_path, const std::string& out_path, double from_s, double to_s);

}  // namespace ssl
