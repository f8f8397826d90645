#include "ssltool/compute/heatmap_files.hpp"

#include <array>
#include <cmath>
#include <optional>

#include "ssltool/core/error.hpp"
#include "ssltool/core/parallel_for.hpp"
#include "ssltool/formats/csv_writer.hpp"

namespace ssl {
namespace {

/// Rows of the CSV a task formats.
constexpr std::size_t kCsvRowsPerChunk = 64;

/// Rows [j0, j1) of the cells' CSV, with the header line when j0 = 0.
std::string csvRows(const GridSpec& grid, std::span<const HeatmapColumn> columns, std::size_t j0, std::size_t j1) {
  std::vector<CsvColumn> header = {{"x", "{:.4f}"}, {"y", "{:.4f}"}};
  for (const HeatmapColumn& c : columns) header.push_back({c.name, c.format});
  CsvWriter csv(TextOutput::memory(), std::span<const CsvColumn>(header),
                j0 == 0 ? CsvWriter::Header::kWrite : CsvWriter::Header::kNoHeader);
  std::vector<std::optional<double>> cells(header.size());
  for (std::size_t j = j0; j < j1; ++j) {
    for (std::size_t i = 0; i < grid.nx; ++i) {
      const Vec2 p = grid.cellCenter(i, j);
      cells[0] = p.x();
      cells[1] = p.y();
      for (std::size_t c = 0; c < columns.size(); ++c) {
        const double v = (*columns[c].values)[j * grid.nx + i];
        cells[2 + c] = std::isnan(v) ? std::nullopt : std::optional<double>(v);
      }
      csv.rowOf(cells);
    }
  }
  csv.commit();
  return csv.output().text();
}

}  // namespace

HeatmapFiles::HeatmapFiles(const std::string& base)
    : png_(base + ".png"), svg_(base + ".svg"), csv_(base + ".csv"), json_(base + ".json") {}

void HeatmapFiles::write(const HeatmapFigure& figure, const GridSpec& grid, const std::vector<double>& time,
                         std::string_view sidecar, int threads) {
  const HeatmapColumn column{"time", "{:.6f}", &time};
  write(figure, grid, std::span<const HeatmapColumn>(&column, 1), sidecar, threads);
}

void HeatmapFiles::write(const HeatmapFigure& figure, const GridSpec& grid, std::span<const HeatmapColumn> columns,
                         std::string_view sidecar, int threads) {
  for (const HeatmapColumn& c : columns) SSL_DEMAND(c.values->size() == grid.cells());
  // The tasks, the longest first: the figures, then the CSV's chunks; the sidecar is written here.
  // The PNG and the SVG are one task: cairo numbers the SVG's images from a process-wide counter,
  // so figures drawn on two threads at once would number them differently from run to run.
  const std::size_t chunks = (grid.ny + kCsvRowsPerChunk - 1) / kCsvRowsPerChunk;
  std::vector<std::string> csv(chunks);
  parallelFor<1>(1 + chunks, threads, [&](std::size_t task) {
    if (task == 0) {
      png_.write(renderHeatmapFigure(figure, png_.path()));
      svg_.write(renderHeatmapFigure(figure, svg_.path()));
      return;
    }
    const std::size_t c = task - 1;
    csv[c] = csvRows(grid, columns, c * kCsvRowsPerChunk, std::min(grid.ny, (c + 1) * kCsvRowsPerChunk));
  });
  for (const std::string& part : csv) csv_.write(part);
  json_.write(sidecar);
  const std::array<AtomicFile*, 4> all = {&png_, &svg_, &csv_, &json_};
  commitTogether(all);
}

}  // namespace ssl
