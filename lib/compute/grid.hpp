// Evaluating one cell function over a regular grid, on a chosen compute backend.
//
// A grid of cell centres (x_min + i·res, y_min + j·res), i < nx, j < ny, in the field frame [m].
// The backend only decides how cells are scheduled: serial, OpenMP threads (rows handed out
// dynamically, core/parallel_for.hpp), or one CUDA device thread per cell. Every cell is computed by the same function
// with the same inputs whatever the backend and thread count: serial and OpenMP give identical
// results; CUDA runs the same SSL_HD source compiled by nvcc (compute/cuda_heatmap.cu), whose
// device math may differ from the host's in the last bits. evaluateGrid below is the CPU half;
// the heatmap's CUDA half is compute/cuda_backend.hpp (backends.hpp says whether one is built).
#pragma once

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <string_view>
#include <type_traits>
#include <vector>

#include "ssltool/core/host_device.hpp"
#include "ssltool/core/parallel_for.hpp"
#include "ssltool/core/vec2.hpp"

namespace ssl {

struct GridSpec {
  double x_min = 0;  ///< centre of the first column [m]
  double y_min = 0;  ///< centre of the first row [m]
  double res = 0;    ///< cell size [m], > 0
  std::size_t nx = 0;
  std::size_t ny = 0;

  SSL_HD Vec2 cellCenter(std::size_t i, std::size_t j) const {
    return {x_min + static_cast<double>(i) * res, y_min + static_cast<double>(j) * res};
  }
  SSL_HD double x_max() const { return x_min + static_cast<double>(nx - 1) * res; }
  SSL_HD double y_max() const { return y_min + static_cast<double>(ny - 1) * res; }
  SSL_HD std::size_t cells() const { return nx * ny; }
};

/// Cells centred on x_min, x_min + res, …, up to x_max (both ends included when (x_max − x_min) is
/// a whole number of res, to 1e-9 of a cell); likewise in y.
/// @throws InputError naming `label` when a bound is not finite, res ≤ 0, a max below its min, or the
///         grid would exceed kMaxGridCells (100 million, core/bounds.hpp).
GridSpec makeGrid(double x_min, double x_max, double y_min, double y_max, double res, std::string_view label);

enum class Backend { kSerial, kOmp, kCuda };
std::string_view toString(Backend backend);

/// Called now and then with the fraction of rows done, from one thread; may be empty.
using ProgressFn = std::function<void(double fraction_done)>;

/// values[j·nx + i] = cell(cellCenter(i, j)) for every cell, on `backend` (kSerial or kOmp) with
/// `threads` OpenMP threads (0: all). Each row is computed, i = 0 to nx − 1, by its own copy of
/// `cell`, so a cell function may carry state from one cell to the next along a row (a warm start,
/// compute/heatmap.hpp): each row starts from `cell` as given, whatever thread runs it, and the
/// results do not depend on the backend or thread count. Copies on different threads run at once.
/// The values are what `cell` returns: double for the heatmaps, a cell's score with its parts for the
/// pass fields (compute/pass_field.hpp).
template <class CellFn, class Value = std::invoke_result_t<CellFn&, const Vec2&>>
std::vector<Value> evaluateGrid(const GridSpec& grid, Backend backend, int threads, const CellFn& cell,
                                const ProgressFn& progress = {}) {
  std::vector<Value> values(grid.cells());
  std::atomic<std::size_t> rows_done{0};
  auto row = [&](std::size_t j) {
    CellFn row_cell = cell;
    for (std::size_t i = 0; i < grid.nx; ++i) values[j * grid.nx + i] = row_cell(grid.cellCenter(i, j));
    const std::size_t done = rows_done.fetch_add(1, std::memory_order_relaxed) + 1;
    if (progress && (backend == Backend::kSerial || omp_get_thread_num() == 0)) {
      progress(static_cast<double>(done) / static_cast<double>(grid.ny));
    }
  };
  if (backend == Backend::kSerial) {
    for (std::size_t j = 0; j < grid.ny; ++j) row(j);
  } else {
    parallelFor<1>(grid.ny, threads, row);
  }
  return values;
}

}  // namespace ssl
