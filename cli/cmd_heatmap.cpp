// ssltool heatmap: pursuit-time maps over a grid (the paper's Fig. 6), and the pass, shot and dribble
// point fields of a world state (the paper's CUDA module, issue #18), on the serial, OpenMP or CUDA backend.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "ssltool/compute/backends.hpp"
#include "ssltool/compute/heatmap.hpp"
#include "ssltool/compute/pass_best_points.hpp"
#include "ssltool/compute/pass_field.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "ssltool/formats/text_input.hpp"
#include "ssltool/predict/possession.hpp"
#include "ssltool/core/atomic_file.hpp"
#include "ssltool/core/bounds.hpp"
#include "ssltool/compute/heatmap_files.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/plot/figure.hpp"

namespace ssl::cli {
namespace {

using nlohmann::json;

struct Options {
  std::string grid;        // XMIN:XMAX:YMIN:YMAX; empty: the paper's view
  double res = 0.02;
  bool full_field = false;
  std::string ball_pos = "0,0";
  std::vector<std::string> ball_vel;  // empty: the paper's 0.5 and 1.5 m/s along +y
  std::string robot_vel = "0,0";
  std::string mode = "pursuit";
  std::string backend = "auto";
  int threads = 0;
  CLI::Option* threads_option = nullptr;
  std::string out = "out/heatmap";
  bool json = false;
  // The pass fields (--function pass|shoot|dribble):
  std::string function = "pursuit";
  std::string state;        // --state FILE|-
  int carrier = -1;         // --carrier ID; -1: our robot nearest to the ball
  std::string attack = "+x";
  std::string opponent = "default";
  bool best_points = false;
  CLI::Option* res_option = nullptr;
  std::vector<CLI::Option*> pursuit_options;  // --ball-pos, --ball-vel, --robot-vel, --mode
  CLI::Option* state_option = nullptr;
  std::vector<CLI::Option*> pass_options;  // --state, --carrier, --attack, --opponent, --best-points
};

constexpr const char* kFooter = R"(Files per map, under --out: NAME.png, NAME.svg (the map), NAME.csv (x,y,time; time empty
where no time), NAME.json (sidecar). NAME = MODE_vxVX_vyVY, e.g. pursuit_vx0.00_vy1.50 (two
--ball-vel of one NAME are refused). --threads only with --backend omp or auto.
A map's four files appear together when it is done: a failure or a signal (Ctrl-C) leaves the
maps done before it, and nothing of the one it was on.
JSON sidecar fields (and --json on stdout: {"maps": [ ... ]}):
  grid              {x_min, x_max, y_min, y_max, res, nx, ny} [m]
  ball_pos          [x, y] [m];  ball_vel [vx, vy] [m/s];  robot_vel [vx, vy] [m/s]
  mode              pursuit | intercept | best
  backend, threads  where the grid was evaluated (cuda: one device thread per cell)
  compute_seconds   the grid evaluation alone [s]
  time_min, time_max, cells, cells_with_time
  files             {png, svg, csv, json}
  params            the parameters used, in the --params schema
Cells outside the field and its boundary, or overlapping the ball at the start, get no time.
Pass fields (--function pass|shoot|dribble --state FILE.json, the world state of possession --state,
with "ours"): one score a cell in [0, 1], higher is better, 0 where excluded or infeasible (empty in
the figure where excluded), over the playing area at 10 cm unless --res, --grid or --full-field say
otherwise. Files NAME = the function: NAME.csv is x,y,score then the parts (pass: margin, ball_time,
receiver_time, interception_margin, shot_angle, kick_speed, chip, receiver; shoot: open_angle,
goal_angle, direction, goal_distance, ball_time; dribble: margin, carrier_time, opponent_time,
shot_angle, distance; s, m, rad, m/s); the figure marks the robots, the ball and the best points.
--best-points prints the best cell per area (text, or with --json {"points": [{"area", "pos",
"score", "parts"}]}). --attack: the goal we shoot at (+x: x = +length/2). --opponent: their limits.
Backends: serial, omp (OpenMP threads) and, in builds with CUDA, cuda (one GPU thread per cell,
running the same cell function compiled for the device). --backend auto takes cuda when a CUDA
device answers (ssltool --version lists them), else omp.)";

// The largest --res [m]: coarser than a metre shows nothing of the field.
constexpr double kMaxRes = 1.0;

