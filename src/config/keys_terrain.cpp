// keys_terrain.cpp: the [terrain] keys (owner: terrain generator). Ranges here are the
// per-key bounds; relations between keys (min <= max, some class weight > 0) are checked by
// validate_terrain_params (terrain/generator.h).
#include "config/key_decl.h"

namespace hop {

namespace {

// the whole profile, the class mix and the ground material
void profile_keys(std::vector<KeyDef>& k) {
  // whole profile
  k.push_back(HOP_REAL_KEY("terrain.length", "m", 10, 10000, "length of each generated profile", terrain.length));
  k.push_back(HOP_REAL_KEY("terrain.runup", "m", 2, 100,
                           "flat run-up at the start of each profile (the hopper starts on it)", terrain.runup));
  k.push_back(HOP_REAL_KEY("terrain.max_grade_deg", "deg", 0, 60, "steepest segment of any class except step risers",
                           terrain.max_grade_deg));
  k.push_back(HOP_REAL_KEY("terrain.simplify_tolerance_m", "m", 0, 0.1,
                           "vertical error bound of the CGAL profile simplification (0 = off)",
                           terrain.simplify_tolerance_m));

  // class mix
  k.push_back(
      HOP_REAL_KEY("terrain.classes.flat", "1", 0, 1000, "weight of class flat (0 disables it)", terrain.classes.flat));
  k.push_back(HOP_REAL_KEY("terrain.classes.hills", "1", 0, 1000,
                           "weight of class hills: ramps up and down with crests", terrain.classes.hills));
  k.push_back(HOP_REAL_KEY("terrain.classes.rough", "1", 0, 1000, "weight of class rough: fractal roughness",
                           terrain.classes.rough));
  k.push_back(HOP_REAL_KEY("terrain.classes.steps", "1", 0, 1000, "weight of class steps: small up/down steps",
                           terrain.classes.steps));
  k.push_back(HOP_REAL_KEY("terrain.classes.slippery", "1", 0, 1000, "weight of class slippery: low-friction patches",
                           terrain.classes.slippery));
  k.push_back(HOP_REAL_KEY("terrain.classes.obstacles", "1", 0, 1000, "weight of class obstacles: boxes to hop over",
                           terrain.classes.obstacles));

  // ground material (one draw per terrain)
  k.push_back(HOP_REAL_KEY("terrain.material.mu_s", "1", 0, kMaterialMuMax,
                           "static friction of the ground (paper's clay: 0.9)", terrain.material.mu_s));
  k.push_back(HOP_REAL_KEY("terrain.material.mu_k", "1", 0, kMaterialMuMax,
                           "sliding friction of the ground, <= material.mu_s", terrain.material.mu_k));
  k.push_back(HOP_REAL_KEY("terrain.material.restitution_min", "1", 0, kMaterialRestitutionMax,
                           "ground restitution drawn uniformly from [min, max]", terrain.material.restitution_min));
  k.push_back(HOP_REAL_KEY("terrain.material.restitution_max", "1", 0, kMaterialRestitutionMax,
                           "upper end of the ground restitution range", terrain.material.restitution_max));
  k.push_back(HOP_REAL_KEY("terrain.material.stiffness_min", "N/m", kMaterialStiffnessMin, kMaterialStiffnessMax,
                           "ground stiffness drawn log-uniformly from [min, max] (1e5 clay-soft .. 1e8 hard)",
                           terrain.material.stiffness_min));
  k.push_back(HOP_REAL_KEY("terrain.material.stiffness_max", "N/m", kMaterialStiffnessMin, kMaterialStiffnessMax,
                           "upper end of the ground stiffness range", terrain.material.stiffness_max));
  k.push_back(HOP_REAL_KEY("terrain.material.damping", "N*s/m", 0, kMaterialDampingMax, "ground contact damping",
                           terrain.material.damping));
}

// the ranges of the knobs of hills, rough and steps
void relief_keys(std::vector<KeyDef>& k) {
  // hills
  k.push_back(HOP_REAL_KEY("terrain.hills.grade_min_deg", "deg", 0, 45, "smallest ramp grade of a hill side",
                           terrain.hills.grade_min_deg));
  k.push_back(HOP_REAL_KEY("terrain.hills.grade_max_deg", "deg", 0, 45,
                           "largest ramp grade of a hill side, <= max_grade_deg", terrain.hills.grade_max_deg));
  k.push_back(HOP_REAL_KEY("terrain.hills.length_min_m", "m", 0.2, 1000, "shortest hill side (horizontal run)",
                           terrain.hills.length_min_m));
  k.push_back(HOP_REAL_KEY("terrain.hills.length_max_m", "m", 0.2, 1000, "longest hill side (horizontal run)",
                           terrain.hills.length_max_m));
  k.push_back(HOP_REAL_KEY("terrain.hills.gap_min_m", "m", 0, 1000, "shortest flat between two hills",
                           terrain.hills.gap_min_m));
  k.push_back(
      HOP_REAL_KEY("terrain.hills.gap_max_m", "m", 0, 1000, "longest flat between two hills", terrain.hills.gap_max_m));
  k.push_back(HOP_REAL_KEY(
      "terrain.hills.slippery_coverage", "1", 0, 1,
      "share of friction patches on a hills profile that are slippery (drawn as terrain.slippery.*; 0 = none)",
      terrain.hills.slippery_coverage));

  // rough
  k.push_back(HOP_REAL_KEY("terrain.rough.amplitude_m", "m", 0, 1,
                           "fBm roughness: RMS height difference over a 1 m lag", terrain.rough.amplitude_m));
  k.push_back(HOP_REAL_KEY("terrain.rough.hurst", "1", 0.05, 1,
                           "Hurst exponent of the roughness (0.5 Brownian, 1 smooth)", terrain.rough.hurst));
  k.push_back(HOP_REAL_KEY("terrain.rough.segment_m", "m", 0.02, 10,
                           "largest segment of a rough profile before simplification", terrain.rough.segment_m));

  // steps
  k.push_back(
      HOP_REAL_KEY("terrain.steps.height_min_m", "m", 0, 0.5, "smallest step height", terrain.steps.height_min_m));
  k.push_back(
      HOP_REAL_KEY("terrain.steps.height_max_m", "m", 0, 0.5, "largest step height", terrain.steps.height_max_m));
  k.push_back(HOP_REAL_KEY("terrain.steps.spacing_min_m", "m", 0.1, 1000, "shortest flat between two steps",
                           terrain.steps.spacing_min_m));
  k.push_back(HOP_REAL_KEY("terrain.steps.spacing_max_m", "m", 0.1, 1000, "longest flat between two steps",
                           terrain.steps.spacing_max_m));
  k.push_back(HOP_REAL_KEY("terrain.steps.riser_m", "m", 0.005, 1,
                           "horizontal run of a step riser (the profile stays x-monotone)", terrain.steps.riser_m));
  k.push_back(
      HOP_REAL_KEY("terrain.steps.up_share", "1", 0, 1, "probability that a step goes up", terrain.steps.up_share));
}

// the ranges of the knobs of slippery and obstacles
void patch_keys(std::vector<KeyDef>& k) {
  // slippery
  k.push_back(HOP_REAL_KEY("terrain.slippery.patch_length_min_m", "m", 0.1, 10000, "shortest friction patch",
                           terrain.slippery.patch_length_min_m));
  k.push_back(HOP_REAL_KEY("terrain.slippery.patch_length_max_m", "m", 0.1, 10000, "longest friction patch",
                           terrain.slippery.patch_length_max_m));
  k.push_back(HOP_REAL_KEY("terrain.slippery.coverage", "1", 0, 1,
                           "probability that a patch is slippery; 1 = the whole profile, run-up included",
                           terrain.slippery.coverage));
  k.push_back(HOP_REAL_KEY("terrain.slippery.mu_s_min", "1", 0, kMaterialMuMax,
                           "static friction of a slippery patch drawn from [min, max]", terrain.slippery.mu_s_min));
  k.push_back(HOP_REAL_KEY("terrain.slippery.mu_s_max", "1", 0, kMaterialMuMax,
                           "upper end of the slippery patch static friction", terrain.slippery.mu_s_max));
  k.push_back(HOP_REAL_KEY("terrain.slippery.mu_k_ratio_min", "1", 0, 1,
                           "slippery patch mu_k = mu_s * ratio, ratio from [min, max]",
                           terrain.slippery.mu_k_ratio_min));
  k.push_back(HOP_REAL_KEY("terrain.slippery.mu_k_ratio_max", "1", 0, 1, "upper end of the mu_k / mu_s ratio",
                           terrain.slippery.mu_k_ratio_max));

  // obstacles
  k.push_back(HOP_INT_KEY("terrain.obstacles.count_min", "", 0, 1000, "fewest obstacles on an obstacles terrain",
                          terrain.obstacles.count_min));
  k.push_back(HOP_INT_KEY("terrain.obstacles.count_max", "", 0, 1000, "most obstacles on an obstacles terrain",
                          terrain.obstacles.count_max));
  k.push_back(HOP_REAL_KEY("terrain.obstacles.width_min_m", "m", 0.01, 10, "narrowest obstacle box",
                           terrain.obstacles.width_min_m));
  k.push_back(HOP_REAL_KEY("terrain.obstacles.width_max_m", "m", 0.01, 10, "widest obstacle box",
                           terrain.obstacles.width_max_m));
  k.push_back(HOP_REAL_KEY("terrain.obstacles.height_min_m", "m", 0.005, 2, "lowest obstacle box",
                           terrain.obstacles.height_min_m));
  k.push_back(HOP_REAL_KEY("terrain.obstacles.height_max_m", "m", 0.005, 2,
                           "highest obstacle box (keep it low enough to hop over)", terrain.obstacles.height_max_m));
  k.push_back(HOP_REAL_KEY("terrain.obstacles.moving_share", "1", 0, 1, "probability that an obstacle moves",
                           terrain.obstacles.moving_share));
  k.push_back(HOP_REAL_KEY("terrain.obstacles.speed_min_m_s", "m/s", 0, 10, "slowest moving obstacle",
                           terrain.obstacles.speed_min_m_s));
  k.push_back(HOP_REAL_KEY("terrain.obstacles.speed_max_m_s", "m/s", 0, 10, "fastest moving obstacle",
                           terrain.obstacles.speed_max_m_s));
  k.push_back(HOP_REAL_KEY("terrain.obstacles.travel_min_m", "m", 0, 100,
                           "smallest half range of motion of a moving obstacle", terrain.obstacles.travel_min_m));
  k.push_back(HOP_REAL_KEY("terrain.obstacles.travel_max_m", "m", 0, 100,
                           "largest half range of motion of a moving obstacle", terrain.obstacles.travel_max_m));
  k.push_back(HOP_REAL_KEY("terrain.obstacles.spacing_min_m", "m", 0.1, 1000,
                           "least free ground between two obstacles' swept footprints",
                           terrain.obstacles.spacing_min_m));
  k.push_back(HOP_REAL_KEY("terrain.obstacles.ground_roughness_m", "m", 0, 1,
                           "fBm amplitude (as rough.amplitude_m) of the ground under the obstacles",
                           terrain.obstacles.ground_roughness_m));
}

// each class's knobs at difficulty d (batch.levels > 0)
void difficulty_keys(std::vector<KeyDef>& k) {
  // difficulty ramps (batch.levels > 0): each class's knobs at difficulty d in [0, 1], in place of
  // its ranges above: the value at d = 0 plus the span times d
  k.push_back(HOP_REAL_KEY("terrain.difficulty.hills_grade_max_deg", "deg", 0, 45,
                           "hills: steepest ramp at difficulty 0", terrain.difficulty.hills_grade_max_deg));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.hills_grade_max_span_deg", "deg", 0, 45,
                           "hills: added to the steepest ramp at difficulty 1 (times d in between)",
                           terrain.difficulty.hills_grade_max_span_deg));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.hills_grade_min_share", "1", 0, 1,
                           "hills: each ramp's grade at least this share of the steepest",
                           terrain.difficulty.hills_grade_min_share));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.rough_amplitude_m", "m", 0, 1, "rough: fBm amplitude at difficulty 0",
                           terrain.difficulty.rough_amplitude_m));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.rough_amplitude_span_m", "m", 0, 1,
                           "rough: added to the amplitude at difficulty 1", terrain.difficulty.rough_amplitude_span_m));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.rough_max_grade_deg", "deg", 0, 60,
                           "rough: the profile's slope limit (max_grade_deg) at difficulty 0",
                           terrain.difficulty.rough_max_grade_deg));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.rough_max_grade_span_deg", "deg", 0, 60,
                           "rough: added to the slope limit at difficulty 1",
                           terrain.difficulty.rough_max_grade_span_deg));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.steps_height_max_m", "m", 0, 1, "steps: highest step at difficulty 0",
                           terrain.difficulty.steps_height_max_m));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.steps_height_max_span_m", "m", 0, 1,
                           "steps: added to the highest step at difficulty 1",
                           terrain.difficulty.steps_height_max_span_m));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.steps_height_min_share", "1", 0, 1,
                           "steps: each step at least this share of the highest",
                           terrain.difficulty.steps_height_min_share));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.slippery_mu_s", "1", 0, kMaterialMuMax,
                           "slippery: static friction of the slippery patches at difficulty 0",
                           terrain.difficulty.slippery_mu_s));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.slippery_mu_s_drop", "1", 0, kMaterialMuMax,
                           "slippery: taken off the patches' static friction times sqrt(d), <= slippery_mu_s",
                           terrain.difficulty.slippery_mu_s_drop));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.obstacles_height_max_m", "m", 0, 1,
                           "obstacles: highest box at difficulty 0", terrain.difficulty.obstacles_height_max_m));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.obstacles_height_max_span_m", "m", 0, 1,
                           "obstacles: added to the highest box at difficulty 1",
                           terrain.difficulty.obstacles_height_max_span_m));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.obstacles_height_min_share", "1", 0, 1,
                           "obstacles: each box at least this share of the highest",
                           terrain.difficulty.obstacles_height_min_share));
  k.push_back(HOP_INT_KEY("terrain.difficulty.obstacles_count", "1", 0, 1000, "obstacles: boxes at difficulty 0",
                          terrain.difficulty.obstacles_count));
  k.push_back(HOP_REAL_KEY("terrain.difficulty.obstacles_count_span", "1", 0, 1000,
                           "obstacles: added to the box count at difficulty 1 (rounded)",
                           terrain.difficulty.obstacles_count_span));
}

}  // namespace

void add_terrain_keys(std::vector<KeyDef>& k) {
  profile_keys(k);
  relief_keys(k);
  patch_keys(k);
  difficulty_keys(k);
}

}  // namespace hop
