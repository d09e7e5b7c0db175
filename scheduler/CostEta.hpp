#pragma once
/// \file CostEta.hpp
/// Time left in a sweep, weighted by what the jobs finished so far cost. Jobs fall into cost
/// classes (the sweep uses one per kind and analysis: a damping job costs more than a trim);
/// the remaining work is the remaining jobs of each class times the mean wall time of that
/// class's finished jobs (the mean over all finished jobs for a class none has finished), and
/// it is done at the rate the finished work was done (job-seconds per elapsed second, which
/// counts the workers in). A sweep whose cheap jobs finish first thus no longer promises the
/// expensive rest at the cheap rate.

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

namespace rotorsweep::sched {

/// Thread-safe: workers call finished(), the progress loop calls eta_s().
class CostEta {
 public:
  /// `jobs_per_class[c]` jobs of class c are to run.
  explicit CostEta(std::vector<std::uint64_t> jobs_per_class);

  /// A job of class `cost_class` finished after `wall_s` seconds.
  void finished(std::size_t cost_class, double wall_s);

  /// Seconds left after `elapsed_s` seconds of sweep; nullopt before any job finished.
  std::optional<double> eta_s(double elapsed_s) const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::uint64_t> remaining_;
  std::vector<std::uint64_t> done_;
  std::vector<double> cost_s_;
};

}  // namespace rotorsweep::sched
