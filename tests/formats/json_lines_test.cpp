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
  std::string error;
};

/// Every line of `text`, batch after batch, and how many batches there were.
std::vector<Seen> linesOf(std::string_view text, JsonLinesLimits limits = {}, std::size_t* batches = nullptr) {
  JsonLinesReader in = JsonLinesReader::fromText(std::string(text), "--input x.jsonl", limits);
  std::vector<Seen> seen;
  std::size_t count = 0;
  JsonLinesBatch batch;
  while (in.read(batch)) {
    ++count;
    for (const JsonLine& line : batch.lines()) seen.push_back({line.number, std::string(line.text), line.error});
  }
  CHECK(batch.lines().empty());
  if (batches != nullptr) *batches = count;
  return seen;
}

// "{"i":N}" lines 1..n.
std::string numberedLines(int n) {
  std::string text;
  for (int i = 1; i <= n; ++i) text += "{\"i\":" + std::to_string(i) + "}\n";
  return text;
}

// A line of `n` bytes: a JSON string of n − 2 x's.
std::string lineOf(std::size_t n) {
  std::string line(n, 'x');
  line.front() = line.back() = '"';
  return line;
}

}  // namespace

TEST_CASE("the reader drops CRs before newlines and skips blank lines, counting them", "[formats][json_lines]") {
  // Lines 1 and 5 carry JSON; 2 is empty, 3 is CRLF alone, 4 is spaces and a tab: blank.
  const auto seen = linesOf("{\"a\":1}\r\n\n\r\n \t \n{\"b\":2}");
  REQUIRE(seen.size() == 2);
  CHECK(seen[0].number == 1);
  CHECK(seen[0].text == "{\"a\":1}");
  CHECK(seen[0].error.empty());
  CHECK(seen[1].number == 5);
  CHECK(seen[1].text == "{\"b\":2}");  // the last line needs no newline
  JsonLinesReader in = JsonLinesReader::fromText("", "--input x.jsonl");
  CHECK(in.label(5) == "--input x.jsonl: line 5: ");
}

TEST_CASE("the reader keeps a CR inside a line and the spaces around the JSON", "[formats][json_lines]") {
  const auto seen = linesOf(" [1,\r2] \n\n");
  REQUIRE(seen.size() == 1);
  CHECK(seen[0].number == 1);
  CHECK(seen[0].text == " [1,\r2] ");
  CHECK(linesOf("").empty());
  CHECK(linesOf("\n\r\n").empty());
}

TEST_CASE("the reader hands out batches of at most its limits, in order, and nothing is lost between them",
          "[formats][json_lines]") {
  std::size_t batches = 0;
  const auto seen = linesOf(numberedLines(10), {3, 1 << 20}, &batches);
  REQUIRE(seen.size() == 10);
  CHECK(batches == 4);  // 3 + 3 + 3 + 1 lines
  for (std::size_t i = 0; i < seen.size(); ++i) {
    CAPTURE(i);
    CHECK(seen[i].number == i + 1);
    CHECK(seen[i].text == "{\"i\":" + std::to_string(i + 1) + "}");
  }
  // Two batches in hand at once, as convertJsonLines holds them: the first one's lines stay as they
  // were while the reader fills the second.
  JsonLinesReader in = JsonLinesReader::fromText(numberedLines(10), "--input x.jsonl", {3, 1 << 20});
  JsonLinesBatch a, b;
  REQUIRE(in.read(a));
  REQUIRE(in.read(b));
  CHECK(a.lines()[2].text == "{\"i\":3}");
  CHECK(b.lines()[0].text == "{\"i\":4}");
  // By bytes: each line is 8 bytes with its newline ({"i":N} for N < 10), a batch ends once it holds 20.
  const auto by_bytes = linesOf(numberedLines(9), {100, 20}, &batches);
  CHECK(by_bytes.size() == 9);
  CHECK(batches == 3);
  // A batch of blank lines alone is not the end: the line after them comes.
  const auto after_blanks = linesOf(std::string(5000, '\n') + "{}\n", {100, 64}, &batches);
  REQUIRE(after_blanks.size() == 1);
  CHECK(after_blanks[0].number == 5001);
  CHECK(batches == 1);
}

