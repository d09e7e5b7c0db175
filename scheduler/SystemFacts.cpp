/// \file SystemFacts.cpp
#include "scheduler/SystemFacts.hpp"

#include <sched.h>
#include <time.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <thread>

namespace rotorsweep::sched {

std::string iso8601_utc(std::chrono::system_clock::time_point t) {
  using namespace std::chrono;
  // Digits written by hand: gmtime_r (which takes the time-zone lock) and snprintf cost about
  // a microsecond, and every job records two time stamps.
  const auto ms = floor<milliseconds>(t);
  const auto day = floor<days>(ms);
  const year_month_day date{day};
  const hh_mm_ss<milliseconds> time{ms - day};
  char text[] = "0000-00-00T00:00:00.000Z";
  const auto put = [&text](int at, int width, long long value) {
    for (int i = at + width - 1; i >= at; --i, value /= 10) {
      text[i] = static_cast<char>('0' + value % 10);
    }
  };
  put(0, 4, static_cast<int>(date.year()));
  put(5, 2, static_cast<unsigned>(date.month()));
  put(8, 2, static_cast<unsigned>(date.day()));
  put(11, 2, time.hours().count());
  put(14, 2, time.minutes().count());
  put(17, 2, time.seconds().count());
  put(20, 3, time.subseconds().count());
  return std::string(text, sizeof text - 1);
}

std::string now_iso8601_utc() { return iso8601_utc(std::chrono::system_clock::now()); }

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0 || buf[0] == '\0') return "unknown";
  return buf;
}

double thread_cpu_seconds() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return 0.0;
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n > 0) return n;
  }
  const unsigned hc = std::thread::hardware_concurrency();
  return hc > 0 ? static_cast<int>(hc) : 1;
}

std::string process_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  if (!in) return "";
  std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string out;
  std::string arg;
  const auto flush = [&] {
    if (!out.empty()) out.push_back(' ');
    const bool quote = arg.empty() || arg.find_first_of(" \t\"'$") != std::string::npos;
    out += quote ? "'" + arg + "'" : arg;
    arg.clear();
  };
  for (char c : raw) {
    if (c == '\0') {
      flush();
    } else {
      arg.push_back(c);
    }
  }
  if (!arg.empty()) flush();
  return out;
}

}  // namespace rotorsweep::sched
