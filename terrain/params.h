// params.h: the [terrain] section — what the generator makes. Units and ranges: the key table
// (src/config/keys_terrain.cpp), the one place the parser and docs/config.md come from.
#pragma once

namespace hop {

/// Class mix: each terrain draws its class with these weights (0 disables a class).
struct TerrainClassWeights {
  double flat = 0.10;       ///< flat ground, 1
  double hills = 0.30;      ///< ramps up and down with crests, 1
  double rough = 0.20;      ///< fractal (fBm) roughness, 1
  double steps = 0.15;      ///< small up/down steps, 1
  double slippery = 0.10;   ///< flat ground with low-friction patches, 1
  double obstacles = 0.15;  ///< nearly flat ground with boxes to hop over, 1
};

/// The physically meaningful contact materials: what a terrain file may hold (terrain_io.cpp) and
/// the range of the [terrain] material keys (src/config/keys_terrain.cpp). A stiffness below 1e3 N/m
/// is no ground (the hopper sinks through it; 1e-323 makes ODE's contact softness infinite).
constexpr double kMaterialMuMax = 5.0;              ///< mu_s, mu_k in [0, 5]
constexpr double kMaterialRestitutionMax = 1.0;     ///< restitution in [0, 1]
constexpr double kMaterialStiffnessMin = 1.0e3;     ///< stiffness in [1e3, 1e9] N/m
constexpr double kMaterialStiffnessMax = 1.0e9;
constexpr double kMaterialDampingMax = 1.0e7;       ///< damping in [0, 1e7] N*s/m

/// Ground material of a terrain (drawn once per terrain). Default: the paper's clay.
struct TerrainMaterialParams {
  double mu_s = 0.9;               ///< static friction, 1
  double mu_k = 0.7;               ///< sliding friction, 1, [0, mu_s]
  double restitution_min = 0.0;    ///< restitution drawn uniformly in [min, max], 1
  double restitution_max = 0.1;    ///< 1
  double stiffness_min = 1.0e5;    ///< stiffness drawn log-uniformly in [min, max], N/m
  double stiffness_max = 4.0e5;    ///< N/m
  double damping = 2.0e3;          ///< contact damping, N·s/m
};

/// `hills`: flat gaps, then a ramp up and a ramp down (a crest), repeated.
struct HillParams {
  double grade_min_deg = 3.0;   ///< smallest ramp grade, deg
  double grade_max_deg = 15.0;  ///< largest ramp grade, deg
  double length_min_m = 3.0;    ///< shortest ramp (horizontal), m
  double length_max_m = 12.0;   ///< longest ramp (horizontal), m
  double gap_min_m = 1.0;       ///< shortest flat between hills, m
  double gap_max_m = 6.0;       ///< longest flat between hills, m
  /// share of slippery friction patches on a hills profile (patch lengths and friction as the
  /// slippery class draws them); 0 = the hills have the ground material throughout
  double slippery_coverage = 0.0;
};

/// `rough`: fractional Brownian profile, slope-limited to TerrainParams::max_grade_deg.
struct RoughParams {
  double amplitude_m = 0.02;  ///< RMS height difference over a 1 m lag, m
  double hurst = 0.7;         ///< Hurst exponent (0.5 = Brownian, 1 = smooth), 1
  double segment_m = 0.25;    ///< largest segment length before simplification, m
};

/// `steps`: flats joined by short steep risers, up or down.
struct StepParams {
  double height_min_m = 0.01;   ///< smallest step height, m
  double height_max_m = 0.04;   ///< largest step height, m
  double spacing_min_m = 1.5;   ///< shortest flat between steps, m
  double spacing_max_m = 5.0;   ///< longest flat between steps, m
  double riser_m = 0.05;        ///< horizontal run of a riser, m
  double up_share = 0.5;        ///< probability that a step goes up, 1
};

/// `slippery`: flat ground cut into patches; each patch is slippery with probability `coverage`.
struct SlipperyParams {
  double patch_length_min_m = 2.0;   ///< shortest patch, m
  double patch_length_max_m = 10.0;  ///< longest patch, m
  double coverage = 0.5;             ///< share of patches that are slippery; 1 = everywhere incl. run-up, 1
  double mu_s_min = 0.2;             ///< slippery patch mu_s drawn in [min, max], 1
  double mu_s_max = 0.5;             ///< 1
  double mu_k_ratio_min = 0.5;       ///< patch mu_k = mu_s * ratio, ratio in [min, max], 1
  double mu_k_ratio_max = 0.8;       ///< 1
};

/// `obstacles`: boxes, stationary or moving, on nearly flat (slightly rough) ground.
struct ObstacleParams {
  int count_min = 2;                 ///< fewest obstacles, 1
  int count_max = 6;                 ///< most obstacles, 1
  double width_min_m = 0.1;          ///< m
  double width_max_m = 0.4;          ///< m
  double height_min_m = 0.05;        ///< m
  double height_max_m = 0.15;        ///< m
  double moving_share = 0.3;         ///< probability that an obstacle moves, 1
  double speed_min_m_s = 0.05;       ///< speed of a moving obstacle, m/s
  double speed_max_m_s = 0.3;        ///< m/s
  double travel_min_m = 0.3;         ///< half range of motion, m
  double travel_max_m = 1.5;         ///< m
  double spacing_min_m = 2.0;        ///< least free ground between swept footprints, m
  double ground_roughness_m = 0.005; ///< fBm amplitude of the ground under them (see RoughParams), m
};

/// Generator parameters ([terrain] in the config).
/// [terrain.difficulty]: the ramps that set each class's knobs at difficulty d in [0, 1] when the
/// batch has levels (batch.levels > 0), in place of that class's [terrain] ranges: a knob is its
/// value at d = 0 plus its span times d (docs/terrain.md, "Difficulty levels").
struct DifficultyParams {
  double hills_grade_max_deg = 8.0;          ///< hills: steepest ramp at d = 0, deg
  double hills_grade_max_span_deg = 24.0;    ///< hills: added to the steepest ramp at d = 1, deg
  double hills_grade_min_share = 0.6;        ///< hills: each ramp at least this share of the steepest, 1
  double rough_amplitude_m = 0.01;           ///< rough: fBm amplitude at d = 0, m
  double rough_amplitude_span_m = 0.24;      ///< rough: added to the amplitude at d = 1, m
  double rough_max_grade_deg = 10.0;         ///< rough: the profile's slope limit at d = 0, deg
  double rough_max_grade_span_deg = 35.0;    ///< rough: added to the slope limit at d = 1, deg
  double steps_height_max_m = 0.02;          ///< steps: highest step at d = 0, m
  double steps_height_max_span_m = 0.23;     ///< steps: added to the highest step at d = 1, m
  double steps_height_min_share = 0.5;       ///< steps: each step at least this share of the highest, 1
  double slippery_mu_s = 0.9;                ///< slippery: the patches' static friction at d = 0, 1
  double slippery_mu_s_drop = 0.85;          ///< slippery: taken off times sqrt(d), 1
  double obstacles_height_max_m = 0.02;      ///< obstacles: highest box at d = 0, m
  double obstacles_height_max_span_m = 0.20; ///< obstacles: added to the highest box at d = 1, m
  double obstacles_height_min_share = 0.7;   ///< obstacles: each box at least this share of the highest, 1
  int obstacles_count = 1;                   ///< obstacles: boxes at d = 0, 1
  double obstacles_count_span = 6.0;         ///< obstacles: added to the count at d = 1 (rounded), 1
};

struct TerrainParams {
  double length = 100.0;  ///< profile length, m
  double runup = 8.0;     ///< flat run-up at the start, m
  double max_grade_deg = 20.0;           ///< steepest non-riser segment of any class, deg
  double simplify_tolerance_m = 0.001;   ///< vertical error bound of simplification, 0 = off, m
  TerrainClassWeights classes;
  TerrainMaterialParams material;
  HillParams hills;
  RoughParams rough;
  StepParams steps;
  SlipperyParams slippery;
  ObstacleParams obstacles;
  DifficultyParams difficulty;
};

}  // namespace hop
