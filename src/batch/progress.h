// progress.h: the progress line of `hopbench run` on stderr.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

#include "batch/batch.h"

namespace hop {

/// "m:ss" or "h:mm:ss"; "?" when unknown.
std::string format_duration(double s);

/// On a terminal one live line (done/total, runs/s, falls, ETA), redrawn every 0.25 s; in plain mode
/// (ProgressMode::plain, or automatic when stderr is not a terminal: a log file) one whole line at
/// most every `interval_s` seconds: elapsed time, done/total, per cent, runs/s, falls, ETA.
/// Thread-safe.
class Progress {
 public:
  Progress(ProgressMode mode, std::int64_t total, std::int64_t already, double interval_s = 10);
  void tick(bool fell);
  void finish();

 private:
  void print(std::chrono::steady_clock::time_point now);
  std::mutex m_;
  std::int64_t total_, done_, start_done_, falls_ = 0;
  bool live_, plain_, live_tty_;
  double interval_s_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace hop
