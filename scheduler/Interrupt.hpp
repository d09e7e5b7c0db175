#pragma once
/// \file Interrupt.hpp
/// Ctrl-C (SIGINT) and SIGTERM during a sweep: stop dispatching, let running jobs finish and
/// commit, exit 130. A second signal while the first is being honoured kills the process at
/// once (the store stays consistent: every job is written in a transaction).
///
/// The flag behind this is the one piece of process-wide mutable state in rotorsweep: a
/// signal handler can reach nothing else. It is a lock-free std::atomic<int>, which is safe to
/// write from a handler and visible to every thread.

namespace rotorsweep::sched {

/// While alive, SIGINT and SIGTERM set the interrupt flag instead of killing the process; the
/// previous handlers are restored on destruction. The flag is cleared on construction.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct Saved;
  Saved* saved_;
};

/// True once SIGINT/SIGTERM arrived (or request_interrupt() was called).
bool interrupt_requested();

/// Sets the flag as the handler would (for tests and embedding applications).
void request_interrupt();

/// Clears the flag.
void clear_interrupt();

}  // namespace rotorsweep::sched