void setup(CLI::App& app, Options& o) {
  CLI::Option* grid =
      app.add_option("--grid", o.grid, "XMIN:XMAX:YMIN:YMAX of the cell centres [m] (default -2:2:-1.5:3)");
  o.res_option = app.add_option("--res", o.res, "Cell size [m] (pass fields: 0.1 unless given)")
      ->transform(numberIn<double>({0.0, kMaxRes, true, false, "m"}))
      ->capture_default_str();
  app.add_flag("--full-field", o.full_field, "The whole field with its boundary (instead of --grid)")->excludes(grid);
  o.pursuit_options.push_back(
      app.add_option("--ball-pos", o.ball_pos, "Ball start position X,Y [m]")->capture_default_str());
  o.pursuit_options.push_back(app.add_option(
      "--ball-vel", o.ball_vel, "Ball velocity VX,VY [m/s]; repeat for one map each (default 0,0.5 and 0,1.5)"));
  o.pursuit_options.push_back(
      app.add_option("--robot-vel", o.robot_vel, "Robot start velocity VX,VY in every cell [m/s]")->capture_default_str());
  o.pursuit_options.push_back(app.add_option("--mode", o.mode, "pursuit | intercept | best")
                                  ->check(oneOf({"pursuit", "intercept", "best"}))
                                  ->capture_default_str());
  app.add_option("--function", o.function, "pursuit (the time maps) | pass | shoot | dribble (the point fields)")
      ->check(oneOf({"pursuit", "pass", "shoot", "dribble"}))
      ->capture_default_str();
  o.state_option = app.add_option("--state", o.state, "The world state of a pass field (JSON with \"ours\"), a file or -");
  o.pass_options.push_back(o.state_option);
  o.pass_options.push_back(
      app.add_option("--carrier", o.carrier, "Our robot with the ball (its id); default: our robot nearest to the ball")
          ->transform(numberIn<int>({0.0, static_cast<double>(kMaxRobotId)})));
  o.pass_options.push_back(app.add_option("--attack", o.attack, "+x | -x: the goal our team shoots at")
                               ->check(oneOf({"+x", "-x"}))
                               ->capture_default_str());
  o.pass_options.push_back(
      app.add_option("--opponent", o.opponent, "Opponent profile (their limits): a built-in name or a profile JSON file")
          ->capture_default_str());
  o.pass_options.push_back(
      app.add_flag("--best-points", o.best_points, "Print the best point of each area (with --json: as JSON)"));
  app.add_option("--backend", o.backend, "auto | serial | omp | cuda (auto: cuda when a device answers, else omp)")
      ->check(oneOf({"auto", "serial", "omp", "cuda"}))
      ->capture_default_str();
  o.threads_option = addThreadsOption(app, o.threads, "OpenMP threads (0: all cores); with --backend omp or auto");
  app.add_option("--out", o.out, "Directory for the figures and data")->capture_default_str();
  app.add_flag("--json", o.json, "Print the sidecars as JSON on stdout instead of text");
  app.footer(std::string(kFooter) + "\n" + boundsHelpText());
}

PredictMode parseMode(const std::string& s) {
  return s == "intercept" ? PredictMode::kIntercept : s == "best" ? PredictMode::kBest : PredictMode::kPursuit;
}

Backend chooseBackend(const std::string& name, bool threads_given) {
  if (threads_given && (name == "serial" || name == "cuda")) {
    throw InputError(fmt::format("--threads: not with --backend {} (serial runs one thread, cuda one device thread "
                                 "a cell); use --backend omp or auto", name));
  }
  if (name == "serial") return Backend::kSerial;
  if (name == "omp") return Backend::kOmp;
  const BackendInfo info = backendInfo();
  if (name == "cuda") {
    if (!info.cuda_compiled) throw std::runtime_error("--backend cuda: this build has no CUDA backend (no nvcc at build time)");
    if (info.cuda_devices == 0) throw std::runtime_error("--backend cuda: no CUDA device answers (" + info.cuda_status + ")");
    return Backend::kCuda;
  }
  // auto: the CUDA backend when a device answers, else OpenMP on all cores.
  return info.cuda_devices > 0 ? Backend::kCuda : Backend::kOmp;
}

GridSpec parseGrid(const Options& o, const Params& params) {
  if (o.full_field) {
    const FieldGeometry& f = params.field;
    const double hx = 0.5 * f.length + f.boundary_width_goal, hy = 0.5 * f.width + f.boundary_width_touch;
    return makeGrid(-hx, hx, -hy, hy, o.res, "--full-field");
  }
  if (o.grid.empty()) return makeGrid(-2.0, 2.0, -1.5, 3.0, o.res, "--res");
  const auto v = parseNumbers(o.grid, ':', 4);
  if (!v) throw InputError(fmt::format("--grid: expected XMIN:XMAX:YMIN:YMAX, got {}", quotedValue(o.grid)));
  return makeGrid((*v)[0], (*v)[1], (*v)[2], (*v)[3], o.res, "--grid");
}

