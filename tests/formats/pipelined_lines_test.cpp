#include "ssltool/formats/pipelined_lines.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {
namespace fs = std::filesystem;

/// One line an item: {"i":N,"s":"..."} with a string that grows, so that slots are reused with
/// different sizes.
struct Item {
  int i = 0;
  std::string s;
};

void format(std::string& text, const Item& item) { text += fmt::format(R"({{"i":{},"s":"{}"}})", item.i, item.s); }

std::string expected(int n) {
  std::string text;
  for (int i = 0; i < n; ++i) {
    format(text, Item{i, std::string(static_cast<std::size_t>(i % 7), 'x')});
    text += '\n';
  }
  return text;
}

}  // namespace

TEST_CASE("PipelinedLines writes every item's line in order, across batches", "[formats][jsonl]") {
  // Less than a batch, exactly a batch, and several batches with a partial one at the end.
  for (const int n : {0, 1, 256, 256 * 9 + 17}) {
    CAPTURE(n);
    JsonLinesWriter out(TextOutput::memory());
    PipelinedLines<Item> lines(out, format);
    Item item;
    for (int i = 0; i < n; ++i) {
      item.i = i;
      item.s.assign(static_cast<std::size_t>(i % 7), 'x');
      lines.push(item);
    }
    lines.finish();
    out.commit();
    CHECK(out.output().text() == expected(n));
  }
}

TEST_CASE("PipelinedLines hands the worker's failure to the caller's thread", "[formats][jsonl]") {
  JsonLinesWriter out(TextOutput::memory());
  PipelinedLines<Item> lines(out, [](std::string& text, const Item& item) {
    if (item.i == 300) throw std::runtime_error("out.jsonl: write failed: No space left on device");
    format(text, item);
  });
  // push() rethrows once the worker has failed (it may take a few batches to notice); finish() does
  // at the latest.
  bool thrown = false;
  try {
    for (int i = 0; i < 100000; ++i) lines.push(Item{i, ""});
    lines.finish();
  } catch (const std::runtime_error& e) {
    thrown = true;
    CHECK(std::string(e.what()) == "out.jsonl: write failed: No space left on device");
  }
  CHECK(thrown);
  // The first batch, whole; nothing of the one that failed.
  std::string first;
  for (int i = 0; i < 256; ++i) {
    format(first, Item{i, ""});
    first += '\n';
  }
  CHECK(out.output().text() == first);
}

TEST_CASE("PipelinedLines destroyed without finish leaves an uncommitted file, none at its path", "[formats][jsonl]") {
  const test::TempDir tmp("pipelined_lines");
  const fs::path path = tmp.path() / "states.jsonl";
  {
    JsonLinesWriter out(path.string());
    PipelinedLines<Item> lines(out, format);
    for (int i = 0; i < 5000; ++i) lines.push(Item{i, "a"});
    // The caller fails here: neither finish() nor commit().
  }
  CHECK(fs::is_empty(tmp.path()));
}

}  // namespace ssl
