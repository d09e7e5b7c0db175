/// \file Progress.cpp
#include "scheduler/Progress.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rotorsweep::sched {
namespace {

std::string clock_text(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
  }
  return buf;
}

}  // namespace

ProgressMode parse_progress_mode(const std::string& text) {
  if (text == "auto") return ProgressMode::automatic;
  if (text == "bar") return ProgressMode::bar;
  if (text == "plain") return ProgressMode::plain;
  if (text == "none") return ProgressMode::none;
  throw std::invalid_argument("--progress: auto, bar, plain or none");
}

Progress::Progress(ProgressMode mode, std::ostream& out, std::uint64_t total, bool is_terminal,
                   std::chrono::milliseconds plain_interval)
    : mode_(mode == ProgressMode::automatic
                ? (is_terminal ? ProgressMode::bar : ProgressMode::plain)
                : mode),
      out_(out),
      total_(total),
      interval_(plain_interval),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

std::string Progress::format(std::uint64_t done, std::uint64_t failed, double elapsed_s) const {
  const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const double pct =
      total_ ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0;
  std::string eta = "?";
  if (done >= total_) {
    eta = "0:00";
  } else if (eta_ != nullptr) {
    if (const std::optional<double> left = eta_->eta_s(elapsed_s)) eta = clock_text(*left);
  } else if (rate > 0) {
    eta = clock_text(static_cast<double>(total_ - done) / rate);
  }
  char buf[256];
  if (mode_ == ProgressMode::bar) {
    constexpr int kWidth = 30;
    const int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    std::snprintf(buf, sizeof buf, "[%s] %llu/%llu %3.0f%%  %.1f jobs/s  ETA %s", bar.c_str(),
                  static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_),
                  pct, rate, eta.c_str());
  } else {
    std::snprintf(buf, sizeof buf,
                  "progress: %llu/%llu jobs (%.0f%%), %.1f jobs/s, elapsed %s, ETA %s",
                  static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_),
                  pct, rate, clock_text(elapsed_s).c_str(), eta.c_str());
  }
  std::string text = buf;
  if (failed > 0)
    text += mode_ == ProgressMode::bar ? "  (" + std::to_string(failed) + " failed)"
                                       : ", " + std::to_string(failed) + " failed";
  return text;
}

void Progress::draw(std::uint64_t done, std::uint64_t failed, bool final) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (mode_ == ProgressMode::bar) {
    out_ << "\r" << format(done, failed, elapsed) << "\x1b[K";
    if (final) out_ << "\n";
    out_.flush();
  } else {
    out_ << format(done, failed, elapsed) << "\n";
    out_.flush();
  }
  last_draw_ = now;
  last_done_ = done;
  drawn_ = true;
}

void Progress::update(std::uint64_t done, std::uint64_t failed) {
  if (mode_ == ProgressMode::none) return;
  const auto now = std::chrono::steady_clock::now();
  const auto period = mode_ == ProgressMode::bar ? std::chrono::milliseconds(100) : interval_;
  if (now - last_draw_ < period) return;
  if (mode_ == ProgressMode::bar && done == last_done_ &&
      now - last_draw_ < std::chrono::seconds(1)) {
    return;
  }
  draw(done, failed, false);
}

void Progress::finish(std::uint64_t done, std::uint64_t failed) {
  if (mode_ == ProgressMode::none) return;
  if (mode_ == ProgressMode::plain && !drawn_ && total_ == 0) return;
  draw(done, failed, true);
}

}  // namespace rotorsweep::sched
