// The files a simulated run writes as the simulation hands out its messages and truth (ssltool sim,
// ssltool run-ai): the SSL log (vision and referee, receive times from kSimEpoch_ns), the truth as
// JSON Lines (log export's schema plus the ball's z), and the states kept for a paths figure.
// Written whole or not at all (atomic files, committed at the end).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssltool/core/atomic_file.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/sim/simulation.hpp"

namespace ssl::cli {

/// Writes the log and the truth file as the simulation hands them out.
class SimFileSink final : public SimulationSink {
 public:
  /// keep_states: the states for --plot, one every `keep_interval_s` of simulated time at most, and
  /// never more than kMaxKeptStates (a served run has no end: every other is then dropped and the
  /// interval doubled).
  SimFileSink(const std::string& log_path, const std::string& truth_path, bool keep_states, double keep_interval_s)
      : keep_states_(keep_states), keep_interval_s_(keep_interval_s) {
    if (!log_path.empty()) log_.emplace(log_path, LogWriteMode::kAtomic);
    if (!truth_path.empty()) truth_ = std::make_unique<AtomicFile>(truth_path);
  }
  void message(const SimMessage& m) override {
    if (!log_) return;
    LogMessage out;
    out.timestamp_ns = kSimEpoch_ns + static_cast<std::int64_t>(std::llround(m.t_receive * 1e9));
    out.type = static_cast<std::int32_t>(m.type == SimMessage::Type::kReferee ? LogMessageType::kReferee
                                                                               : LogMessageType::kVision2014);
    out.payload = m.payload;
    log_->write(out);
  }
  void truth(const SimTruth& t) override {
    if (keep_states_ && (states_.empty() || t.state.t >= states_.back().t + keep_interval_s_)) {
      states_.push_back(t.state);
      if (states_.size() > kMaxKeptStates) {
        std::size_t kept = 0;
        for (std::size_t i = 0; i < states_.size(); i += 2) states_[kept++] = std::move(states_[i]);
        states_.resize(kept);
        keep_interval_s_ *= 2;
      }
    }
    if (!truth_) return;
    nlohmann::json j = toJson(t.state);
    if (j.contains("ball") && j["ball"].is_object()) j["ball"]["z"] = t.ball.z;
    line_ = j.dump();
    line_ += '\n';
    truth_->write(line_);
  }
  void commit() {
    if (log_) log_->close();
    if (truth_) truth_->commit();
  }
  const std::vector<WorldState>& states() const { return states_; }
  static constexpr std::size_t kMaxKeptStates = 4000;

 private:
  std::optional<LogWriter> log_;
  std::unique_ptr<AtomicFile> truth_;
  std::string line_;
  bool keep_states_ = false;
  double keep_interval_s_ = 0;
  std::vector<WorldState> states_;
};

}  // namespace ssl::cli
