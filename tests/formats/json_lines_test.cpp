#include "ssltool/formats/json_lines.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "ssltool/core/error.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {
namespace fs = std::filesystem;

struct Seen {
  std::size_t number;
  std::string text;
  std::string label;
};

std::vector<Seen> linesOf(std::string_view text) {
  std::vector<Seen> seen;
  forEachJsonLine(text, "--input x.jsonl",
                  [&](const JsonLine& line) { seen.push_back({line.number, std::string(line.text), line.label}); });
  return seen;
}

}  // namespace

TEST_CASE("forEachJsonLine drops CRs before newlines and skips blank lines, counting them", "[formats][json_lines]") {
  // Lines 1 and 5 carry JSON; 2 is empty, 3 is CRLF alone, 4 is spaces and a tab: blank.
  const auto seen = linesOf("{\"a\":1}\r\n\n\r\n \t \n{\"b\":2}");
  REQUIRE(seen.size() == 2);
  CHECK(seen[0].number == 1);
  CHECK(seen[0].text == "{\"a\":1}");
  CHECK(seen[0].label == "--input x.jsonl: line 1: ");
  CHECK(seen[1].number == 5);
  CHECK(seen[1].text == "{\"b\":2}");  // the last line needs no newline
  CHECK(seen[1].label == "--input x.jsonl: line 5: ");
}

TEST_CASE("forEachJsonLine keeps a CR inside a line and the spaces around the JSON", "[formats][json_lines]") {
  const auto seen = linesOf(" [1,\r2] \n\n");
  REQUIRE(seen.size() == 1);
  CHECK(seen[0].number == 1);
  CHECK(seen[0].text == " [1,\r2] ");
  CHECK(linesOf("").empty());
  CHECK(linesOf("\n\r\n").empty());
}

TEST_CASE("forEachJsonLine stops at what the caller throws, with its line's label", "[formats][json_lines]") {
  std::size_t calls = 0;
  const auto parse = [&](const JsonLine& line) {
    ++calls;
    if (!nlohmann::json::accept(line.text)) throw InputError(line.label + "not valid JSON");
  };
  CHECK_THROWS_WITH(forEachJsonLine("{}\n\n{bad\n{}\n", "--input s.jsonl", parse), "--input s.jsonl: line 3: not valid JSON");
  CHECK(calls == 2);  // the line after the bad one is not read
}

TEST_CASE("readJsonLines reads a file and names it with its option; a missing one is an InputError",
          "[formats][json_lines]") {
  const test::TempDir temp("read_json_lines");
  const fs::path& dir = temp.path();
  const std::string path = (dir / "in.jsonl").string();
  std::ofstream(path, std::ios::binary) << "1\r\n\r\n2\r\n";
  std::vector<std::string> labels;
  readJsonLines("--input", path, [&](const JsonLine& line) { labels.push_back(line.label); });
  CHECK(labels == std::vector<std::string>{"--input " + path + ": line 1: ", "--input " + path + ": line 3: "});

  const std::string missing = (dir / "missing.jsonl").string();
  CHECK_THROWS_AS(readJsonLines("--input", missing, [](const JsonLine&) {}), InputError);
  CHECK_THROWS_WITH(readJsonLines("--input", missing, [](const JsonLine&) {}),
                    "--input " + missing + ": cannot read the file: No such file or directory");
}

TEST_CASE("JsonLinesWriter writes one compact value a line, a newline in a string escaped", "[formats][json_lines]") {
  JsonLinesWriter out(TextOutput::memory());
  out.write(nlohmann::json{{"b", {1.5, nullptr}}, {"a", 1}});
  out.write(nlohmann::json("two\nlines \"quoted\""));
  out.commit();
  // nlohmann's objects keep their keys sorted; dump() writes no spaces.
  CHECK(out.output().text() == "{\"a\":1,\"b\":[1.5,null]}\n\"two\\nlines \\\"quoted\\\"\"\n");
}

TEST_CASE("JsonLinesWriter's file appears whole on commit and not at all without it", "[formats][json_lines]") {
  const test::TempDir temp("json_lines_writer");
  const fs::path& dir = temp.path();
  const fs::path path = dir / "out.jsonl";
  std::string expected;
  {
    JsonLinesWriter out(path.string());
    // More than the 64 KiB buffer, so that some of it reaches the temporary before commit().
    for (int i = 0; i < 20000; ++i) {
      out.write(nlohmann::json{{"i", i}});
      expected += "{\"i\":" + std::to_string(i) + "}\n";
    }
    CHECK_FALSE(fs::exists(path));
    out.commit();
  }
  CHECK(test::readFile(path) == expected);

  const fs::path abandoned = dir / "abandoned.jsonl";
  {
    JsonLinesWriter out(abandoned.string());
    for (int i = 0; i < 20000; ++i) out.write(nlohmann::json{{"i", i}});
  }  // destroyed without commit(): an exception half-way
  CHECK_FALSE(fs::exists(abandoned));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);  // out.jsonl, no temporary
}

}  // namespace ssl
