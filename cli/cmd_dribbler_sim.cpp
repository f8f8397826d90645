// ssltool dribbler-sim: the paper's 2-DOF dribbler contact model, its metrics, sweeps and figures.
#include <cmath>
#include <optional>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/dribbler/sweep.hpp"
#include "ssltool/formats/csv_writer.hpp"
#include "ssltool/plot/figure.hpp"

namespace ssl::cli {
namespace {

using nlohmann::json;

struct Options {
  double m = 0, k1 = 0, k2 = 0, c1 = 0, c2 = 0, v0 = 0, f = 0, dt = 0;
  std::string M;
  double t_end = 2.0;
  std::string method = "rk4";
  double tolerance = 1e-10;
  bool json = false;
  std::string csv, plot;
  std::vector<std::string> sweeps;
  std::string metric = "settle_time";
  int threads = 0;
  bool pivot = false;
  PivotBar bar{0.1, 0.06, 0.03, 0.04, 0.16, 0.032};
  std::vector<std::pair<std::string, CLI::Option*>> given;  // parameter flags, to know which were set
  CLI::Option* tolerance_option = nullptr;
};

constexpr const char* kFooter = R"(Model (the paper's eqs. (1)-(2)), ball m at x1, dribbler M at x2, SI units:
  contact (x1 - x2 >= 0):  m x1'' = f - k1 (x1 - x2) - c1 (x1' - x2')
                           M x2'' = -k2 x2 - c2 x2' + k1 (x1 - x2) + c1 (x1' - x2')
  separated (x1 - x2 < 0): m x1'' = f,  M x2'' = -k2 x2 - c2 x2'
  t = 0: x1 = x2 = 0, x1' = v0, x2' = 0. Defaults: the dribbler section of data/params (Table 1).
Metrics (text, and --json as {"runs": [ {M, m, k1, k2, c1, c2, v0, f, dt, t_end, method, max_gap,
bounces, x1_peak, x1_steady, settle_time, steps}, ... ]}):
  max_gap      largest x2 - x1 while separated [m]     bounces      contact -> separation count
  x1_peak      largest x1 [m]                          x1_steady    f/k2 + f/k1 [m]
  settle_time  last time with |x1 - x1_steady| > 5e-5 m [s], 0 if never
--pivot: the dribbler as a rigid bar on a pivot, reduced to the 1-DOF model (small angles):
  I = bar_mass bar_length^2 / 12 + bar_mass pivot_offset^2   (about the pivot)
  M = I / L^2,  k2 = k_theta / L^2,  c2 = c_theta / L^2      (L = contact_distance)
--pivot takes the place of --M, --k2 and --c2 (and of sweeping them); the --bar-* options,
--pivot-offset, --contact-distance, --k-theta and --c-theta need it.
--sweep NAME=START:STOP:N (NAME: m M k1 k2 c1 c2 v0 f dt; repeat with another NAME for a 2D sweep).
--plot: no sweep, x1 over time per M (the paper's Fig. 2); one sweep, --metric over the parameter;
two sweeps, a heatmap of --metric. --tolerance only with --method adaptive.)";

void setup(CLI::App& app, Options& o) {
  // The model's numbers: any finite number here, their ranges checked by validateDribbler (as those
  // of --params are).
  auto param = [&](const char* flag, double& slot, const char* help) {
    CLI::Option* option = app.add_option(flag, slot, help)->transform(numberIn<double>(kAnyNumber));
    o.given.emplace_back(flag, option);
    return option;
  };
  param("--m", o.m, "Ball mass [kg]");
  CLI::Option* mass =
      app.add_option("--M", o.M, "Dribbler masses, a comma list [kg] (default 0.05,0.15,0.25)");
  o.given.emplace_back("--M", mass);
  param("--k1", o.k1, "Contact stiffness [N/m]");
  CLI::Option* k2 = param("--k2", o.k2, "Suspension stiffness [N/m]");
  param("--c1", o.c1, "Contact damping [N*s/m]");
  CLI::Option* c2 = param("--c2", o.c2, "Suspension damping [N*s/m]");
  param("--v0", o.v0, "Ball speed at first contact [m/s]");
  param("--f", o.f, "Force pushing the ball into the bar [N]");
  param("--dt", o.dt, "Time step [s] (RK4 step; largest adaptive step)");
  app.add_option("--t-end", o.t_end, "Simulated time [s]")->transform(numberIn<double>(kAnyNumber))->capture_default_str();
  app.add_option("--method", o.method, "rk4 (fixed step, contact switch located in the step) | adaptive (Dormand-Prince 5(4))")
      ->check(oneOf({"rk4", "adaptive"}))
      ->capture_default_str();
  o.tolerance_option = app.add_option("--tolerance", o.tolerance, "With --method adaptive: per-step error bound")
                           ->transform(numberIn<double>(positive()))
                           ->capture_default_str();
  app.add_flag("--json", o.json, "Print {\"runs\": [...]} as JSON");
  app.add_option("--csv", o.csv, "Write t,M,x1,x2,v1,v2,contact for every step of every run (no sweeps)");
  app.add_option("--plot", o.plot, "Figure FILE.png or FILE.svg");
  CLI::Option* sweep =
      app.add_option("--sweep", o.sweeps, "NAME=START:STOP:N, both ends included; repeat for a 2D sweep (two names)");
  app.add_option("--metric", o.metric, "Metric plotted for sweeps")
      ->check(oneOf({"max_gap", "bounces", "x1_peak", "settle_time"}))
      ->capture_default_str()
      ->needs(sweep);
  addThreadsOption(app, o.threads, "OpenMP threads for several runs (0: all)");
  // --pivot sets M, k2 and c2: giving them too would be ignored, so it is refused.
  CLI::Option* pivot =
      app.add_flag("--pivot", o.pivot, "Model the dribbler as a bar on a pivot (sets M, k2, c2; see below)")
          ->excludes(mass)
          ->excludes(k2)
          ->excludes(c2);
  for (auto [flag, slot, help] : {std::tuple{"--bar-mass", &o.bar.bar_mass, "--pivot: bar mass [kg]"},
                                  std::tuple{"--bar-length", &o.bar.bar_length, "--pivot: bar length [m]"},
                                  std::tuple{"--pivot-offset", &o.bar.pivot_offset, "--pivot: pivot to the bar's centre of mass [m]"},
                                  std::tuple{"--contact-distance", &o.bar.contact_distance, "--pivot: pivot to the ball contact point L [m]"},
                                  std::tuple{"--k-theta", &o.bar.k_theta, "--pivot: mount stiffness [N*m/rad]"},
                                  std::tuple{"--c-theta", &o.bar.c_theta, "--pivot: mount damping [N*m*s/rad]"}}) {
    app.add_option(flag, *slot, help)->transform(numberIn<double>(kAnyNumber))->capture_default_str()->needs(pivot);
  }
  app.footer(std::string(kFooter) + "\n" + boundsHelpText());
}

bool paramGiven(const Options& o, std::string_view flag) {
  for (const auto& [name, opt] : o.given) {
    if (name == flag) return opt->count() > 0;
  }
  return false;
}

std::vector<double> parseList(std::string_view option, const std::string& text) {
  auto values = parseNumbers(text, ',');
  if (!values) throw InputError(fmt::format("{}: expected a comma list of numbers, got {}", option, quotedValue(text)));
  return std::move(*values);
}

double metricOf(const DribblerMetrics& m, const std::string& name) {
  if (name == "max_gap") return m.max_gap;
  if (name == "bounces") return m.bounces;
  if (name == "x1_peak") return m.x1_peak;
  return m.settle_time;
}

std::string metricLabel(const std::string& name) {
  if (name == "max_gap") return "max_gap [m]";
  if (name == "bounces") return "bounces";
  if (name == "x1_peak") return "x1_peak [m]";
  return "settle_time [s]";
}

json runJson(const DribblerCase& c, const DribblerRun& r) {
  const DribblerMetrics& m = r.metrics;
  return json{{"M", c.model.M}, {"m", c.model.m}, {"k1", c.model.k1}, {"k2", c.model.k2}, {"c1", c.model.c1},
              {"c2", c.model.c2}, {"v0", c.model.v0}, {"f", c.model.f}, {"dt", c.options.dt},
              {"t_end", c.options.t_end}, {"method", c.options.method == DribblerMethod::kRk4 ? "rk4" : "adaptive"},
              {"max_gap", m.max_gap}, {"bounces", m.bounces}, {"x1_peak", m.x1_peak}, {"x1_steady", m.x1_steady},
              {"settle_time", m.settle_time}, {"steps", m.steps}};
}

void writePlot(const Options& o, const std::vector<SweepAxis>& axes, const std::vector<DribblerCase>& cases,
               const std::vector<DribblerRun>& runs) {
  if (axes.size() == 2) {
    const SweepAxis &ax = axes[0], &ay = axes[1];  // x: first sweep (slowest), y: second
    const bool single_mass = ax.name == "M" || ay.name == "M" || cases.size() == ax.values.size() * ay.values.size();
    if (!single_mass) {
      throw InputError("--plot: a heatmap of two sweeps needs one M: sweep M, or give --M with one value");
    }
    HeatmapFigure fig;
    fig.title = fmt::format("dribbler {} over {} and {}", o.metric, ax.name, ay.name);
    fig.x_label = ax.name;
    fig.y_label = ay.name;
    fig.colorbar_label = metricLabel(o.metric);
    fig.nx = ax.values.size();
    fig.ny = ay.values.size();
    fig.x_min = ax.values.front();
    fig.y_min = ay.values.front();
    fig.res = fig.nx > 1 ? ax.values[1] - ax.values[0] : 1.0;
    fig.y_res = fig.ny > 1 ? ay.values[1] - ay.values[0] : 1.0;
    fig.equal_aspect = false;
    fig.values.resize(fig.nx * fig.ny);
    for (std::size_t i = 0; i < fig.nx; ++i)
      for (std::size_t j = 0; j < fig.ny; ++j) fig.values[j * fig.nx + i] = metricOf(runs[i * fig.ny + j].metrics, o.metric);
    writeHeatmapFigure(fig, o.plot);
    return;
  }
  LinePlotFigure fig;
  if (axes.empty()) {
    fig.title = "position of the ball m over time (the paper's Fig. 2)";
    fig.x_label = "t [s]";
    fig.y_label = "x1 [mm]";
    for (std::size_t k = 0; k < runs.size(); ++k) {
      LineSeries s{fmt::format("M = {} kg", cases[k].model.M), {}, {}};
      for (const DribblerState& st : runs[k].states) {
        s.x.push_back(st.t);
        s.y.push_back(st.x1 * 1e3);
      }
      fig.series.push_back(std::move(s));
    }
  } else {
    const SweepAxis& ax = axes[0];
    fig.title = fmt::format("dribbler {} over {}", o.metric, ax.name);
    fig.x_label = ax.name;
    fig.y_label = metricLabel(o.metric);
    const std::size_t per_curve = ax.values.size();
    for (std::size_t start = 0; start < runs.size(); start += per_curve) {
      LineSeries s{ax.name == "M" ? "" : fmt::format("M = {} kg", cases[start].model.M), {}, {}};
      for (std::size_t k = 0; k < per_curve; ++k) {
        s.x.push_back(ax.values[k]);
        s.y.push_back(metricOf(runs[start + k].metrics, o.metric));
      }
      fig.series.push_back(std::move(s));
    }
  }
  writeLinePlotFigure(fig, o.plot);
}

void run(const Options& o, const Context& ctx) {
  const DribblerParams& p = ctx.params.dribbler;
  DribblerModel model{p.m, p.M.front(), p.k1, p.k2, p.c1, p.c2, p.v0, p.f};
  DribblerRunOptions options;
  options.dt = p.dt;
  options.t_end = o.t_end;
  options.method = o.method == "adaptive" ? DribblerMethod::kAdaptive : DribblerMethod::kRk4;
  options.tolerance = o.tolerance;
  std::vector<double> masses = p.M;
  const struct {
    const char* flag;
    double value;
    double* slot;
  } overrides[] = {{"--m", o.m, &model.m},   {"--k1", o.k1, &model.k1}, {"--k2", o.k2, &model.k2},
                   {"--c1", o.c1, &model.c1}, {"--c2", o.c2, &model.c2}, {"--v0", o.v0, &model.v0},
                   {"--f", o.f, &model.f},   {"--dt", o.dt, &options.dt}};
  for (const auto& ov : overrides) {
    if (paramGiven(o, ov.flag)) *ov.slot = ov.value;
  }
  if (paramGiven(o, "--M")) masses = parseList("--M", o.M);
  if (given(o.tolerance_option) && options.method != DribblerMethod::kAdaptive) {
    throw InputError("--tolerance: only with --method adaptive (rk4 takes fixed steps of --dt)");
  }
  std::vector<SweepAxis> axes;
  for (const std::string& s : o.sweeps) {
    axes.push_back(parseSweep(s));
    const std::string& name = axes.back().name;
    if (o.pivot && (name == "M" || name == "k2" || name == "c2")) {
      throw InputError(fmt::format("--sweep {}: not with --pivot, which sets M, k2 and c2", shownValue(s)));
    }
    if (axes.size() == 2 && axes[0].name == name) {
      throw InputError(fmt::format("--sweep: {} swept twice ({} and {}): sweep two different parameters", name,
                                   quotedValue(o.sweeps[0]), quotedValue(s)));
    }
  }
  if (axes.size() > 2) throw InputError("--sweep: at most two sweeps");
  std::optional<PivotEquivalent> pivot;
  if (o.pivot) {
    pivot = pivotEquivalent(o.bar, "--");
    masses = {pivot->M};
    model.k2 = pivot->k2;
    model.c2 = pivot->c2;
  }
  for (double M : masses) {  // every mass, as --M names it
    DribblerModel with_mass = model;
    with_mass.M = M;
    validateDribbler(with_mass, options, "--");
  }
  if (!o.csv.empty() && !axes.empty()) throw InputError("--csv: only without --sweep (one file per run set)");
  if (!o.plot.empty() && axes.size() == 2) {
    bool sweeps_mass = axes[0].name == "M" || axes[1].name == "M";
    if (!sweeps_mass && masses.size() != 1) {
      throw InputError("--plot: a heatmap of two sweeps needs one M: sweep M, or give --M with one value");
    }
  }
  // Everything that can refuse the input is checked: the output starts here.
  if (pivot && !o.json) {
    fmt::print("pivot bar: I = {:.6g} kg*m^2 about the pivot -> M = {:.6g} kg, k2 = {:.6g} N/m, c2 = {:.6g} N*s/m\n",
               pivot->inertia, pivot->M, pivot->k2, pivot->c2);
  }
  const bool record = axes.empty() && (!o.csv.empty() || !o.plot.empty());
  options.record = record;
  const std::vector<DribblerCase> cases = sweepCases(model, options, masses, axes);
  const std::vector<DribblerRun> runs = runDribblerCases(cases, o.threads);

  if (!o.csv.empty()) {
    CsvWriter csv(TextOutput::fileOrStdout(o.csv), {{"t", "{:.6f}"}, {"M"}, {"x1", "{:.9e}"}, {"x2", "{:.9e}"},
                                                    {"v1", "{:.9e}"}, {"v2", "{:.9e}"}, {"contact"}});
    for (std::size_t k = 0; k < runs.size(); ++k) {
      for (const DribblerState& s : runs[k].states) {
        csv.row(s.t, cases[k].model.M, s.x1, s.x2, s.v1, s.v2, s.contact ? 1 : 0);
      }
    }
    csv.commit();
  }
  if (!o.plot.empty()) writePlot(o, axes, cases, runs);

  if (o.json) {
    json list = json::array();
    for (std::size_t k = 0; k < runs.size(); ++k) list.push_back(runJson(cases[k], runs[k]));
    fmt::print("{}\n", json{{"runs", list}}.dump());
    return;
  }
  std::string header = fmt::format("{:>8}", "M [kg]");
  for (const SweepAxis& a : axes) {
    if (a.name != "M") header += fmt::format(" {:>10}", a.name);
  }
  fmt::print("{} {:>13} {:>8} {:>13} {:>15} {:>16}\n", header, "max_gap [mm]", "bounces", "x1_peak [mm]", "x1_steady [mm]",
             "settle_time [s]");
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const DribblerMetrics& m = runs[k].metrics;
    std::string row = fmt::format("{:>8.4g}", cases[k].model.M);
    for (const SweepAxis& a : axes) {
      if (a.name != "M") row += fmt::format(" {:>10.5g}", dribblerParameter(cases[k].model, cases[k].options, a.name));
    }
    fmt::print("{} {:>13.4f} {:>8} {:>13.4f} {:>15.4f} {:>16.4f}\n", row, m.max_gap * 1e3, m.bounces, m.x1_peak * 1e3,
               m.x1_steady * 1e3, m.settle_time);
  }
}

}  // namespace

Runner attachDribblerSim(CLI::App& app) {
  auto options = std::make_shared<Options>();
  setup(app, *options);
  return [options](const Context& ctx) { run(*options, ctx); };
}

}  // namespace ssl::cli
