#pragma once
/// \file SystemFacts.hpp
/// Facts about the host and clocks recorded as provenance.

#include <chrono>
#include <string>

namespace rotorsweep::sched {

/// ISO 8601 UTC with milliseconds, e.g. "2026-12-14T16:54:42.123Z" (years 0 to 9999).
std::string iso8601_utc(std::chrono::system_clock::time_point t);

/// iso8601_utc(now).
std::string now_iso8601_utc();

/// The host name (gethostname), "unknown" if unavailable.
std::string host_name();

/// CPU seconds consumed by the calling thread (CLOCK_THREAD_CPUTIME_ID).
double thread_cpu_seconds();

/// Cores this process may run on (sched_getaffinity; hardware_concurrency as fallback; >= 1).
int available_cores();

/// The process's command line as typed (from /proc/self/cmdline; "" if unavailable).
std::string process_command_line();

}  // namespace rotorsweep::sched
