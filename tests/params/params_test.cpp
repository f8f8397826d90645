#include "ssltool/params/params.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {

using nlohmann::json;

// A JSON file in a folder of its own, removed with it at the end of the scope.
struct TempFile {
  test::TempDir dir{"params"};
  std::filesystem::path path;
  explicit TempFile(const std::string& text, const std::string& name = "params.json") : path(dir.path() / name) {
    std::ofstream(path) << text;
  }
};

std::string overlayError(const json& overlay) {
  try {
    overlayParams(Params::defaults(), overlay, "--params p.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("defaults hold the documented values", "[params]") {
  const Params p = Params::defaults();
  // data/params/ball.json, robot.json, pursuit.json, dribbler.json: TIGERs' ball model, ZJUNlict's
  // robot limits, the paper's Table 1; field-a.json: Division A.
  CHECK(p.ball.acc_slide == -3.0);
  CHECK(p.ball.acc_roll == -0.26);
  CHECK(p.ball.k_switch == 0.64);
  CHECK(p.robot.v_max == 3.0);
  CHECK(p.robot.a_max == 3.5);
  CHECK(p.pursuit.dt == 0.01);
  CHECK(p.dribbler.m == 0.046);
  CHECK(p.dribbler.k1 == 4000.0);
  CHECK(p.dribbler.f == 0.13524);
  REQUIRE(p.dribbler.M.size() == 3);
  CHECK(p.dribbler.M[2] == 0.25);
  CHECK(p.field.length == 12.0);  // Division A
}

TEST_CASE("an overlay changes only the keys it names", "[params]") {
  const Params p = overlayParams(Params::defaults(), json::parse(R"({"robot": {"v_max": 2.5}, "dribbler": {"M": [0.1]}})"), "t");
  CHECK(p.robot.v_max == 2.5);
  CHECK(p.robot.a_max == 3.5);
  REQUIRE(p.dribbler.M.size() == 1);
  CHECK(p.dribbler.M[0] == 0.1);
  CHECK(p.ball.acc_slide == -3.0);
  const Params q = overlayParams(Params::defaults(), json::parse(R"({"field": {"goal_width": 1.2}})"), "t");
  CHECK(q.field.goal_width == 1.2);
  CHECK(q.field.length == 12.0);
}

TEST_CASE("bad overlays are refused naming the file, the key and the value", "[params]") {
  CHECK(overlayError(json::parse(R"({"robot": {"v_max": "fast"}})")) ==
        "--params p.json: robot.v_max: expected a positive number, got \"fast\"");
  CHECK(overlayError(json::parse(R"({"robot": {"v_max": -1}})")) ==
        "--params p.json: robot.v_max: expected a positive number, got -1");
  CHECK(overlayError(json::parse(R"({"robot": {"v_max": 0}})")) ==
        "--params p.json: robot.v_max: expected a positive number, got 0");
  CHECK(overlayError(json::parse(R"({"ball": {"acc_roll": 0.3}})")) ==
        "--params p.json: ball.acc_roll: expected a negative number, got 0.3");
  CHECK(overlayError(json::parse(R"({"ball": {"k_switch": 1.5}})")) ==
        "--params p.json: ball.k_switch: expected a number in [0, 1], got 1.5");
  CHECK(overlayError(json::parse(R"({"robot": {"vmax": 3}})")) ==
        "--params p.json: robot.vmax: unknown key (robot has: v_max, a_max)");
  CHECK(overlayError(json::parse(R"({"robots": {}})")) ==
        "--params p.json: robots: unknown section (expected ball, robot, pursuit, field, dribbler, trackline, possession, pass, tracker, sim, referee or strategy)");
  CHECK(overlayError(json::parse(R"({"robot": 3})")) == "--params p.json: robot: expected an object, got 3");
  CHECK(overlayError(json::parse(R"({"robot": {"v_max": true}})")) ==
        "--params p.json: robot.v_max: expected a positive number, got true");
  CHECK(overlayError(json::parse(R"({"robot": {"v_max": null}})")) ==
        "--params p.json: robot.v_max: expected a positive number, got null");
  CHECK(overlayError(json::parse(R"({"dribbler": {"M": []}})")) ==
        "--params p.json: dribbler.M: expected a non-empty list of positive numbers, got []");
  CHECK(overlayError(json::parse(R"({"dribbler": {"M": [0.1, -2]}})")) ==
        "--params p.json: dribbler.M[1]: expected a positive number, got -2");
  CHECK(overlayError(json::parse(R"({"field": {"goal_width": 10}})")) ==
        "--params p.json: field.goal_width: expected at most field.width (9), got 10");
  CHECK(overlayError(json::parse("[1, 2]")) == "--params p.json: expected a JSON object at the top level, got [1,2]");
}

TEST_CASE("infinite and NaN values are refused", "[params]") {
  // JSON has no NaN or Infinity literal; a number too large for a double would be infinite.
  const TempFile file(R"({"robot": {"a_max": 1e999}})");
  CHECK_THROWS_WITH(loadParams({"A", file.path.string()}), Catch::Contains("not a finite number") && Catch::Contains("1e999"));
  // Values set in code (not through JSON) meet the same validation.
  Params p = Params::defaults();
  p.robot.a_max = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(validateParams(p, "code"), "code: robot.a_max: expected a positive number, got inf");
  p.robot.a_max = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(validateParams(p, "code"), "code: robot.a_max: expected a positive number, got NaN");
  const TempFile nan_file(R"({"robot": {"a_max": NaN}})", "nan.json");
  CHECK_THROWS_WITH(loadParams({"A", nan_file.path.string()}), Catch::Contains("not valid JSON"));
}

TEST_CASE("loadParams reads files and reports unreadable ones", "[params]") {
  const TempFile file(R"({"pursuit": {"w1": 0.25}})");
  const Params p = loadParams({"B", file.path.string()});
  CHECK(p.pursuit.w1 == 0.25);
  CHECK(p.field.length == 9.0);
  CHECK_THROWS_WITH(loadParams({"A", "/nonexistent/p.json"}),
                    "--params /nonexistent/p.json: cannot read the file: No such file or directory");
  const TempFile broken("{\"robot\": ", "broken.json");
  CHECK_THROWS_WITH(loadParams({"A", broken.path.string()}), Catch::StartsWith("--params " + broken.path.string() + ": not valid JSON"));
}

TEST_CASE("a field JSON file selects a venue's field", "[params][field]") {
  // A complete field description in the schema of data/params/field-a.json.
  const TempFile field(R"({"length": 10.0, "width": 7.0, "goal_width": 1.2, "goal_depth": 0.18,
    "defense_depth": 1.2, "defense_width": 2.4, "boundary_width_touch": 0.3, "boundary_width_goal": 0.3,
    "center_circle_radius": 0.5, "ball_radius": 0.0215, "robot_radius": 0.09})", "field.json");
  const Params p = loadParams({field.path.string(), ""});
  CHECK(p.field.length == 10.0);
  CHECK(p.field.defense_width == 2.4);
  const TempFile partial(R"({"length": 10.0})", "partial.json");
  CHECK_THROWS_WITH(loadParams({partial.path.string(), ""}), Catch::Contains("field.width: missing key"));
  CHECK_THROWS_AS(loadParams({"C", ""}), InputError);
}

TEST_CASE("toJson round-trips through overlayParams", "[params]") {
  Params changed = Params::defaults();
  changed.robot.v_max = 2.25;
  changed.dribbler.M = {0.07, 0.09};
  const Params back = overlayParams(Params::defaults(), toJson(changed), "round trip");
  CHECK(back.robot.v_max == 2.25);
  CHECK(back.dribbler.M == changed.dribbler.M);
  CHECK(toJson(back) == toJson(changed));
}

TEST_CASE("the sections' errors keep their order across sections", "[params]") {
  // Numbers of every section first, then lists, then relations between keys, whatever the sections' order.
  CHECK(overlayError(json::parse(R"({"dribbler": {"M": [-1]}, "tracker": {"ball_gate": -1}})")) ==
        "--params p.json: tracker.ball_gate: expected a positive number, got -1");
  CHECK(overlayError(json::parse(R"({"field": {"goal_width": 10}, "tracker": {"ball_gate": -1}})")) ==
        "--params p.json: tracker.ball_gate: expected a positive number, got -1");
  CHECK(overlayError(json::parse(R"({"field": {"goal_width": 10}, "dribbler": {"M": [-1]}})")) ==
        "--params p.json: dribbler.M[0]: expected a positive number, got -1");
}

TEST_CASE("every key is documented with a unit and a rule", "[params]") {
  const json all = toJson(Params::defaults());
  std::size_t keys = 0;
  for (const auto& [section, object] : all.items()) keys += object.size();
  CHECK(paramSpecs().size() == keys);
  for (const ParamSpec& spec : paramSpecs()) {
    CAPTURE(spec.key);
    CHECK_FALSE(spec.doc.empty());
    CHECK_FALSE(spec.rule.empty());
  }
  // In the order of --help: every section's numbers, then the lists.
  CHECK(paramSpecs().front().key == "ball.acc_slide");
  CHECK(paramSpecs()[paramSpecs().size() - 2].key == "strategy.push_speed");
  CHECK(paramSpecs().back().key == "dribbler.M");
}

TEST_CASE("every key has a range, and docs/bounds.md lists each as the library has it", "[params][bounds]") {
  const std::string docs = test::readFile(std::filesystem::path(SSL_SOURCE_DIR) / "docs" / "bounds.md");
  REQUIRE_FALSE(docs.empty());
  for (const ParamSpec& spec : paramSpecs()) {
    const std::string row = fmt::format("| `{}` | {} | {} | [{:g}, {:g}] |", spec.key, spec.unit.empty() ? "1" : spec.unit,
                                        spec.rule, spec.range.lo, spec.range.hi);
    INFO("the row docs/bounds.md needs: " << row);
    CHECK_THAT(docs, Catch::Contains(row + "\n"));
  }
}

TEST_CASE("parameters outside their bounds are refused, naming the bound", "[params][bounds]") {
  // The issue's cases: a step of 1e-17 s ran for tens of minutes, tracker noises of 1e200 gave
  // states at [null, null], limits near 0 made every time infinite.
  CHECK(overlayError(json::parse(R"({"pursuit": {"dt": 1e-17}})")) ==
        "--params p.json: pursuit.dt: expected at least 1e-09 s, got 1e-17");
  CHECK_THAT(overlayError(json::parse(R"({"pursuit": {"dt": 1e-6}})")),
             Catch::StartsWith("--params p.json: pursuit.dt: 1e-06 s makes 5.16308e+07 search steps"));
  CHECK(overlayError(json::parse(R"({"tracker": {"ball_accel_noise": 1e200}})")) ==
        "--params p.json: tracker.ball_accel_noise: expected at most 1000 m/s^1.5, got 1e+200");
  CHECK(overlayError(json::parse(R"({"tracker": {"robot_pos_noise": 1e-300}})")) ==
        "--params p.json: tracker.robot_pos_noise: expected at least 1e-06 m, got 1e-300");
  CHECK(overlayError(json::parse(R"({"robot": {"v_max": 1e-300}})")) ==
        "--params p.json: robot.v_max: expected at least 0.01 m/s, got 1e-300");
  CHECK(overlayError(json::parse(R"({"field": {"length": 1e9}})")) ==
        "--params p.json: field.length: expected at most 100 m, got 1000000000");
  CHECK(overlayError(json::parse(R"({"dribbler": {"M": [0.05, 1e308]}})")) ==
        "--params p.json: dribbler.M[1]: expected at most 100 kg, got 1e+308");
  CHECK(overlayError(json::parse(R"({"trackline": {"duration": 86400}})")) ==
        "--params p.json: trackline.duration: duration x imu_rate (the simulation steps) is 8.64e+07, more than the "
        "cap of 1e+07 (docs/bounds.md)");
  // At the ends of the ranges the parameters are taken.
  CHECK(overlayError(json::parse(R"({"robot": {"v_max": 20, "a_max": 0.01}, "ball": {"acc_roll": -0.01}})")) ==
        "(no error)");
}

TEST_CASE("a parameter file nested too deep is refused before it is parsed", "[params][bounds]") {
  const TempFile deep(std::string(100000, '[') + std::string(100000, ']'));
  CHECK_THROWS_WITH(loadParams({"A", deep.path.string()}),
                    "--params " + deep.path.string() + ": JSON nested deeper than 64 levels (line 1, column 65)");
  CHECK_THROWS_WITH(loadParams({deep.path.string(), ""}),
                    "--division " + deep.path.string() +
                        " (expected A, B or a field JSON file): JSON nested deeper than 64 levels (line 1, column 65)");
}

TEST_CASE("a Params is the prediction's parameters with the other sections", "[params]") {
  const Params p = Params::defaults();
  const PredictParams& prediction = p;
  CHECK(&prediction.ball == &p.ball);
  CHECK(prediction.field.length == 12.0);
  CHECK(toJson(p).size() == 12);  // ball, robot, pursuit, field, dribbler, trackline, possession, pass, tracker, sim, referee, strategy
  CHECK(p.referee.half_duration == 300.0);  // data/params/referee.json: the game controller's 5 min
}

}  // namespace ssl