TEST_CASE("a line longer than 1 MiB is an error of its own and the reader goes on after it",
          "[formats][json_lines]") {
  // Exactly the limit passes; one byte more does not, with or without a newline after it, and the
  // line after it is read (resynced at its '\n').
  const std::string longest = lineOf(kMaxJsonLineBytes);
  const auto seen = linesOf(longest + "\n" + lineOf(kMaxJsonLineBytes + 1) + "\n{}\n" + lineOf(3 * kMaxJsonLineBytes));
  REQUIRE(seen.size() == 4);
  CHECK(seen[0].error.empty());
  CHECK(seen[0].text.size() == kMaxJsonLineBytes);
  CHECK(seen[1].number == 2);
  CHECK(seen[1].text.empty());
  CHECK(seen[1].error == "longer than 1048576 bytes");
  CHECK(seen[2].number == 3);
  CHECK(seen[2].text == "{}");
  CHECK(seen[3].number == 4);
  CHECK(seen[3].error == "longer than 1048576 bytes");
  // The reader never held the 3 MiB line: it skipped it a chunk at a time (a small batch limit
  // cannot change what comes out).
  CHECK(linesOf(lineOf(3 * kMaxJsonLineBytes) + "\n{}\n", {1, 16}).size() == 2);
}

TEST_CASE("an over-long line of NUL bytes ends the reading (a binary input, /dev/zero)", "[formats][json_lines]") {
  const std::string zeros(2 * kMaxJsonLineBytes, '\0');
  JsonLinesReader in = JsonLinesReader::fromText("{}\n" + zeros + "\n{}\n", "--input z");
  JsonLinesBatch batch;
  REQUIRE(in.read(batch));
  REQUIRE(batch.lines().size() == 2);  // the over-long line ends its batch, before its rest is read
  CHECK(batch.lines()[1].error == "longer than 1048576 bytes");
  CHECK_THROWS_AS(in.read(batch), InputError);
  JsonLinesReader again = JsonLinesReader::fromText("{}\n" + zeros, "--input z");
  again.read(batch);
  CHECK_THROWS_WITH(again.read(batch), "--input z: line 2: longer than 1048576 bytes and binary (a NUL byte)");
}

TEST_CASE("a line that is not UTF-8 is an error naming the byte, and the lines around it are read",
          "[formats][json_lines]") {
  const auto seen = linesOf("{\"a\":\"\xc3\xa9\"}\n{\"a\":\"\xff\"}\n{\"a\":\"\xe2\x82\"}\n{}\n");
  REQUIRE(seen.size() == 4);
  CHECK(seen[0].error.empty());  // é, two bytes
  CHECK(seen[1].error == "not valid UTF-8 (byte 7 of the line)");
  CHECK(seen[2].error == "not valid UTF-8 (byte 7 of the line)");  // a sequence cut short
  CHECK(seen[3].text == "{}");
}

TEST_CASE("the reader reads a file and names it with its option; a missing file and a directory are InputErrors",
          "[formats][json_lines]") {
  const test::TempDir temp("read_json_lines");
  const fs::path& dir = temp.path();
  const std::string path = (dir / "in.jsonl").string();
  std::ofstream(path, std::ios::binary) << "1\r\n\r\n2\r\n";
  JsonLinesReader in("--input", path);
  JsonLinesBatch batch;
  REQUIRE(in.read(batch));
  REQUIRE(batch.lines().size() == 2);
  CHECK(batch.lines()[1].number == 3);
  CHECK(in.label(batch.lines()[1].number) == "--input " + path + ": line 3: ");
  CHECK_FALSE(in.read(batch));

  const std::string missing = (dir / "missing.jsonl").string();
  CHECK_THROWS_AS(JsonLinesReader("--input", missing), InputError);
  CHECK_THROWS_WITH(JsonLinesReader("--input", missing),
                    "--input " + missing + ": cannot read the file: No such file or directory");
  CHECK_THROWS_WITH(JsonLinesReader("--input", dir.string()),
                    "--input " + dir.string() + ": cannot read the file: it is a directory");
}

namespace {

// convertJsonLines over `text` in batches of 3, on 2 threads, a line at a time to a task: each line
// {"i": N} becomes "N*N", and a line without "i" (or with a bad one) is an InputError.
struct Converted {
  std::vector<std::string> consumed;
  std::string out;
  JsonLinesCount count;
};

Converted convert(std::string_view text, bool keep_going) {
  JsonLinesReader in = JsonLinesReader::fromText(std::string(text), "--input c.jsonl", {3, 1 << 20});
  JsonLinesWriter out(TextOutput::memory());
  Converted c;
  JsonLinesRun run;
  run.threads = 2;
  run.keep_going = keep_going;
  run.lines_per_task = 1;
  c.count = convertJsonLines(
      in, out, run, [] { return 0; },
      [](int& worker, const JsonLine& line) {
        ++worker;
        const nlohmann::json j = nlohmann::json::parse(line.text, nullptr, false);
        if (!j.is_object() || !j.contains("i")) throw InputError("i: missing key");
        const int i = j["i"].get<int>();
        return std::to_string(i * i);
      },
      [&](const std::string& item) {
        c.consumed.push_back(item);
        out.writeLine(item);
      });
  c.out = out.output().text();
  return c;
}

}  // namespace

