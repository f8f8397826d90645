#include "ssltool/predict/possession_json.hpp"

#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

namespace ssl {
namespace {

PossessionResult knownResult() {
  PossessionResult r;
  r.verdict = PossessionVerdict::kContested;
  RobotCatch ours;
  ours.team = TeamColor::kBlue;
  ours.id = 3;
  ours.time = 1.3630205828508960;
  ours.result.mode = PredictMode::kIntercept;
  ours.result.point = {-0.6027190250621784, 0.4322615340129563};
  r.our_best = ours;
  r.our_holder = RobotRef{TeamColor::kBlue, 3};
  r.margin = 0.1;
  RobotTimes times;
  times.chosen = ours;
  times.pursuit_time = 1.9436830777308067;
  times.intercept_time = ours.time;
  times.pursuit_point = {-0.9874587040491213, 0.9544082412095218};
  times.intercept_point = ours.result.point;
  r.robots = {times};
  return r;
}

}  // namespace

TEST_CASE("appendPossessionJson writes the verdict's fields in nlohmann's order, rounded", "[possession][json]") {
  std::string out;
  appendPossessionJson(out, knownResult(), 12.5);
  CHECK(out == R"({"holders":[{"id":3,"team":"blue"}],"margin":0.1,)"
               R"("our_best":{"id":3,"method":"intercept","point":[-0.6027,0.4323],"reaction_delay":0,"team":"blue","time":1.363021},)"
               R"("possession":"contested","t":12.5,"their_best":null})");
}

TEST_CASE("appendPossessionJson adds the opponent and every robot when asked, and full precision", "[possession][json]") {
  std::string out;
  appendPossessionJson(out, knownResult(), 0.0, {true, "slow-intercept", NumberPrecision::kFull});
  const nlohmann::json j = nlohmann::json::parse(out);
  CHECK(j["opponent"] == "slow-intercept");
  CHECK(j["our_best"]["time"].get<double>() == 1.3630205828508960);
  REQUIRE(j["robots"].size() == 1);
  CHECK(j["robots"][0]["pursuit"]["time"].get<double>() == 1.9436830777308067);
  CHECK(j["robots"][0]["intercept"]["point"][0].get<double>() == -0.6027190250621784);
  // The keys come in the order nlohmann's sorted objects wrote them: "opponent" between "margin" and
  // "our_best", "robots" between "possession" and "t".
  std::string keys;
  for (const auto& [key, value] : j.items()) keys += key + " ";
  CHECK(keys == "holders margin opponent our_best possession robots t their_best ");
  CHECK(j.dump() == out);  // compact, keys sorted: what nlohmann itself writes (its numbers in full too)
  std::string robot;
  for (const auto& [key, value] : j["robots"][0].items()) robot += key + " ";
  CHECK(robot == "id intercept method pursuit team time ");
}

}  // namespace ssl
