// generator.h: random terrain profiles of the six classes, deterministic in (batch seed, index).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "params.h"
#include "terrain.h"

namespace hop {

/// Terrain `index` of a batch. Depends only on (p, batch_seed, index): the same bytes whatever the
/// number of terrains, the thread or the order. Coordinates are rounded to 1e-6 m and stiffness /
/// damping to 0.1 so that the CSV files written from it read back to the identical Terrain.
/// Call validate_terrain_params(p) first. With a difficulty d in [0, 1] (terrain/difficulty.h) the
/// class's knobs are those of level d instead of the [terrain] ranges; NaN = no levels.
Terrain generate_terrain(const TerrainParams& p, std::uint64_t batch_seed, int index, double difficulty = NAN);

/// The class that generate_terrain(p, batch_seed, index) draws (cheap: one random draw).
std::string terrain_class_of(const TerrainParams& p, std::uint64_t batch_seed, int index);

/// Checks relations between the [terrain] keys (min <= max, some class weight > 0, mu_k <= mu_s,
/// hill grades within max_grade_deg, run-up shorter than the profile). Throws std::invalid_argument
/// with a one-line message naming the keys.
void validate_terrain_params(const TerrainParams& p);

/// The per-terrain seed derived from (batch seed, index) (written to terrains.csv).
std::uint64_t terrain_seed(std::uint64_t batch_seed, int index);

/// Where the hopper starts on a profile: a few metres into its leading flat (the run-up).
double default_start_x(const Terrain& t);

}  // namespace hop
