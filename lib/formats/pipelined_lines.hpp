// JSON Lines formatted and written on a second thread (issue #15, point 6): the caller's thread
// hands items over in batches, and a worker thread appends each item's line to a text (the
// caller's `format`, then '\n') and writes the text to a JsonLinesWriter, in the order the items
// came. `log export` tracks on one core while the other formats and writes.
//
// Batches of kBatchItems items, at most kBatches of them in flight, so memory stays bounded: push()
// waits while the worker is behind. An item is copied into a slot that keeps its capacity from
// batch to batch (copy assignment), so the steady state allocates nothing.
// A failure of the worker (a write error, what `format` throws) stops it; the next push() or
// finish() rethrows it on the caller's thread. Destroyed without finish() (the caller failed), it
// stops and joins the worker and drops what was queued; committing the writer stays the caller's
// (an uncommitted file leaves nothing behind, formats/text_output.hpp).
#pragma once

#include <array>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ssltool/formats/json_lines.hpp"

namespace ssl {

template <typename Item>
class PipelinedLines {
 public:
  /// Appends one item as one compact JSON value (no '\n') to the text.
  using Format = std::function<void(std::string& text, const Item& item)>;

  static constexpr std::size_t kBatchItems = 256;
  static constexpr std::size_t kBatches = 4;

  /// Starts the worker. `out` must outlive this object and is written by the worker alone until
  /// finish() returns.
  PipelinedLines(JsonLinesWriter& out, Format format) : out_(out), format_(std::move(format)) {
    for (Batch& b : batches_) free_.push_back(&b);
    worker_ = std::thread([this] { work(); });
  }

  ~PipelinedLines() {
    if (!worker_.joinable()) return;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    worker_.join();
  }

  PipelinedLines(const PipelinedLines&) = delete;
  PipelinedLines& operator=(const PipelinedLines&) = delete;

  /// Queues a copy of `item`. @pre finish() not called yet. @throws what the worker threw so far.
  void push(const Item& item) {
    if (current_ == nullptr) current_ = takeFree();
    Batch& b = *current_;
    if (b.size < b.items.size()) {
      b.items[b.size] = item;
    } else {
      b.items.push_back(item);
    }
    if (++b.size == kBatchItems) {
      submit(current_);
      current_ = nullptr;
    }
  }

  /// Waits until every item pushed is written, then stops the worker.
  /// @throws what the worker threw (the lines after the failure are not written).
  void finish() {
    if (current_ != nullptr) {
      submit(current_);
      current_ = nullptr;
    }
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    changed_.notify_all();
    worker_.join();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  struct Batch {
    std::vector<Item> items;  ///< slots; the first `size` are queued
    std::size_t size = 0;
  };

  Batch* takeFree() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !free_.empty() || error_; });
    if (error_) std::rethrow_exception(error_);
    Batch* b = free_.back();
    free_.pop_back();
    return b;
  }

  void submit(Batch* b) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      full_.push_back(b);
    }
    changed_.notify_all();
  }

  void work() {
    std::string text;
    bool failed = false;
    while (true) {
      Batch* b = nullptr;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [this] { return stop_ || done_ || !full_.empty(); });
        if (stop_ || full_.empty()) return;  // stopped, or done with nothing left
        b = full_.front();
        full_.pop_front();
      }
      if (!failed) {
        try {
          text.clear();
          for (std::size_t i = 0; i < b->size; ++i) {
            format_(text, b->items[i]);
            text += '\n';
          }
          out_.writeLines(text);
        } catch (...) {
          failed = true;
          const std::lock_guard<std::mutex> lock(mutex_);
          error_ = std::current_exception();
        }
      }
      b->size = 0;
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        free_.push_back(b);
      }
      changed_.notify_all();
    }
  }

  JsonLinesWriter& out_;
  Format format_;
  std::array<Batch, kBatches> batches_;
  Batch* current_ = nullptr;  ///< being filled by push(), owned by the caller's thread

  std::mutex mutex_;  ///< guards what follows
  std::condition_variable changed_;
  std::vector<Batch*> free_;
  std::deque<Batch*> full_;
  bool done_ = false;  ///< finish(): write what is queued, then stop
  bool stop_ = false;  ///< the destructor: stop now
  std::exception_ptr error_;

  std::thread worker_;  ///< last: started once everything it reads exists
};

}  // namespace ssl
