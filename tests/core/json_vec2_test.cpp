#include "ssltool/core/json_vec2.hpp"

#include <limits>

#include <catch2/catch.hpp>

namespace ssl {

using nlohmann::json;

TEST_CASE("vec2FromJson reads [x, y] and names the key in every error", "[core][json]") {
  CHECK(vec2FromJson(json::parse("[1.5, -2]"), "", "pos") == Vec2(1.5, -2.0));
  CHECK_THROWS_WITH(vec2FromJson(json::parse("[1, 2, 3]"), "line 3: ", "robots[0].pos"),
                    "line 3: robots[0].pos: expected [x, y], two numbers, got [1,2,3]");
  CHECK_THROWS_WITH(vec2FromJson(json::parse(R"([1, "a"])"), "", "ball_vel"),
                    R"(ball_vel: expected [x, y], two numbers, got [1,"a"])");
  CHECK_THROWS_WITH(vec2FromJson(json::parse("{}"), "s: ", "v"), "s: v: expected [x, y], two numbers, got {}");
  // JSON text holds no infinity; a json built in code can (and dumps it as null).
  CHECK_THROWS_WITH(vec2FromJson(json::array({0.0, std::numeric_limits<double>::infinity()}), "", "pos"),
                    "pos: expected a finite number, got null");
}

TEST_CASE("vec2ToJson writes [x, y] that vec2FromJson reads back", "[core][json]") {
  const Vec2 v(0.125, -3.0);
  CHECK(vec2ToJson(v).dump() == "[0.125,-3.0]");
  CHECK(vec2FromJson(vec2ToJson(v), "", "v") == v);
}

}  // namespace ssl
