#pragma once
/// \file JobRunContext.hpp
/// What the scheduler tells a running job beyond its spec: threads, its time limit and a stop
/// request, so that a kind whose solvers honour a budget can end a runaway job in time.

#include <atomic>

namespace rotorsweep::sched {

/// How one job may run. Never part of the physics: results of a job that finishes do not
/// depend on it.
struct JobRunContext {
  int omp_threads = 1;  ///< OpenMP threads the job may use inside
  /// Wall-clock seconds the job may take (--timeout); 0 = unlimited. A kind that can stop its
  /// solvers ends the job soon after it and reports a failure; the scheduler then stores the
  /// job `timeout`.
  double timeout_s = 0.0;
  /// Set by the scheduler when the sweep is interrupted (Ctrl-C, SIGTERM); never null while a
  /// job runs. A job that sees it set may end at once with a failure: the scheduler does not
  /// store the results of jobs it stopped.
  const std::atomic<bool>* stop = nullptr;
};

}  // namespace rotorsweep::sched
