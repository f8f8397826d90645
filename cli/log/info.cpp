// ssltool log info: what a log holds, as text or JSON (logfile/log_summary.hpp).
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/log/verbs.hpp"
#include "ssltool/logfile/log_summary.hpp"

namespace ssl::cli {
namespace {

struct Options {
  std::string file;
  bool json = false;
};

constexpr const char* kFooter = R"(JSON fields (--json):
  path, compressed, indexed   the file, whether gzip, whether it carries the trailing index
  messages                    messages in the file (the index not counted)
  duration_s                  latest minus earliest receive timestamp [s] (last minus first in a
                              log in time order)
  backward_jumps              messages received before the message before them (0 in a log
                              in time order)
  first_timestamp_ns, last_timestamp_ns   receive timestamps [ns since the Unix epoch]
  messages_by_type            {type name: count}: blank, unknown, vision_2010, referee,
                              vision_2014, tracker, index, type_<n>
  skipped_by_type             {type name: count} of payloads that do not decode as their type
  cameras                     [{id, frames, frame_rate_hz}] from the detection frames' t_capture
  robots                      {yellow: [ids], blue: [ids]} seen in detections or tracked frames
  teams                       {yellow, blue}: team names from the referee
  stages, commands            {name: times entered / times issued} from the referee
  geometry                    null, or the last geometry packet in m: field_length_m, field_width_m,
                              goal_width_m, goal_depth_m, boundary_width_m, penalty_area_depth_m,
                              penalty_area_width_m, center_circle_radius_m, ball_model
                              {acc_slide, acc_roll, k_switch, damping_xy_first_hop,
                              damping_xy_other_hops, damping_z} (null where the packet has none);
                              of every geometry packet: cameras_calibrated (how many cameras have
                              a calibration, each once) and calibrated_camera_ids
  damage                      null, or {offset, message}: where the file breaks (exit code 1)
Exit codes: 0 a whole log, 1 damage after a valid start, 2 not a log.)";

std::string countsText(const std::map<std::string, std::uint64_t>& counts) {
  std::string text;
  for (const auto& [name, count] : counts) text += fmt::format("{}{} {}", text.empty() ? "" : ", ", name, count);
  return text.empty() ? "none" : text;
}

std::string idsText(const std::set<std::uint32_t>& ids) {
  if (ids.empty()) return "none";
  std::string text;
  for (std::uint32_t id : ids) text += fmt::format("{}{}", text.empty() ? "" : " ", id);
  return text;
}

void printSummary(const LogSummary& s) {
  fmt::print("{}: SSL log{}{}, {} messages over {:.3f} s\n", s.path, s.compressed ? " (gzip)" : "",
             s.indexed ? " (indexed)" : "", s.messages, s.duration_s);
  if (s.backward_jumps > 0) {
    fmt::print("  receive time    goes back {} time{} (the duration is latest minus earliest)\n", s.backward_jumps,
               s.backward_jumps == 1 ? "" : "s");
  }
  fmt::print("  by type         {}\n", countsText(s.messages_by_type));
  if (!s.skipped_by_type.empty()) fmt::print("  skipped         {}\n", countsText(s.skipped_by_type));
  for (const LogCamera& c : s.cameras) {
    fmt::print("  camera {:<8} {} frame{}, {:.1f} Hz\n", c.id, c.frames, c.frames == 1 ? "" : "s", c.frame_rate_hz);
  }
  fmt::print("  yellow robots   {}{}\n", idsText(s.yellow_robot_ids),
             s.yellow_team_name.empty() ? "" : fmt::format(" ({})", s.yellow_team_name));
  fmt::print("  blue robots     {}{}\n", idsText(s.blue_robot_ids),
             s.blue_team_name.empty() ? "" : fmt::format(" ({})", s.blue_team_name));
  fmt::print("  stages          {}\n", countsText(s.stages));
  fmt::print("  commands        {}\n", countsText(s.commands));
  if (s.geometry) {
    const VisionGeometry& g = *s.geometry;
    const std::size_t calibrated = s.calibrated_camera_ids.size();
    fmt::print("  field           {:.3f} x {:.3f} m, goal {:.3f} m, boundary {:.3f} m, {} camera{} calibrated{}\n",
               g.field.length, g.field.width, g.field.goal_width, g.field.boundary_width_touch, calibrated,
               calibrated == 1 ? "" : "s", calibrated == 0 ? "" : fmt::format(" ({})", idsText(s.calibrated_camera_ids)));
    if (g.ball_model) {
      fmt::print("  ball model      two-phase: acc_slide {} m/s², acc_roll {} m/s², k_switch {}\n",
                 g.ball_model->acc_slide, g.ball_model->acc_roll, g.ball_model->k_switch);
    }
  } else {
    fmt::print("  field           no geometry packet\n");
  }
  if (s.damage) fmt::print("  damage          {}\n", s.damage->message);
}

void run(const Options& o) {
  const LogSummary summary = summarizeLog(o.file);
  if (o.json) {
    fmt::print("{}\n", toJson(summary).dump());
  } else {
    printSummary(summary);
  }
  std::fflush(stdout);
  if (summary.damage) throw std::runtime_error(summary.damage->message);
}

}  // namespace

Runner attachLogInfo(CLI::App& verb) {
  auto o = std::make_shared<Options>();
  verb.add_option("FILE", o->file, "The log (plain or gzip)")->required();
  verb.add_flag("--json", o->json, "Print JSON instead of text");
  verb.footer(kFooter);
  return [o](const Context&) { run(*o); };
}

}  // namespace ssl::cli
