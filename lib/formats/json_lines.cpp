#include "ssltool/formats/json_lines.hpp"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <simdjson.h>

#include "ssltool/core/json_string.hpp"
#include "ssltool/formats/text_input.hpp"

namespace ssl {
namespace {

constexpr std::size_t kReadChunk = std::size_t{1} << 18;  // 256 KiB a read

bool blank(std::string_view text) { return text.find_first_not_of(" \t") == std::string_view::npos; }

const char* kTooLong = "longer than 1048576 bytes";
static_assert(kMaxJsonLineBytes == 1048576, "kTooLong names the limit");

}  // namespace

JsonLinesReader::JsonLinesReader(std::string_view option, const std::string& path, JsonLinesLimits limits)
    : limits_(limits), stream_(std::make_unique<InputStream>(option, path)) {
  source_ = stream_->source();
  capacity_ = limits_.bytes + kMaxJsonLineBytes + kReadChunk;
}

JsonLinesReader::JsonLinesReader(Text, std::string text, std::string source, JsonLinesLimits limits)
    : source_(std::move(source)), limits_(limits), text_(std::move(text)) {
  // All of a text fits in its own size (and a byte): no batch buffer needs more.
  capacity_ = std::min(limits_.bytes + kMaxJsonLineBytes + kReadChunk, text_.size() + 1);
}

JsonLinesReader::~JsonLinesReader() = default;

std::string JsonLinesReader::label(std::size_t number) const { return fmt::format("{}: line {}: ", source_, number); }

std::size_t JsonLinesReader::readSome(char* data, std::size_t size) {
  if (stream_) return stream_->read(data, size);
  const std::size_t n = std::min(size, text_.size() - text_read_);
  std::memcpy(data, text_.data() + text_read_, n);
  text_read_ += n;
  return n;
}

// Drops the rest of an over-long line, bytes up to and including the next '\n', from `buffer`'s
// [begin_, end_) and what is read after it. False when the input ends first.
bool JsonLinesReader::skipRestOfLine(char* buffer) {
  for (;;) {
    const std::size_t n = end_ - begin_;
    const char* data = buffer + begin_;
    const void* newline = std::memchr(data, '\n', n);
    const std::size_t rest = newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - data) : n;
    if (std::memchr(data, '\0', rest) != nullptr) {
      throw InputError(fmt::format("{}{} and binary (a NUL byte)", label(number_), kTooLong));
    }
    if (newline) {
      begin_ += rest + 1;
      scan_ = begin_;
      return true;
    }
    end_ = scan_ = begin_;
    if (eof_) return false;
    const std::size_t got = readSome(buffer + end_, std::min(kReadChunk, capacity_ - end_));
    if (got == 0) eof_ = true;
    end_ += got;
  }
}

// Adds lines to the batch until it is full, an over-long line ends it, or the input ends.
void JsonLinesReader::fill(JsonLinesBatch& batch) {
  char* data = batch.buffer_.get();
  std::vector<JsonLine>& lines = batch.lines_;
  // What was handed out before goes; the start of the next line moves to the front.
  std::memmove(data, data + begin_, end_ - begin_);
  end_ -= begin_;
  scan_ -= begin_;
  begin_ = 0;
  if (skipping_) {
    skipping_ = false;
    if (!skipRestOfLine(data)) return;
  }
  while (lines.size() < limits_.lines && begin_ < limits_.bytes) {
    const void* found = std::memchr(data + scan_, '\n', end_ - scan_);
    if (found == nullptr && end_ - begin_ <= kMaxJsonLineBytes && !eof_) {  // the line goes on: read more
      scan_ = end_;
      const std::size_t got = readSome(data + end_, std::min(kReadChunk, capacity_ - end_));
      if (got == 0) eof_ = true;
      end_ += got;
      continue;
    }
    const std::size_t stop = found ? static_cast<std::size_t>(static_cast<const char*>(found) - data) : end_;
    if (!found && begin_ == end_) return;  // the end of the input
    ++number_;
    if (stop - begin_ > kMaxJsonLineBytes) {  // too long: an error in its place
      lines.push_back({number_, {}, kTooLong});
      if (found) {
        begin_ = scan_ = stop + 1;
        continue;
      }
      begin_ = scan_ = end_;  // what is read of it goes; the rest is skipped in the next call
      skipping_ = !eof_;
      if (skipping_) return;
      continue;
    }
    std::string_view text(data + begin_, stop - begin_);
    begin_ = scan_ = found ? stop + 1 : stop;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    if (blank(text)) continue;  // blank lines carry nothing
    if (!simdjson::validate_utf8(text.data(), text.size())) {
      lines.push_back({number_, {}, fmt::format("not valid UTF-8 (byte {} of the line)", firstInvalidUtf8(text) + 1)});
      continue;
    }
    lines.push_back({number_, text, {}});
  }
}

bool JsonLinesReader::read(JsonLinesBatch& batch) {
  batch.lines_.clear();
  if (!batch.buffer_) batch.buffer_.reset(new char[capacity_]);  // not zeroed: the input fills it
  // The bytes read past the last batch's lines start this one.
  std::memcpy(batch.buffer_.get(), carry_.data(), carry_.size());
  const std::size_t carried_from = end_ - carry_.size();  // where the carry began in the last batch
  scan_ -= carried_from;
  end_ = carry_.size();
  begin_ = 0;
  // A batch of blank lines holds nothing to hand out: read on until there is a line or the end.
  do {
    fill(batch);
  } while (batch.lines_.empty() && !(eof_ && begin_ == end_ && !skipping_));
  carry_.assign(batch.buffer_.get() + begin_, end_ - begin_);
  return !batch.lines_.empty();
}

JsonLinesWriter::JsonLinesWriter(const std::string& path) : out_(TextOutput::fileOrStdout(path)) {}
JsonLinesWriter::JsonLinesWriter(TextOutput out) : out_(std::move(out)) {}

void JsonLinesWriter::write(const nlohmann::json& value) {
  std::string line = value.dump();
  line += '\n';
  out_.write(line);
}

void JsonLinesWriter::writeLine(std::string_view line) {
  out_.write(line);
  out_.write("\n");
}

void JsonLinesWriter::writeError(std::size_t number, std::string_view message) {
  std::string line = "{\"error\":";
  appendJsonString(line, message);
  line += fmt::format(",\"line\":{}}}\n", number);
  out_.write(line);
}

}  // namespace ssl
