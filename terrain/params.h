// params.h: the [terrain] section — what the generator makes. Units and ranges are documented
// on each field and in the key table (src/config_keys_terrain.cpp), which is the one place the
// parser and docs/config.md come from.
#pragma once

namespace hop {

/// Class mix: each terrain draws its class with these weights (0 disables a class).
struct TerrainClassWeights {
  double flat = 0.10;       ///< flat ground, 1, [0, 1000]
  double hills = 0.30;      ///< ramps up and down with crests, 1, [0, 1000]
  double rough = 0.20;      ///< fractal (fBm) roughness, 1, [0, 1000]
  double steps = 0.15;      ///< small up/down steps, 1, [0, 1000]
  double slippery = 0.10;   ///< flat ground with low-friction patches, 1, [0, 1000]
  double obstacles = 0.15;  ///< nearly flat ground with boxes to hop over, 1, [0, 1000]
};

/// Ground material of a terrain (drawn once per terrain). Default: the paper's clay.
struct TerrainMaterialParams {
  double mu_s = 0.9;               ///< static friction, 1, [0, 5]
  double mu_k = 0.7;               ///< sliding friction, 1, [0, mu_s]
  double restitution_min = 0.0;    ///< restitution drawn uniformly in [min, max], 1, [0, 1]
  double restitution_max = 0.1;    ///< 1, [0, 1]
  double stiffness_min = 1.0e5;    ///< stiffness drawn log-uniformly in [min, max], N/m, [1e3, 1e9]
  double stiffness_max = 4.0e5;    ///< N/m, [1e3, 1e9]
  double damping = 2.0e3;          ///< contact damping, N·s/m, [0, 1e7]
};

/// `hills`: flat gaps, then a ramp up and a ramp down (a crest), repeated.
struct HillParams {
  double grade_min_deg = 3.0;   ///< smallest ramp grade, deg, [0, 45]
  double grade_max_deg = 15.0;  ///< largest ramp grade, deg, [0, 45]
  double length_min_m = 3.0;    ///< shortest ramp (horizontal), m, [0.2, 1000]
  double length_max_m = 12.0;   ///< longest ramp (horizontal), m, [0.2, 1000]
  double gap_min_m = 1.0;       ///< shortest flat between hills, m, [0, 1000]
  double gap_max_m = 6.0;       ///< longest flat between hills, m, [0, 1000]
};

/// `rough`: fractional Brownian profile, slope-limited to TerrainParams::max_grade_deg.
struct RoughParams {
  double amplitude_m = 0.02;  ///< RMS height difference over a 1 m lag, m, [0, 1]
  double hurst = 0.7;         ///< Hurst exponent (0.5 = Brownian, 1 = smooth), 1, [0.05, 1]
  double segment_m = 0.25;    ///< largest segment length before simplification, m, [0.02, 10]
};

/// `steps`: flats joined by short steep risers, up or down.
struct StepParams {
  double height_min_m = 0.01;   ///< smallest step height, m, [0, 0.5]
  double height_max_m = 0.04;   ///< largest step height, m, [0, 0.5]
  double spacing_min_m = 1.5;   ///< shortest flat between steps, m, [0.1, 1000]
  double spacing_max_m = 5.0;   ///< longest flat between steps, m, [0.1, 1000]
  double riser_m = 0.05;        ///< horizontal run of a riser, m, [0.005, 1]
  double up_share = 0.5;        ///< probability that a step goes up, 1, [0, 1]
};

/// `slippery`: flat ground cut into patches; each patch is slippery with probability `coverage`.
struct SlipperyParams {
  double patch_length_min_m = 2.0;   ///< shortest patch, m, [0.1, 10000]
  double patch_length_max_m = 10.0;  ///< longest patch, m, [0.1, 10000]
  double coverage = 0.5;             ///< share of patches that are slippery; 1 = everywhere incl. run-up, 1, [0, 1]
  double mu_s_min = 0.2;             ///< slippery patch mu_s drawn in [min, max], 1, [0, 5]
  double mu_s_max = 0.5;             ///< 1, [0, 5]
  double mu_k_ratio_min = 0.5;       ///< patch mu_k = mu_s * ratio, ratio in [min, max], 1, [0, 1]
  double mu_k_ratio_max = 0.8;       ///< 1, [0, 1]
};

/// `obstacles`: boxes, stationary or moving, on nearly flat (slightly rough) ground.
struct ObstacleParams {
  int count_min = 2;                 ///< fewest obstacles, 1, [0, 1000]
  int count_max = 6;                 ///< most obstacles, 1, [0, 1000]
  double width_min_m = 0.1;          ///< m, [0.01, 10]
  double width_max_m = 0.4;          ///< m, [0.01, 10]
  double height_min_m = 0.05;        ///< m, [0.005, 2]
  double height_max_m = 0.15;        ///< m, [0.005, 2]
  double moving_share = 0.3;         ///< probability that an obstacle moves, 1, [0, 1]
  double speed_min_m_s = 0.05;       ///< speed of a moving obstacle, m/s, [0, 10]
  double speed_max_m_s = 0.3;        ///< m/s, [0, 10]
  double travel_min_m = 0.3;         ///< half range of motion, m, [0, 100]
  double travel_max_m = 1.5;         ///< m, [0, 100]
  double spacing_min_m = 2.0;        ///< least free ground between swept footprints, m, [0.1, 1000]
  double ground_roughness_m = 0.005; ///< fBm amplitude of the ground under them (see RoughParams), m, [0, 1]
};

/// Generator parameters ([terrain] in the config).
struct TerrainParams {
  double length = 100.0;  ///< profile length, m, [10, 10000]
  double runup = 8.0;     ///< flat run-up at the start, m, [2, 100]
  double max_grade_deg = 20.0;           ///< steepest non-riser segment of any class, deg, [0, 60]
  double simplify_tolerance_m = 0.001;   ///< vertical error bound of simplification, 0 = off, m, [0, 0.1]
  TerrainClassWeights classes;
  TerrainMaterialParams material;
  HillParams hills;
  RoughParams rough;
  StepParams steps;
  SlipperyParams slippery;
  ObstacleParams obstacles;
};

}  // namespace hop
