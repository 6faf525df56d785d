// size_check.cpp: a batch's size estimated before anything is written — runs, disk, memory — so a
// slip of the keyboard (a million terrains, a thousand variants) is a message, not tens of GB.
#include <cstdio>
#include <string>

#include <sys/statvfs.h>
#include <unistd.h>

#include "batch/batch.h"
#include "util/errors.h"

namespace hop {

namespace {

// bytes of runs.csv, strides.csv and events.csv per run: a row, and per simulated second of
// strides and events (measured on the default batch: 147 B a row, 120 B per simulated second)
constexpr double kRunRowBytes = 150, kRunBytesPerSecond = 120;
// bytes of the terrain files per metre of profile (the default batch's class mix: 383 kB for 24
// terrains of 100 m)
constexpr double kTerrainBytesPerMetre = 160;
// memory per run of the shard while it runs: the journal index and the to-do list
constexpr double kRunMemoryBytes = 100;
// the free disk is a limit only for batches of at least this estimate: a small batch on a full disk
// is the I/O error's (exit 3, no half file), not a size check's
constexpr double kDiskCheckFromBytes = 1e9;

// free bytes of the file system `dir` is (or would be) on: its nearest existing folder's
double free_bytes(std::string dir) {
  if (dir.empty()) dir = ".";
  for (;;) {
    struct statvfs s {};
    if (statvfs(dir.c_str(), &s) == 0) return static_cast<double>(s.f_bavail) * static_cast<double>(s.f_frsize);
    const std::size_t slash = dir.find_last_of('/');
    if (dir == "." || dir == "/") return 1e300;  // nothing to measure: no limit from the disk
    dir = slash == std::string::npos ? "." : slash == 0 ? "/" : dir.substr(0, slash);
  }
}

std::string gb(double bytes) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g GB", bytes / 1e9);
  return b;
}

}  // namespace

BatchSize estimate_batch_size(const BatchPlan& plan, const Shard& shard) {
  BatchSize s;
  s.runs = plan.run_count() / shard.count + (plan.run_count() % shard.count >= shard.index ? 1 : 0);
  s.disk_bytes = static_cast<double>(s.runs) * (kRunRowBytes + kRunBytesPerSecond * plan.config.batch.duration_s) +
                 static_cast<double>(plan.from_files ? 0 : plan.terrain_count) * plan.config.terrain.length * kTerrainBytesPerMetre;
  s.memory_bytes = static_cast<double>(s.runs) * kRunMemoryBytes;
  return s;
}

void check_batch_size(const BatchPlan& plan, const BatchOptions& opt) {
  if (opt.allow_large) return;
  const BatchSize s = estimate_batch_size(plan, opt.shard);
  const double disk = free_bytes(opt.out_dir);
  const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  std::string over;
  if (s.runs > kMaxRunsWithoutOverride) over += ", more than " + std::to_string(kMaxRunsWithoutOverride) + " runs";
  if (s.disk_bytes >= kDiskCheckFromBytes && s.disk_bytes > disk) over += ", more than the " + gb(disk) + " free for " + opt.out_dir;
  if (s.memory_bytes > memory / 2) over += ", more than half of the " + gb(memory) + " of memory";
  if (over.empty()) return;
  throw UsageError("run: " + std::to_string(s.runs) + " runs (" + std::to_string(plan.terrain_count) + " terrains x " +
                   std::to_string(plan.feet.size()) + " feet x " + std::to_string(plan.variant_configs.size()) +
                   " variants" + (opt.shard.count > 1 ? ", shard " + opt.shard.str() : "") + ") would write about " +
                   gb(s.disk_bytes) + " and hold about " + gb(s.memory_bytes) + " of memory: " + over.substr(2) +
                   "; make the batch smaller (--terrains, batch.feet, [[variants]], --shard), or run it anyway with "
                   "--allow-large");
}

}  // namespace hop
