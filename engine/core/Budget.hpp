#pragma once
/// \file Budget.hpp
/// A limit on the work of one analysis: right-hand-side evaluations, wall time, or an
/// external stop request. Solvers check it in their integrator and Newton loops and end with
/// termination "budget" (or "cancelled") instead of running on.

#include <atomic>
#include <chrono>

namespace rotorsweep {

struct Budget {
  long max_rhs = 0;         ///< right-hand-side evaluations; 0 = unlimited
  double max_wall_s = 0.0;  ///< wall-clock seconds from `start`; 0 = unlimited
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  /// Set by another thread (a timeout or an interrupt) to stop the analysis; may be null.
  const std::atomic<bool>* cancel = nullptr;

  bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
  bool out_of_time() const {
    return max_wall_s > 0.0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
               max_wall_s;
  }
  /// Whether `rhs_used` evaluations, the time or a stop request end the analysis.
  bool exceeded(long rhs_used) const {
    return (max_rhs > 0 && rhs_used > max_rhs) || out_of_time() || cancelled();
  }
};

}  // namespace rotorsweep
