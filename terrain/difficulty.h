// difficulty.h: terrain levels — one number d in [0, 1] per terrain that sets its class's knobs, from
// easy (d = 0) to hard (d = 1), and the spread of a batch's terrains over `batch.levels` levels.
//
// The mapping of each class (docs/terrain.md, "Difficulty levels"):
//   flat       no knob: always d = 0 (the reference ground)
//   hills      ramp grade: the steepest ramp is 8 + 24 d degrees, ramps drawn in [0.6, 1] x that
//   rough      fBm amplitude (RMS height difference over 1 m) 0.01 + 0.24 d m, slope limit 10 + 35 d deg
//   steps      riser height: the highest step is 0.02 + 0.23 d m, steps drawn in [0.5, 1] x that
//   slippery   friction of the slippery patches, clay to ice: mu_s = 0.9 - 0.85 sqrt(d) (0.9 .. 0.05)
//   obstacles  box height 0.02 + 0.20 d m (drawn in [0.7, 1] x that), count 1 + round(6 d)
// A levelled terrain takes these knobs instead of the class's [terrain] ranges; everything else
// (lengths, gaps, spacing, the material, the random draws) is as without levels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "params.h"

namespace hop {

/// The terrain parameters of a class at difficulty d in [0, 1]: `p` with that class's knobs replaced.
TerrainParams params_at_difficulty(const TerrainParams& p, const std::string& terrain_class, double d);

/// The difficulty that a terrain of `terrain_class` gets at level `level` of `levels` (0-based,
/// levels >= 1): level / (levels - 1), 0.5 for a single level, and 0 for flat ground.
double level_difficulty(const std::string& terrain_class, int level, int levels);

/// The level (0 .. levels-1) of the k-th terrain (0-based) of a class: the levels in a fixed
/// low-discrepancy order (van der Corput), repeated, so that any prefix of a class's terrains
/// spreads over the whole range and every `levels` consecutive ones cover each level once.
int class_level(int k, int levels);

/// The difficulty of terrains 0 .. count-1 of a batch (classes drawn as generate_terrain draws
/// them), or an empty vector when levels == 0 (no levels: the [terrain] ranges apply). Terrain i's
/// value depends only on (p, batch_seed, levels, i): a shorter batch is a prefix of a longer one.
std::vector<double> batch_difficulties(const TerrainParams& p, std::uint64_t batch_seed, int count, int levels);

}  // namespace hop
