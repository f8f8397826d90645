// Tests of the capture steps (lib/pipeline/capture_steps.hpp): ssl-vision's frames, each camera
// with its own t_capture, make a state each at once; grSim's four cameras with one t_capture make
// one step, due after its fourth frame once a step of four has been seen; a short step is closed
// by the next time; a camera more than before joins without a state.
#include "ssltool/pipeline/capture_steps.hpp"

#include <catch2/catch.hpp>

namespace ssl {
namespace {

constexpr double kStep = 1.0 / 60.0;  // grSim's step [s]

TEST_CASE("ssl-vision frames, one camera a capture time, are each a step due at once after the first", "[pipeline]") {
  CaptureSteps steps;
  CHECK_FALSE(steps.open());
  CHECK_FALSE(steps.closedBy(0.0));
  // The first step: how many cameras a step has is not known yet, so it waits for the next time.
  CHECK_FALSE(steps.add(0, 10.000));
  CHECK(steps.open());
  CHECK(steps.closedBy(10.004));
  CHECK_FALSE(steps.closedBy(10.000));
  steps.close();
  // From then on one camera completes a step: each frame's state is due as soon as it is taken.
  const double times[] = {10.004, 10.008, 10.013, 10.017};
  int camera = 1;
  for (double t : times) {
    CHECK_FALSE(steps.closedBy(t));  // nothing open: the step before was handed on at once
    CHECK(steps.add(camera++ % 4, t));
    CHECK(steps.time() == t);
    steps.close();
  }
}

TEST_CASE("grSim's cameras with one capture time are one step, due after the last of them", "[pipeline]") {
  CaptureSteps steps;
  double t = 100.0;
  for (int cam = 0; cam < 4; ++cam) CHECK_FALSE(steps.add(cam, t));  // the first step: not known to be whole
  CHECK(steps.closedBy(t + kStep));
  steps.close();
  for (int k = 1; k <= 3; ++k) {
    t = 100.0 + k * kStep;
    for (int cam = 0; cam < 3; ++cam) {
      CHECK_FALSE(steps.closedBy(t));  // the step's own time never closes it
      CHECK_FALSE(steps.add(cam, t));
    }
    CHECK(steps.add(3, t));  // four cameras, as the step before: due now, nothing waits
    steps.close();
    CHECK_FALSE(steps.closedBy(t));
  }
  // A camera lost its packet: three of four, closed by the next time's first frame.
  t += kStep;
  for (int cam : {0, 1, 3}) CHECK_FALSE(steps.add(cam, t));
  CHECK(steps.open());
  CHECK(steps.closedBy(t + kStep));
  steps.close();
  // The step after a short one is due at three cameras; the fourth joins it without a state of its own.
  t += kStep;
  for (int cam = 0; cam < 2; ++cam) CHECK_FALSE(steps.add(cam, t));
  CHECK(steps.add(2, t));
  steps.close();
  CHECK_FALSE(steps.add(3, t));
  CHECK_FALSE(steps.open());
  // ... and it counts: the next step waits for four again.
  t += kStep;
  for (int cam = 0; cam < 3; ++cam) CHECK_FALSE(steps.add(cam, t));
  CHECK(steps.add(3, t));
}

TEST_CASE("a frame of an earlier time closes the open step and a clock reset starts a new one", "[pipeline]") {
  CaptureSteps steps;
  CHECK_FALSE(steps.add(0, 50.0));
  CHECK(steps.closedBy(49.99));  // a late frame of another camera: the open step is handed on first
  steps.close();
  // The clock restarted: a new step at the earlier time, whole with one camera as the one before.
  CHECK(steps.add(1, 3.0));
  CHECK(steps.open());
  CHECK(steps.time() == 3.0);
}

}  // namespace
}  // namespace ssl