TEST_CASE("convertJsonLines converts in parallel and consumes in input order", "[formats][json_lines]") {
  const Converted c = convert(numberedLines(20), false);
  REQUIRE(c.consumed.size() == 20);
  for (int i = 1; i <= 20; ++i) CHECK(c.consumed[static_cast<std::size_t>(i - 1)] == std::to_string(i * i));
  CHECK(c.count.lines == 20);
  CHECK(c.count.errors == 0);
}

TEST_CASE("convertJsonLines refuses at a bad line after the lines before it, or records it and goes on",
          "[formats][json_lines]") {
  const std::string text = numberedLines(4) + "{}\n\n" + lineOf(kMaxJsonLineBytes + 1) + "\n{\"i\":9}\n";
  // Lines 1-4 fine, 5 without "i", 6 blank, 7 too long, 8 fine.
  std::vector<std::string> consumed;
  try {
    convert(text, false);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "--input c.jsonl: line 5: i: missing key");
  }
  const Converted kept = convert(text, true);
  CHECK(kept.consumed == std::vector<std::string>{"1", "4", "9", "16", "81"});
  CHECK(kept.count.lines == 7);
  CHECK(kept.count.errors == 2);
  CHECK(kept.out == "1\n4\n9\n16\n"
                    "{\"error\":\"--input c.jsonl: line 5: i: missing key\",\"line\":5}\n"
                    "{\"error\":\"--input c.jsonl: line 7: longer than 1048576 bytes\",\"line\":7}\n"
                    "81\n");
}

TEST_CASE("convertJsonLines consumes the lines before the reader's error first", "[formats][json_lines]") {
  // Seven lines, then NUL bytes past the line limit: with keep_going the seven results and the
  // over-long line's record come out, then the reader's error.
  JsonLinesReader in = JsonLinesReader::fromText(numberedLines(7) + std::string(2 * kMaxJsonLineBytes, '\0'),
                                                 "--input z", {3, 1 << 20});
  JsonLinesWriter out(TextOutput::memory());
  JsonLinesRun run;
  run.threads = 2;
  run.keep_going = true;
  run.lines_per_task = 1;
  std::string consumed;
  const auto go = [&] {
    convertJsonLines(
        in, out, run, [] { return 0; }, [](int&, const JsonLine& line) { return std::string(line.text); },
        [&](const std::string& item) { consumed += item; });
  };
  CHECK_THROWS_WITH(go(), "--input z: line 8: longer than 1048576 bytes and binary (a NUL byte)");
  CHECK(consumed == "{\"i\":1}{\"i\":2}{\"i\":3}{\"i\":4}{\"i\":5}{\"i\":6}{\"i\":7}");
  CHECK(out.output().text() == "{\"error\":\"--input z: line 8: longer than 1048576 bytes\",\"line\":8}\n");
}

TEST_CASE("convertJsonLines leaves a file uncommitted at a bad line", "[formats][json_lines]") {
  const test::TempDir temp("convert_json_lines");
  const fs::path path = temp.path() / "out.jsonl";
  JsonLinesReader in = JsonLinesReader::fromText(numberedLines(5000) + "bad\n", "--input c.jsonl", {100, 1 << 20});
  {
    JsonLinesWriter out(path.string());
    const auto refuse = [&] {
      convertJsonLines(
          in, out, JsonLinesRun{}, [] { return 0; },
          [](int&, const JsonLine& line) {
            if (line.text == "bad") throw InputError("not a number");
            return std::string(line.text);
          },
          [&](const std::string& item) { out.writeLine(item); });
    };
    CHECK_THROWS_WITH(refuse(), "--input c.jsonl: line 5001: not a number");
  }
  CHECK_FALSE(fs::exists(path));
  CHECK(fs::is_empty(temp.path()));  // no temporary left either
}

TEST_CASE("JsonLinesWriter writes one compact value a line, a newline in a string escaped", "[formats][json_lines]") {
  JsonLinesWriter out(TextOutput::memory());
  out.write(nlohmann::json{{"b", {1.5, nullptr}}, {"a", 1}});
  out.write(nlohmann::json("two\nlines \"quoted\""));
  out.writeLine("[1,2]");
  // An error record of a message that quotes a broken line: valid JSON in UTF-8 all the same.
  out.writeError(7, "line 7: got \"\xff\"\n");
  out.commit();
  // nlohmann's objects keep their keys sorted; dump() writes no spaces.
  CHECK(out.output().text() ==
        "{\"a\":1,\"b\":[1.5,null]}\n\"two\\nlines \\\"quoted\\\"\"\n[1,2]\n"
        "{\"error\":\"line 7: got \\\"\xEF\xBF\xBD\\\"\\n\",\"line\":7}\n");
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
