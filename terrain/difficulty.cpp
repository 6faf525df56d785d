// difficulty.cpp: the class knobs at a difficulty, and how a batch spreads its terrains over levels.
#include "difficulty.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "generator.h"

namespace hop {

namespace {

/// Radical inverse of j in base 2 (the van der Corput sequence): 0, 1/2, 1/4, 3/4, 1/8, ...
double van_der_corput(unsigned j) {
  double v = 0, f = 0.5;
  for (; j; j >>= 1, f *= 0.5)
    if (j & 1u) v += f;
  return v;
}

/// The N levels in the order of their first appearance in floor(N * vdc(j)), j = 0, 1, ...
std::vector<int> level_order(int levels) {
  std::vector<int> order;
  std::vector<bool> seen(static_cast<std::size_t>(levels), false);
  for (unsigned j = 0; static_cast<int>(order.size()) < levels; ++j) {
    int l = std::min(levels - 1, static_cast<int>(std::floor(levels * van_der_corput(j))));
    if (!seen[static_cast<std::size_t>(l)]) seen[static_cast<std::size_t>(l)] = true, order.push_back(l);
  }
  return order;
}

}  // namespace

TerrainParams params_at_difficulty(const TerrainParams& p, const std::string& terrain_class, double d) {
  if (!(d >= 0 && d <= 1)) throw std::invalid_argument("difficulty must be in [0, 1]");
  TerrainParams q = p;
  const DifficultyParams& r = p.difficulty;
  if (terrain_class == "hills") {
    q.hills.grade_max_deg = r.hills_grade_max_deg + r.hills_grade_max_span_deg * d;
    q.hills.grade_min_deg = r.hills_grade_min_share * q.hills.grade_max_deg;
  } else if (terrain_class == "rough") {
    q.rough.amplitude_m = r.rough_amplitude_m + r.rough_amplitude_span_m * d;
    q.max_grade_deg = r.rough_max_grade_deg + r.rough_max_grade_span_deg * d;  // the slope limit grows with it
  } else if (terrain_class == "steps") {
    q.steps.height_max_m = r.steps_height_max_m + r.steps_height_max_span_m * d;
    q.steps.height_min_m = r.steps_height_min_share * q.steps.height_max_m;
  } else if (terrain_class == "slippery") {
    q.slippery.mu_s_min = q.slippery.mu_s_max = r.slippery_mu_s - r.slippery_mu_s_drop * std::sqrt(d);
  } else if (terrain_class == "obstacles") {
    q.obstacles.height_max_m = r.obstacles_height_max_m + r.obstacles_height_max_span_m * d;
    q.obstacles.height_min_m = r.obstacles_height_min_share * q.obstacles.height_max_m;
    q.obstacles.count_min = q.obstacles.count_max =
        r.obstacles_count + static_cast<int>(std::lround(r.obstacles_count_span * d));
  }
  return q;
}

double level_difficulty(const std::string& terrain_class, int level, int levels) {
  if (terrain_class == "flat") return 0.0;
  if (levels <= 1) return 0.5;
  return static_cast<double>(level) / static_cast<double>(levels - 1);
}

int class_level(int k, int levels) {
  std::vector<int> order = level_order(levels);
  return order[static_cast<std::size_t>(k % levels)];
}

std::vector<double> batch_difficulties(const TerrainParams& p, std::uint64_t batch_seed, int count, int levels) {
  std::vector<double> out;
  if (levels <= 0) return out;
  const std::vector<int> order = level_order(levels);
  std::map<std::string, int> seen;  // terrains of each class so far
  out.reserve(static_cast<std::size_t>(std::max(0, count)));
  for (int i = 0; i < count; ++i) {
    std::string cls = terrain_class_of(p, batch_seed, i);
    int k = seen[cls]++;
    out.push_back(level_difficulty(cls, order[static_cast<std::size_t>(k % levels)], levels));
  }
  return out;
}

}  // namespace hop
