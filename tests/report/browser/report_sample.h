// report_sample.h: a small hand-made batch directory for the report tests (Catch2 and browser):
// real file formats (the evaluator's row writers, the terrain CSV writer), made-up but consistent
// outcomes — periodic and chaotic stride series, falls on hills and on a slippery patch.
#pragma once

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "eval/csv.h"
#include "eval/rows.h"
#include "eval/summary.h"
#include "terrain/terrain.h"
#include "terrain/terrain_io.h"

namespace hoptest {

/// What the sample batch holds.
struct SampleBatch {
  std::vector<std::string> feet = {"A", "B", "C"};
  std::vector<std::string> variants = {"base", "no_anti_slip"};
  int terrains = 6;
  bool falls = true;    ///< some runs fall
  bool strides = true;  ///< strides.csv has rows
  bool manifest = true;
  bool weights = true;  ///< runs know the hopper's weight (peak_force_bw has values)
};

/// Terrain i: hills with a crest every 10 m; odd terrains have a slippery patch at 12..16 m.
inline hop::Terrain sample_terrain(int i) {
  hop::Terrain t;
  t.index = i;
  t.terrain_class = i % 2 ? "slippery" : "hills";
  double y = 0;
  for (int k = 0; k < 30; ++k) {
    hop::Segment s;
    s.x0 = k;
    s.x1 = k + 1;
    s.y0 = y;
    double grade = i % 2 ? 0.0 : ((k / 5) % 2 ? -0.12 : 0.12) * (1 + 0.1 * i);
    y += grade;
    s.y1 = y;
    if (i % 2 && k >= 12 && k < 16) {
      s.material.mu_s = 0.2;
      s.material.mu_k = 0.1;
    }
    t.segments.push_back(s);
  }
  return t;
}

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// The stride lengths of run (terrain i, foot f) with n strides: period 2, or logistic-map chaos.
inline std::vector<double> sample_stride_lengths(int i, std::size_t f, bool periodic, int n) {
  double x = 0.31 + 0.01 * i;
  std::vector<double> len;
  for (int k = 0; k < n; ++k) {
    double l = periodic ? (k % 2 ? 0.42 : 0.36) + 0.002 * static_cast<double>(f) : 0.25 + 0.25 * x;
    x = 3.9 * x * (1 - x);
    len.push_back(hop::csv_rounded(l, hop::kStrideLengthPrecision));
  }
  return len;
}

/// Where a run's strides end, and their lengths' mean and standard deviation.
struct SampleWalk {
  double pos = 1.0, t = 0.5, mean = 0, sd = 0;
};

/// The stride rows of run r with stride lengths `len`, appended to `strides` when `keep`.
inline SampleWalk sample_strides(const hop::RunRow& r, const std::vector<double>& len, bool keep,
                                 std::vector<hop::StrideRow>& strides) {
  SampleWalk w;
  double sum = 0, sq = 0;
  const int n = static_cast<int>(len.size());
  for (int k = 0; k < n; ++k) {
    hop::StrideRow s;
    s.terrain = r.terrain;
    s.foot = r.foot;
    s.variant = r.variant;
    s.stride = k;
    s.t_touchdown_s = w.t;
    s.x_touchdown_m = w.pos;
    s.slope_deg = r.terrain % 2 ? 0.0 : 6.0;
    s.ground_angle_error_deg = 0.5;
    s.length_m = len[static_cast<std::size_t>(k)];
    s.period_s = 0.9;
    s.apex_m = 1.1;
    s.slipped = (k % 7 == 0) ? 1 : 0;
    s.torque_limited = (k % 3 == 0) ? 1 : 0;
    s.friction_use = 0.4;
    if (keep) strides.push_back(s);
    w.pos += s.length_m;
    w.t += s.period_s;
    sum += s.length_m;
    sq += s.length_m * s.length_m;
  }
  w.mean = sum / n;
  w.sd = std::sqrt(std::max(0.0, sq / n - w.mean * w.mean));
  return w;
}

/// The run of terrain i, foot f, variant v; its strides go to `strides`; n_fall counts the falls so far.
inline hop::RunRow sample_run(const SampleBatch& b, int i, std::size_t f, std::size_t v, int& n_fall,
                              std::vector<hop::StrideRow>& strides) {
  static const hop::FallCause kCauses[] = {hop::FallCause::tilt, hop::FallCause::body_contact,
                                           hop::FallCause::collapse, hop::FallCause::stall};
  hop::RunRow r;
  r.terrain = i;
  r.terrain_class = i % 2 ? "slippery" : "hills";
  r.foot = b.feet[f];
  r.variant = b.variants[v];
  // the second variant falls almost everywhere, the first rarely: decisive comparisons
  bool fell = b.falls && (v == 1 ? i % 12 != 5 : (i + static_cast<int>(f)) % 12 == 0);
  // stride series: period 2 for even (terrain + foot), else logistic-map chaos
  bool periodic = (i + static_cast<int>(f)) % 2 == 0;
  int n = fell ? 12 + i : 30 + 2 * i;
  const std::vector<double> len = sample_stride_lengths(i, f, periodic, n);
  const SampleWalk w = sample_strides(r, len, b.strides, strides);
  r.outcome = fell ? (n_fall % 4 == 3 ? hop::Outcome::stalled : hop::Outcome::fell) : hop::Outcome::completed;
  r.fall_cause = fell ? kCauses[n_fall % 4] : hop::FallCause::none;
  r.fall_time_s = fell ? w.t : NAN;
  r.fall_x_m = fell ? w.pos : NAN;
  if (fell) ++n_fall;
  r.sim_time_s = fell ? w.t : 40.0;
  r.distance_m = w.pos - 1.0;
  r.hops = n;
  r.slip_events = n / 7 + static_cast<int>(v) * 3;
  r.slip_distance_m = 0.01 * r.slip_events;
  r.torque_limited_stances = v == 0 ? n / 3 : 0;
  r.arm_touches = 0;
  r.max_friction_use = 0.6;
  r.stride_mean_m = w.mean;
  r.stride_cv = w.sd / w.mean;
  r.stride_return_slope = periodic ? -1.0 : -0.6;
  r.stride_period = periodic ? 2 : 0;
  r.stride_lyapunov = periodic ? NAN : 0.45;
  r.stride_sampen = NAN;
  r.chaotic = periodic ? 0 : 1;
  // model health: most touchdowns skid, the leg rarely reaches its stop, falls hit hard
  r.skid_events = n - n / 5 - static_cast<int>(f);
  r.stop_stances = (i + static_cast<int>(f)) % 4 == 0 ? 1 + static_cast<int>(v) : 0;
  r.backward_hops = static_cast<int>(std::count_if(len.begin(), len.end(), [](double l) { return l < 0; }));
  const double fd = static_cast<double>(f);
  r.peak_force_bw = !b.weights ? NAN : fell ? 9.5 + 0.5 * fd : 3.5 + 0.25 * fd + 0.05 * i;
  return r;
}

/// Writes the batch into dir (which must exist): terrains/, runs.csv, strides.csv, summary.csv,
/// comparisons.csv, manifest.json. Returns the run rows.
inline std::vector<hop::RunRow> write_sample_batch(const std::string& dir, const SampleBatch& b = {}) {
  ::mkdir((dir + "/terrains").c_str(), 0755);
  std::string terrains = hop::terrains_csv_header();
  for (int i = 0; i < b.terrains; ++i) {
    hop::Terrain t = sample_terrain(i);
    std::ofstream f(dir + "/terrains/" + hop::terrain_file_name(i), std::ios::binary);
    hop::write_segments_csv(t, f);
    terrains += hop::terrains_csv_row(t);
  }
  write_file(dir + "/terrains.csv", terrains);

  std::vector<hop::RunRow> runs;
  std::vector<hop::StrideRow> strides;
  int n_fall = 0;
  for (int i = 0; i < b.terrains; ++i)
    for (std::size_t f = 0; f < b.feet.size(); ++f)
      for (std::size_t v = 0; v < b.variants.size(); ++v) runs.push_back(sample_run(b, i, f, v, n_fall, strides));
  std::string text = hop::runs_csv_header();
  for (const hop::RunRow& r : runs) text += hop::format_csv(r);
  write_file(dir + "/runs.csv", text);
  text = hop::strides_csv_header();
  for (const hop::StrideRow& s : strides) text += hop::format_csv(s);
  write_file(dir + "/strides.csv", text);
  text = hop::summary_csv_header();
  for (const hop::SummaryRow& s : hop::summarize(runs)) text += hop::format_csv(s);
  write_file(dir + "/summary.csv", text);
  text = hop::comparisons_csv_header();
  for (const hop::ComparisonRow& c : hop::compare_pairs(runs, 0.05)) text += hop::format_csv(c);
  write_file(dir + "/comparisons.csv", text);
  if (b.manifest)
    write_file(dir + "/manifest.json",
               "{\n  \"version\": \"0.1.0\",\n  \"git_commit\": \"abc123def456\",\n  \"config_hash\": \"00ff\",\n"
               "  \"terrain_set_hash\": \"11ee\",\n  \"seed\": 7,\n  \"threads\": 2,\n  \"shard\": \"1/1\",\n"
               "  \"start_time\": \"2026-12-13T16:00:00Z\",\n  \"end_time\": \"2026-12-13T16:01:40Z\",\n"
               "  \"wall_seconds\": 100.25,\n  \"cpu_seconds\": 198.5,\n  \"simulated_seconds\": 1234.5,\n"
               "  \"physics_steps\": 1234500,\n  \"steps_per_second\": 12314.2,\n  \"runs_total\": " +
                   std::to_string(runs.size()) + ",\n  \"complete\": true\n}\n");
  return runs;
}

}  // namespace hoptest
