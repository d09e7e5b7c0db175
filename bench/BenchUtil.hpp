#pragma once
/// \file BenchUtil.hpp
/// Small helpers shared by the benchmark programs.

#include <stdlib.h>
#include <time.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace rotorsweep::bench {

/// CPU seconds of the whole process (all threads).
inline double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// A fresh directory under the system temporary directory.
inline std::filesystem::path temp_dir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "rs_bench_XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

}  // namespace rotorsweep::bench
