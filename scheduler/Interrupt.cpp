/// \file Interrupt.cpp
#include "scheduler/Interrupt.hpp"

#include <atomic>
#include <csignal>

namespace rotorsweep::sched {
namespace {

// The documented exception to "no mutable globals": a signal handler's only channel.
std::atomic<int> g_interrupt_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the interrupt flag must be lock-free");

extern "C" void on_interrupt_signal(int sig) {
  if (g_interrupt_signal.exchange(sig) != 0) {
    // Second signal: give up waiting for the running jobs.
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}

}  // namespace

struct InterruptGuard::Saved {
  struct sigaction sigint {};
  struct sigaction sigterm {};
};

InterruptGuard::InterruptGuard() : saved_(new Saved) {
  g_interrupt_signal.store(0);
  struct sigaction action {};
  action.sa_handler = on_interrupt_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &saved_->sigint);
  sigaction(SIGTERM, &action, &saved_->sigterm);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &saved_->sigint, nullptr);
  sigaction(SIGTERM, &saved_->sigterm, nullptr);
  delete saved_;
}

bool interrupt_requested() { return g_interrupt_signal.load() != 0; }

void request_interrupt() { g_interrupt_signal.store(SIGINT); }

void clear_interrupt() { g_interrupt_signal.store(0); }

}  // namespace rotorsweep::sched
