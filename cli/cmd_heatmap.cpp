// ssltool heatmap: pursuit-time maps over a grid (the paper's Fig. 6), on the serial, OpenMP or CUDA backend.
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
Backends: serial, omp (OpenMP threads) and, in builds with CUDA, cuda (one GPU thread per cell,
running the same cell function compiled for the device). --backend auto takes cuda when a CUDA
device answers (ssltool --version lists them), else omp.)";

// The largest --res [m]: coarser than a metre shows nothing of the field.
constexpr double kMaxRes = 1.0;

void setup(CLI::App& app, Options& o) {
  CLI::Option* grid =
      app.add_option("--grid", o.grid, "XMIN:XMAX:YMIN:YMAX of the cell centres [m] (default -2:2:-1.5:3)");
  app.add_option("--res", o.res, "Cell size [m]")
      ->transform(numberIn<double>({0.0, kMaxRes, true, false, "m"}))
      ->capture_default_str();
  app.add_flag("--full-field", o.full_field, "The whole field with its boundary (instead of --grid)")->excludes(grid);
  app.add_option("--ball-pos", o.ball_pos, "Ball start position X,Y [m]")->capture_default_str();
  app.add_option("--ball-vel", o.ball_vel, "Ball velocity VX,VY [m/s]; repeat for one map each (default 0,0.5 and 0,1.5)");
  app.add_option("--robot-vel", o.robot_vel, "Robot start velocity VX,VY in every cell [m/s]")->capture_default_str();
  app.add_option("--mode", o.mode, "pursuit | intercept | best")
      ->check(oneOf({"pursuit", "intercept", "best"}))
      ->capture_default_str();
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

void run(const Options& o, const Context& ctx) {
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
