#include "ssltool/formats/csv_writer.hpp"

#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {
namespace fs = std::filesystem;
}  // namespace

TEST_CASE("CsvWriter writes the header, then each cell in its column's format", "[formats][csv]") {
  CsvWriter csv(TextOutput::memory(), {{"t", "{:.4f}"}, {"verdict"}, {"id"}, {"x", "{:.9e}"}, {"M"}});
  csv.row(1.23456, "ours", 7, 0.00123, 0.05);
  csv.row(2.0, std::string("theirs"), -1, -1234.5, 3.0);
  csv.commit();
  // {:.4f} rounds to 4 decimals, {:.9e} is 10 significant digits; "{}" is the shortest text that
  // reads back as the same double (0.05, 3).
  CHECK(csv.output().text() ==
        "t,verdict,id,x,M\n"
        "1.2346,ours,7,1.230000000e-03,0.05\n"
        "2.0000,theirs,-1,-1.234500000e+03,3\n");
}

TEST_CASE("CsvWriter writes an empty cell for std::nullopt, first, last or in between", "[formats][csv]") {
  CsvWriter csv(TextOutput::memory(), {{"a", "{:.2f}"}, {"b"}, {"c", "{:.6f}"}});
  csv.row(std::optional<double>{}, std::optional<int>(4), std::optional<double>{});
  csv.row(1.0, std::optional<int>{}, std::optional<double>(0.5));
  csv.row(std::optional<double>{}, std::optional<int>{}, std::optional<double>{});
  csv.commit();
  CHECK(csv.output().text() == "a,b,c\n,4,\n1.00,,0.500000\n,,\n");
}

TEST_CASE("CsvWriter writes NaN and infinities as fmt spells them", "[formats][csv]") {
  // Callers that want an empty cell for a missing number pass std::nullopt (heatmap, timeline).
  CsvWriter csv(TextOutput::memory(), {{"x", "{:.4f}"}, {"y"}});
  csv.row(std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity());
  csv.commit();
  CHECK(csv.output().text() == "x,y\nnan,-inf\n");
}

TEST_CASE("CsvWriter's {:.Nf} columns write what fmt writes", "[formats][csv]") {
  // The fast path (core/json_number.hpp appendFixed) for doubles and floats: ties, a negative value
  // that rounds to zero, -0, and a value beyond the integer path.
  CsvWriter csv(TextOutput::memory(), {{"a", "{:.4f}"}, {"b", "{:.0f}"}, {"c", "{:.9f}"}, {"d", "{:.4f}"}});
  csv.row(-0.00001, 2.5, 1.0 / 3.0, 1.00005);
  csv.row(1e20, 0.5f, -0.0, 3.0);
  csv.commit();
  CHECK(csv.output().text() == "a,b,c,d\n" + fmt::format("{:.4f},{:.0f},{:.9f},{:.4f}\n", -0.00001, 2.5, 1.0 / 3.0, 1.00005) +
                                   fmt::format("{:.4f},{:.0f},{:.9f},{:.4f}\n", 1e20, 0.5f, -0.0, 3.0));
}

TEST_CASE("CsvWriter with kNoHeader writes the rows alone, for a file written in parts", "[formats][csv]") {
  CsvWriter first(TextOutput::memory(), {{"x", "{:.1f}"}, {"n"}});
  CsvWriter second(TextOutput::memory(), {{"x", "{:.1f}"}, {"n"}}, CsvWriter::Header::kNoHeader);
  first.row(0.25, 1);
  second.row(-1.0, 2);
  first.commit();
  second.commit();
  CHECK(first.output().text() + second.output().text() == "x,n\n0.2,1\n-1.0,2\n");
}

TEST_CASE("CsvWriter's file appears whole on commit and not at all without it", "[formats][csv]") {
  const test::TempDir temp("csv_writer");
  const fs::path& dir = temp.path();
  const fs::path path = dir / "out.csv";
  {
    CsvWriter csv(TextOutput::file(path.string()), {{"i"}});
    for (int i = 0; i < 3; ++i) csv.row(i);
    CHECK_FALSE(fs::exists(path));
    csv.commit();
  }
  CHECK(test::readFile(path) == "i\n0\n1\n2\n");
  {
    CsvWriter csv(TextOutput::file((dir / "abandoned.csv").string()), {{"i"}});
    csv.row(1);
  }
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);  // out.csv, no temporary
}

}  // namespace ssl
