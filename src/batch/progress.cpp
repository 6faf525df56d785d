// progress.cpp: the progress line.
#include "batch/progress.h"

#include <cmath>
#include <cstdio>

#include <unistd.h>

namespace hop {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  long t = std::lround(s);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

Progress::Progress(ProgressMode mode, std::int64_t total, std::int64_t already, double interval_s)
    : total_(total), done_(already), start_done_(already), interval_s_(interval_s) {
  bool tty = isatty(STDERR_FILENO);
  live_ = mode == ProgressMode::always || (mode == ProgressMode::automatic && tty);
  plain_ = mode == ProgressMode::plain || (mode == ProgressMode::automatic && !tty);
  live_tty_ = tty;
  start_ = last_ = std::chrono::steady_clock::now();
}

void Progress::tick(bool fell) {
  std::lock_guard<std::mutex> lock(m_);
  ++done_;
  if (fell) ++falls_;
  auto now = std::chrono::steady_clock::now();
  double since = std::chrono::duration<double>(now - last_).count();
  if ((live_ && since >= 0.25) || (plain_ && since >= interval_s_) || (live_ && done_ == total_)) {
    last_ = now;
    print(now);
  }
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(m_);
  if (live_ && live_tty_) std::fputc('\n', stderr);
}

void Progress::print(std::chrono::steady_clock::time_point now) {
  double el = std::chrono::duration<double>(now - start_).count();
  double rate = el > 0 ? static_cast<double>(done_ - start_done_) / el : 0;
  double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : NAN;
  const long long done = static_cast<long long>(done_), total = static_cast<long long>(total_);
  if (plain_) {
    // one self-contained line for a log file: when, how far, how fast, what is left
    const double percent = total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0;
    std::fprintf(stderr, "hopbench: %s elapsed, %lld/%lld runs (%.0f%%), %.2f runs/s, %lld falls, ETA %s\n",
                 format_duration(el).c_str(), done, total, percent, rate, static_cast<long long>(falls_),
                 format_duration(eta).c_str());
  } else {
    std::fprintf(stderr, "%s%lld/%lld runs, %.2f runs/s, %lld falls, ETA %s%s", live_tty_ ? "\r\033[K" : "", done,
                 total, rate, static_cast<long long>(falls_), format_duration(eta).c_str(), live_tty_ ? "" : "\n");
  }
  std::fflush(stderr);
}

}  // namespace hop