// The name of a map's files (kFooter): MODE_vxVX_vyVY, velocities to the centimetre per second.
std::string mapName(const std::string& mode, const Vec2& ball_vel) {
  return fmt::format("{}_vx{:.2f}_vy{:.2f}", mode, ball_vel.x(), ball_vel.y());
}

json partsJson(PassFunction function, const PassCellResult& cell) {
  json parts = json::object();
  const auto names = passPartNames(function);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double v = cell.parts[k];
    parts[std::string(names[k])] = std::isfinite(v) ? json(v) : json(nullptr);
  }
  return parts;
}

void runPassField(const Options& o, const Context& ctx) {
  const PassFunction function = passFunctionFromString(o.function, "--function");
  for (const CLI::Option* option : o.pursuit_options) {
    if (given(option)) {
      throw InputError(fmt::format("{}: only with --function pursuit (a pass field reads the ball from --state)",
                                   option->get_name()));
    }
  }
  if (o.state.empty()) throw InputError(fmt::format("--function {}: needs --state FILE.json (a world state)", o.function));
  const std::string label = fmt::format("--state {}: ", o.state);
  WorldState state = parseWorldState(readTextInput("--state", o.state), label);
  markGoalies(state, GoalieIds{});
  validatePossessionState(state, ctx.params.field, label);
  const OpponentProfile opponent = loadOpponentProfile(o.opponent);
  GridSpec grid;
  const double res = given(o.res_option) ? o.res : 0.1;
  if (o.full_field || !o.grid.empty()) {
    Options with_res = o;
    with_res.res = res;
    grid = parseGrid(with_res, ctx.params);
  } else {  // the playing area: cell centres half a cell inside the field lines
    const double hx = 0.5 * ctx.params.field.length - 0.5 * res, hy = 0.5 * ctx.params.field.width - 0.5 * res;
    grid = makeGrid(-hx, hx, -hy, hy, res, "--res");
  }
  const Backend backend = chooseBackend(o.backend, given(o.threads_option));
  std::filesystem::create_directories(o.out);
  const std::string base = (std::filesystem::path(o.out) / o.function).string();
  HeatmapFiles files(base);

  const PassSetup setup{ctx.params.pass, ctx.params.ball,   ctx.params.robot,           opponent.robot,
                        opponent.reaction_delay, ctx.params.field, o.attack == "-x" ? -1.0 : 1.0};
  const auto frame_start = std::chrono::steady_clock::now();
  const PassFrame frame = makePassFrame(
      makePassContext(setup, state, o.carrier >= 0 ? std::optional<int>(o.carrier) : std::nullopt, label), o.threads);
  const double frame_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - frame_start).count();
  const PassFieldResult result = computePassField(frame, function, grid, backend, o.threads);
  const PassContext& pc = frame.context();
  const std::vector<BestPoint> points =
      bestPoints(grid, result.cells, passAreas(pc.pass, pc.field, pc.attack_sign), pc.pass.exclusion_size);

  // The figure: scores, empty where excluded; robots, ball and best points on top.
  HeatmapFigure fig;
  fig.title = fmt::format("{} score, {} attacking {}, carrier {}", o.function, toString(*state.ours), o.attack,
                          pc.carrier >= 0 ? std::to_string(pc.our[pc.carrier].id) : "none");
  fig.colorbar_label = o.function + " score";
  fig.nx = grid.nx;
  fig.ny = grid.ny;
  fig.x_min = grid.x_min;
  fig.y_min = grid.y_min;
  fig.res = grid.res;
  fig.field = ctx.params.field;
  const std::vector<double> scores = passScores(result.cells);
  fig.values = scores;
  for (std::size_t k = 0; k < result.cells.size(); ++k) {
    if (std::isnan(result.cells[k].parts[0])) fig.values[k] = std::numeric_limits<double>::quiet_NaN();
  }
  for (const RobotState& r : state.robots) {
    fig.markers.push_back({r.team == *state.ours ? HeatmapMarker::Kind::kOurRobot : HeatmapMarker::Kind::kTheirRobot,
                           r.pos, ctx.params.field.robot_radius, ""});
  }
  fig.markers.push_back({HeatmapMarker::Kind::kBall, pc.ball_pos, 0.0, ""});
  for (const BestPoint& p : points) fig.markers.push_back({HeatmapMarker::Kind::kPoint, p.pos, 0.0, p.area});

  // The CSV: x,y,score, then the parts.
  const auto names = passPartNames(function);
  std::vector<std::vector<double>> part_values(names.size(), std::vector<double>(result.cells.size()));
  for (std::size_t k = 0; k < result.cells.size(); ++k) {
    for (std::size_t p = 0; p < names.size(); ++p) part_values[p][k] = result.cells[k].parts[p];
  }
  std::vector<HeatmapColumn> columns = {{"score", "{:.6f}", &scores}};
  for (std::size_t p = 0; p < names.size(); ++p) columns.push_back({names[p], "{:.6f}", &part_values[p]});

  json points_json = json::array();
  for (const BestPoint& p : points) {
    points_json.push_back({{"area", p.area}, {"pos", {p.pos.x(), p.pos.y()}}, {"score", p.cell.score},
                           {"parts", partsJson(function, p.cell)}});
  }
  std::size_t feasible = 0;
  double score_max = 0;
  for (double v : scores) {
    feasible += v > 0 ? 1 : 0;
    score_max = std::max(score_max, v);
  }
  json sidecar = {
      {"grid",
       {{"x_min", grid.x_min}, {"x_max", grid.x_max()}, {"y_min", grid.y_min}, {"y_max", grid.y_max()},
        {"res", grid.res}, {"nx", grid.nx}, {"ny", grid.ny}}},
      {"function", o.function},
      {"ours", toString(*state.ours)},
      {"attack", o.attack},
      {"carrier", pc.carrier >= 0 ? json(pc.our[pc.carrier].id) : json(nullptr)},
      {"opponent", opponent.name},
      {"backend", toString(result.backend)},
      {"threads", result.threads},
      {"frame_seconds", frame_seconds},
      {"compute_seconds", result.compute_seconds},
      {"cells", grid.cells()},
      {"cells_feasible", feasible},
      {"score_max", score_max},
      {"points", points_json},
      {"files", {{"png", base + ".png"}, {"svg", base + ".svg"}, {"csv", base + ".csv"}, {"json", base + ".json"}}},
      {"params", toJson(ctx.params)}};
  files.write(fig, grid, columns, sidecar.dump(2) + "\n", o.threads);
  if (o.best_points) {
    if (o.json) {
      fmt::print("{}\n", json{{"points", points_json}}.dump());
    } else {
      for (const BestPoint& p : points) {
        fmt::print("{:<14} ({:6.2f}, {:6.2f}) m  score {:.3f}", p.area, p.pos.x(), p.pos.y(), p.cell.score);
        for (std::size_t k = 0; k < names.size(); ++k) fmt::print("  {} {:.3f}", names[k], p.cell.parts[k]);
        fmt::print("\n");
      }
    }
    return;
  }
  if (o.json) {
    fmt::print("{}\n", json{{"maps", json::array({sidecar})}}.dump());
  } else {
    fmt::print("{}: {} x {} cells, {:.4f} s on {} ({} thread{}) + {:.4f} s frame, {} feasible, best {:.3f} -> "
               "{}.{{png,svg,csv,json}}\n",
               o.function, grid.nx, grid.ny, result.compute_seconds, toString(result.backend), result.threads,
               result.threads == 1 ? "" : "s", frame_seconds, feasible, score_max, base);
  }
}

