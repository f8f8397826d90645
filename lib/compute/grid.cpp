#include "ssltool/compute/grid.hpp"

#include <fmt/format.h>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"

namespace ssl {

GridSpec makeGrid(double x_min, double x_max, double y_min, double y_max, double res, std::string_view label) {
  for (double v : {x_min, x_max, y_min, y_max, res}) {
    if (!std::isfinite(v)) throw InputError(fmt::format("{}: expected finite numbers", label));
  }
  if (res <= 0) throw InputError(fmt::format("{}: the resolution must be positive, got {}", label, res));
  if (x_max < x_min || y_max < y_min) {
    throw InputError(fmt::format("{}: expected XMIN <= XMAX and YMIN <= YMAX, got {}:{}:{}:{}", label, x_min, x_max,
                                 y_min, y_max));
  }
  const double cols = std::floor((x_max - x_min) / res + 1e-9) + 1;
  const double rows = std::floor((y_max - y_min) / res + 1e-9) + 1;
  if (cols * rows > kMaxGridCells) {
    throw InputError(fmt::format("{}: {} x {} cells is more than 100 million, the cap (docs/bounds.md)", label, cols,
                                 rows));
  }
  return GridSpec{x_min, y_min, res, static_cast<std::size_t>(cols), static_cast<std::size_t>(rows)};
}

std::string_view toString(Backend backend) {
  switch (backend) {
    case Backend::kSerial: return "serial";
    case Backend::kOmp: return "omp";
    case Backend::kCuda: return "cuda";
  }
  return "";
}

}  // namespace ssl
