// Tests of the capture time check (lib/pipeline/capture_time_check.hpp): not finite, negative and
// wild times are refused, a single wild one costs its own frame only, a clock reset within a day is
// plausible, and a new clock more than a day away is taken from its second frame on.
#include "ssltool/pipeline/capture_time_check.hpp"

#include <catch2/catch.hpp>
#include <limits>

namespace ssl {
namespace {

constexpr double kDay = kMaxCaptureJump_s;  // [s]

TEST_CASE("not finite or negative capture times are never plausible", "[pipeline]") {
  CaptureTimeCheck check;
  CHECK_FALSE(check.plausible(std::numeric_limits<double>::quiet_NaN()));
  CHECK_FALSE(check.plausible(std::numeric_limits<double>::infinity()));
  CHECK_FALSE(check.plausible(-std::numeric_limits<double>::infinity()));
  CHECK_FALSE(check.plausible(-0.001));
  CHECK_FALSE(check.clock());
  CHECK(check.plausible(0.0));  // grSim's clock starts at 0
  CHECK(check.clock() == 0.0);
  CHECK_FALSE(check.plausible(std::numeric_limits<double>::quiet_NaN()));
  CHECK(check.clock() == 0.0);
}

TEST_CASE("a single wild capture time is skipped and the frames after it are not", "[pipeline]") {
  CaptureTimeCheck check;
  CHECK(check.plausible(1700000000.0));  // ssl-vision: Unix time
  CHECK(check.plausible(1700000000.016));
  CHECK_FALSE(check.plausible(1e308));
  CHECK(check.plausible(1700000000.033));
  CHECK_FALSE(check.plausible(1700000000.05 + kDay + 1));  // a day and a second ahead
  CHECK_FALSE(check.plausible(3.0));                       // wild the other way, and not running on from it
  CHECK(check.plausible(1700000000.05));
  CHECK(check.clock() == 1700000000.05);
}

TEST_CASE("a clock reset within a day is plausible and a new clock beyond it is taken once it runs", "[pipeline]") {
  CaptureTimeCheck check;
  CHECK(check.plausible(500.0));
  CHECK(check.plausible(0.5));  // grSim restarted: the tracker starts over, the check lets it
  CHECK(check.plausible(0.5 + kDay));  // exactly a day on: still the same clock
  // A simulator followed by ssl-vision: its first frame is held, its second confirms the clock.
  CHECK_FALSE(check.plausible(1700000000.0));
  CHECK_FALSE(check.plausible(1700000000.0));  // the same time again does not run
  CHECK(check.plausible(1700000000.004));
  CHECK(check.plausible(1700000000.008));
  CHECK_FALSE(check.plausible(12.0));  // the old clock is gone
}

}  // namespace
}  // namespace ssl