void run(const Options& o, const Context& ctx) {
  if (o.function != "pursuit") {
    runPassField(o, ctx);
    return;
  }
  for (const CLI::Option* option : o.pass_options) {
    if (given(option)) {
      throw InputError(fmt::format("{}: only with --function pass, shoot or dribble", option->get_name()));
    }
  }
  HeatmapRequest request;
  request.grid = parseGrid(o, ctx.params);
  request.ball_pos = parseVec2("--ball-pos", o.ball_pos);
  request.robot_vel = parseVec2("--robot-vel", o.robot_vel);
  request.mode = parseMode(o.mode);
  std::vector<Vec2> velocities;
  for (std::size_t i = 0; i < o.ball_vel.size(); ++i) {
    velocities.push_back(parseVec2("--ball-vel", o.ball_vel[i]));
    for (std::size_t k = 0; k < i; ++k) {
      // Two maps of one name would write the same files, the second over the first.
      if (mapName(o.mode, velocities[k]) == mapName(o.mode, velocities[i])) {
        throw InputError(fmt::format("--ball-vel: {} and {} give the same map, {}: give each velocity once",
                                     quotedValue(o.ball_vel[k]), quotedValue(o.ball_vel[i]),
                                     mapName(o.mode, velocities[i])));
      }
    }
  }
  if (velocities.empty()) velocities = {{0.0, 0.5}, {0.0, 1.5}};
  for (const Vec2& vel : velocities) {  // every map's request, before anything is computed
    request.ball_vel = vel;
    validateHeatmapRequest(request, ctx.params.field);
  }
  const Backend backend = chooseBackend(o.backend, given(o.threads_option));
  std::filesystem::create_directories(o.out);

  json maps = json::array();
  for (const Vec2& vel : velocities) {
    request.ball_vel = vel;
    const std::string name = mapName(o.mode, vel);
    // Only for a map that takes more than a second, at most five times a second.
    ProgressLine progress(ProgressLine::Finish::kErase, {std::chrono::seconds(1), std::chrono::milliseconds(200)});
    ProgressFn update;
    if (progress.enabled()) {
      update = [&progress, &name](double fraction) {
        if (progress.due()) progress.draw(fmt::format("ssltool heatmap: {}: {:3.0f}%", name, 100.0 * fraction));
      };
    }
    const std::string base = (std::filesystem::path(o.out) / name).string();
    HeatmapFiles files(base);  // before the compute: a directory that cannot be written fails first
    const HeatmapResult result = computeHeatmap(ctx.params, request, backend, o.threads, update);
    progress.finish();

    HeatmapFigure fig;
    fig.title = fmt::format("{} time, ball ({:.2f}, {:.2f}) m at ({:.2f}, {:.2f}) m/s, robot at ({:.2f}, {:.2f}) m/s",
                            o.mode, request.ball_pos.x(), request.ball_pos.y(), vel.x(), vel.y(),
                            request.robot_vel.x(), request.robot_vel.y());
    fig.nx = request.grid.nx;
    fig.ny = request.grid.ny;
    fig.x_min = request.grid.x_min;
    fig.y_min = request.grid.y_min;
    fig.res = request.grid.res;
    fig.values = result.time;
    fig.has_arrow = true;
    fig.arrow_from = request.ball_pos;
    fig.arrow_vec = vel;
    if (o.full_field) fig.field = ctx.params.field;
    double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
    std::size_t with_time = 0;
    for (double t : result.time) {
      if (std::isnan(t)) continue;
      t_min = std::min(t_min, t);
      t_max = std::max(t_max, t);
      ++with_time;
    }
    json sidecar = {
        {"grid",
         {{"x_min", request.grid.x_min}, {"x_max", request.grid.x_max()}, {"y_min", request.grid.y_min},
          {"y_max", request.grid.y_max()}, {"res", request.grid.res}, {"nx", request.grid.nx}, {"ny", request.grid.ny}}},
        {"ball_pos", {request.ball_pos.x(), request.ball_pos.y()}},
        {"ball_vel", {vel.x(), vel.y()}},
        {"robot_vel", {request.robot_vel.x(), request.robot_vel.y()}},
        {"mode", o.mode},
        {"backend", toString(result.backend)},
        {"threads", result.threads},
        {"compute_seconds", result.compute_seconds},
        {"cells", request.grid.cells()},
        {"cells_with_time", with_time},
        {"time_min", with_time > 0 ? json(t_min) : json(nullptr)},
        {"time_max", with_time > 0 ? json(t_max) : json(nullptr)},
        {"files", {{"png", base + ".png"}, {"svg", base + ".svg"}, {"csv", base + ".csv"}, {"json", base + ".json"}}},
        {"params", toJson(ctx.params)}};
    files.write(fig, request.grid, result.time, sidecar.dump(2) + "\n", o.threads);
    if (!o.json) {
      fmt::print("{}: {} x {} cells, {:.3f} s on {} ({} thread{}), time {:.3f} to {:.3f} s -> {}.{{png,svg,csv,json}}\n",
                 name, request.grid.nx, request.grid.ny, result.compute_seconds, toString(result.backend),
                 result.threads, result.threads == 1 ? "" : "s", t_min, t_max, base);
    }
    maps.push_back(std::move(sidecar));
  }
  if (o.json) fmt::print("{}\n", json{{"maps", maps}}.dump());
}

}  // namespace

Runner attachHeatmap(CLI::App& app) {
  auto options = std::make_shared<Options>();
  setup(app, *options);
  return [options](const Context& ctx) { run(*options, ctx); };
}

}  // namespace ssl::cli
