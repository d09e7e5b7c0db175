/// \file CostEta.cpp
#include "scheduler/CostEta.hpp"

namespace rotorsweep::sched {

CostEta::CostEta(std::vector<std::uint64_t> jobs_per_class)
    : remaining_(std::move(jobs_per_class)),
      done_(remaining_.size(), 0),
      cost_s_(remaining_.size(), 0.0) {}

void CostEta::finished(std::size_t cost_class, double wall_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (cost_class >= remaining_.size()) return;
  if (remaining_[cost_class] > 0) --remaining_[cost_class];
  ++done_[cost_class];
  cost_s_[cost_class] += wall_s;
}

std::optional<double> CostEta::eta_s(double elapsed_s) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::uint64_t done = 0;
  double cost = 0;
  for (std::size_t c = 0; c < done_.size(); ++c) {
    done += done_[c];
    cost += cost_s_[c];
  }
  if (done == 0) return std::nullopt;
  const double mean_all = cost / static_cast<double>(done);
  double left = 0;
  for (std::size_t c = 0; c < remaining_.size(); ++c) {
    const double mean = done_[c] > 0 ? cost_s_[c] / static_cast<double>(done_[c]) : mean_all;
    left += static_cast<double>(remaining_[c]) * mean;
  }
  if (left == 0) return 0.0;
  if (cost <= 0 || elapsed_s <= 0) return std::nullopt;
  const double rate = cost / elapsed_s;  // job-seconds done per second of sweep
  return left / rate;
}

}  // namespace rotorsweep::sched
