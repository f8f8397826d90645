// The four files of one heatmap (issue #15, points 1 and 6): BASE.png and BASE.svg (the figure,
// plot/figure.hpp), BASE.csv (x,y,time: one row a cell, by y then x, [m] and [s], the time empty
// where there is none) and BASE.json (the sidecar, composed by the caller).
//
// All of them or none: HeatmapFiles opens the four temporaries when it is made, before the map is
// computed (an output directory that cannot be written fails first), and write() commits them
// together (core/atomic_file.hpp commitTogether). Destroyed before that (a failure) or killed by a
// signal, it leaves none of the four.
//
// Speed (issue #15, point 6): write() renders the figures while it formats the CSV, on up to
// `threads` threads (core/parallel_for.hpp: the PNG and the SVG one task, drawn one after the other
// since cairo numbers an SVG's images process-wide; the CSV in chunks of rows, joined in order), so
// that a second core shortens the output as it halves the compute. The bytes are the same on every
// thread count.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ssltool/compute/grid.hpp"
#include "ssltool/core/atomic_file.hpp"
#include "ssltool/plot/figure.hpp"

namespace ssl {

/// One CSV column of values a cell (NaN: an empty cell), after x,y.
struct HeatmapColumn {
  std::string_view name;
  std::string_view format;            ///< CsvColumn's format, e.g. "{:.6f}"
  const std::vector<double>* values;  ///< values[j·nx + i]
};

class HeatmapFiles {
 public:
  /// Opens the temporaries of `base` + ".png", ".svg", ".csv" and ".json".
  /// @throws std::runtime_error as AtomicFile (a missing or unwritable directory, a directory there).
  explicit HeatmapFiles(const std::string& base);

  /// Renders the figure and formats the cells' CSV from `grid` and `time` (values[j·nx + i], NaN:
  /// no time) on `threads` threads (0: all), writes them and `sidecar`, and commits the four.
  /// @pre called once; time.size() = grid.cells().
  /// @throws InputError / std::runtime_error as writeHeatmapFigure, std::runtime_error when a file
  ///         cannot be written; none of the four appears then.
  void write(const HeatmapFigure& figure, const GridSpec& grid, const std::vector<double>& time,
             std::string_view sidecar, int threads);

  /// The same with the CSV's columns x,y then `columns` (a pass field's score and parts).
  /// @pre called once; each column's values.size() = grid.cells().
  void write(const HeatmapFigure& figure, const GridSpec& grid, std::span<const HeatmapColumn> columns,
             std::string_view sidecar, int threads);

 private:
  AtomicFile png_, svg_, csv_, json_;
};

}  // namespace ssl
