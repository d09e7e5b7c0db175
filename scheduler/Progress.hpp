#pragma once
/// \file Progress.hpp
/// Progress of a sweep: a redrawn bar on a terminal, periodic plain lines otherwise.

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

#include "scheduler/CostEta.hpp"

namespace rotorsweep::sched {

/// --progress values.
enum class ProgressMode {
  automatic,  ///< bar if the stream is a terminal, plain lines otherwise
  bar,        ///< "[#####.....] 120/400  30%  12.3 jobs/s  ETA 0:22  (2 failed)", redrawn
  plain,      ///< "progress: 120/400 (30%), 2 failed, 12.3 jobs/s, ETA 22 s" every interval
  none,       ///< silent
};

/// Parses "auto", "bar", "plain", "none"; throws std::invalid_argument otherwise.
ProgressMode parse_progress_mode(const std::string& text);

/// Draws progress; call update() often (it rate-limits itself), finish() once.
class Progress {
 public:
  /// `is_terminal` decides ProgressMode::automatic. `plain_interval` is the period of plain
  /// lines (the bar redraws at most every 100 ms).
  Progress(ProgressMode mode, std::ostream& out, std::uint64_t total, bool is_terminal,
           std::chrono::milliseconds plain_interval = std::chrono::seconds(10));

  /// Reports `done` of `total` jobs finished, `failed` of them not ok.
  void update(std::uint64_t done, std::uint64_t failed);

  /// Final state (ends the bar's line).
  void finish(std::uint64_t done, std::uint64_t failed);

  /// Takes the ETA from `eta` (weighted by the cost of finished jobs) instead of the job
  /// count rate; `eta` must outlive this object.
  void use_cost_eta(const CostEta& eta) { eta_ = &eta; }

  /// The effective mode (automatic resolved).
  ProgressMode mode() const { return mode_; }

  /// The text of one report (what a bar or line shows), for tests.
  std::string format(std::uint64_t done, std::uint64_t failed, double elapsed_s) const;

 private:
  void draw(std::uint64_t done, std::uint64_t failed, bool final);

  ProgressMode mode_;
  std::ostream& out_;
  std::uint64_t total_;
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::uint64_t last_done_ = ~std::uint64_t{0};
  bool drawn_ = false;
  const CostEta* eta_ = nullptr;
};

}  // namespace rotorsweep::sched
