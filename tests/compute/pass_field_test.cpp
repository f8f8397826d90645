#include "ssltool/compute/pass_field.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "pass/pass_support.hpp"
#include "support/property.hpp"

#include "ssltool/compute/backends.hpp"

namespace ssl {
namespace {

// The 10 cm full-field grid of Division A (the 10,800-cell pass field).
GridSpec fullField10cm() { return makeGrid(-5.95, 5.95, -4.45, 4.45, 0.1, "test"); }

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST_CASE("the pass fields: serial and OpenMP agree bit for bit, and each cell is passFieldCell's") {
  const PassSetup setup = test::defaultPassSetup();
  const PassFrame frame = makePassFrame(makePassContext(setup, test::elevenVersusEleven(), 6, "test: "), 2);
  const GridSpec grid = fullField10cm();
  REQUIRE(grid.cells() == 120u * 90u);
  for (PassFunction f : {PassFunction::kPass, PassFunction::kShoot, PassFunction::kDribble}) {
    CAPTURE(toString(f));
    const PassFieldResult serial = computePassField(frame, f, grid, Backend::kSerial, 1);
    const PassFieldResult omp = computePassField(frame, f, grid, Backend::kOmp, 2);
    REQUIRE(serial.cells.size() == grid.cells());
    std::size_t mismatches = 0, positive = 0;
    for (std::size_t k = 0; k < grid.cells(); ++k) {
      const PassCellResult& a = serial.cells[k];
      const PassCellResult& b = omp.cells[k];
      bool same = sameBits(a.score, b.score);
      for (int p = 0; p < kPassParts; ++p) same = same && sameBits(a.parts[p], b.parts[p]);
      mismatches += same ? 0 : 1;
      positive += a.score > 0 ? 1 : 0;
    }
    CHECK(mismatches == 0);
    if (f != PassFunction::kDribble) CHECK(positive > 0);  // no dribble point beats opponents 1.2 m away
    const PassCellResult direct = passFieldCell(f, frame.context(), grid.cellCenter(37, 51));
    CHECK(sameBits(direct.score, serial.cells[51 * grid.nx + 37].score));
  }
}

TEST_CASE("the pass field's CUDA backend: within 1e-6 of the CPU's where a device answers") {
  const PassSetup setup = test::defaultPassSetup();
  const PassFrame frame = makePassFrame(makePassContext(setup, test::elevenVersusEleven(), 6, "test: "), 2);
  const GridSpec grid = fullField10cm();
  const BackendInfo info = backendInfo();
  if (info.cuda_devices == 0) {
    // No device here: the backend refuses with the runtime's or the build's word, never a wrong map.
    CHECK_THROWS_AS(computePassField(frame, PassFunction::kPass, grid, Backend::kCuda, 0), std::runtime_error);
    return;
  }
  for (PassFunction f : {PassFunction::kPass, PassFunction::kShoot, PassFunction::kDribble}) {
    const PassFieldResult cpu = computePassField(frame, f, grid, Backend::kOmp, 0);
    const PassFieldResult gpu = computePassField(frame, f, grid, Backend::kCuda, 0);
    REQUIRE(gpu.cells.size() == cpu.cells.size());
    double worst = 0;
    for (std::size_t k = 0; k < cpu.cells.size(); ++k) worst = std::max(worst, std::abs(cpu.cells[k].score - gpu.cells[k].score));
    CAPTURE(toString(f));
    CHECK(worst <= 1e-6);
  }
}

TEST_CASE("pass function names") {
  CHECK(passFunctionFromString("shoot", "--function") == PassFunction::kShoot);
  CHECK_THROWS_WITH(passFunctionFromString("lob", "--function"),
                    "--function: expected pass, shoot or dribble, got \"lob\"");
  CHECK(passPartNames(PassFunction::kPass).size() == static_cast<std::size_t>(partCount(PassFunction::kPass)));
  CHECK(passPartNames(PassFunction::kShoot).size() == static_cast<std::size_t>(partCount(PassFunction::kShoot)));
}

}  // namespace
}  // namespace ssl
