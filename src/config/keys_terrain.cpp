// keys_terrain.cpp: the [terrain] keys (owner: terrain generator). Ranges here are the
// per-key bounds; relations between keys (min <= max, some class weight > 0) are checked by
// validate_terrain_params (terrain/generator.h).
#include "config/config.h"

namespace hop {

// one real / int key of [terrain]: name relative to "terrain.", field relative to c.terrain
#define HOP_TREAL(name, unit, lo, hi, doc, field) \
  k.push_back(real_key("terrain." name, unit, lo, hi, doc, [](Config& c) -> double& { return c.terrain.field; }))
#define HOP_TINT(name, unit, lo, hi, doc, field) \
  k.push_back(int_key("terrain." name, unit, lo, hi, doc, [](Config& c) -> int& { return c.terrain.field; }))

void add_terrain_keys(std::vector<KeyDef>& k) {
  // whole profile
  HOP_TREAL("length", "m", 10, 10000, "length of each generated profile", length);
  HOP_TREAL("runup", "m", 2, 100, "flat run-up at the start of each profile (the hopper starts on it)", runup);
  HOP_TREAL("max_grade_deg", "deg", 0, 60, "steepest segment of any class except step risers", max_grade_deg);
  HOP_TREAL("simplify_tolerance_m", "m", 0, 0.1,
            "vertical error bound of the CGAL profile simplification (0 = off)", simplify_tolerance_m);

  // class mix
  HOP_TREAL("classes.flat", "1", 0, 1000, "weight of class flat (0 disables it)", classes.flat);
  HOP_TREAL("classes.hills", "1", 0, 1000, "weight of class hills: ramps up and down with crests", classes.hills);
  HOP_TREAL("classes.rough", "1", 0, 1000, "weight of class rough: fractal roughness", classes.rough);
  HOP_TREAL("classes.steps", "1", 0, 1000, "weight of class steps: small up/down steps", classes.steps);
  HOP_TREAL("classes.slippery", "1", 0, 1000, "weight of class slippery: low-friction patches", classes.slippery);
  HOP_TREAL("classes.obstacles", "1", 0, 1000, "weight of class obstacles: boxes to hop over", classes.obstacles);

  // ground material (one draw per terrain)
  HOP_TREAL("material.mu_s", "1", 0, kMaterialMuMax, "static friction of the ground (paper's clay: 0.9)", material.mu_s);
  HOP_TREAL("material.mu_k", "1", 0, kMaterialMuMax, "sliding friction of the ground, <= material.mu_s", material.mu_k);
  HOP_TREAL("material.restitution_min", "1", 0, kMaterialRestitutionMax, "ground restitution drawn uniformly from [min, max]",
            material.restitution_min);
  HOP_TREAL("material.restitution_max", "1", 0, kMaterialRestitutionMax, "upper end of the ground restitution range", material.restitution_max);
  HOP_TREAL("material.stiffness_min", "N/m", kMaterialStiffnessMin, kMaterialStiffnessMax,
            "ground stiffness drawn log-uniformly from [min, max] (1e5 clay-soft .. 1e8 hard)", material.stiffness_min);
  HOP_TREAL("material.stiffness_max", "N/m", kMaterialStiffnessMin, kMaterialStiffnessMax, "upper end of the ground stiffness range", material.stiffness_max);
  HOP_TREAL("material.damping", "N*s/m", 0, kMaterialDampingMax, "ground contact damping", material.damping);

  // hills
  HOP_TREAL("hills.grade_min_deg", "deg", 0, 45, "smallest ramp grade of a hill side", hills.grade_min_deg);
  HOP_TREAL("hills.grade_max_deg", "deg", 0, 45, "largest ramp grade of a hill side, <= max_grade_deg", hills.grade_max_deg);
  HOP_TREAL("hills.length_min_m", "m", 0.2, 1000, "shortest hill side (horizontal run)", hills.length_min_m);
  HOP_TREAL("hills.length_max_m", "m", 0.2, 1000, "longest hill side (horizontal run)", hills.length_max_m);
  HOP_TREAL("hills.gap_min_m", "m", 0, 1000, "shortest flat between two hills", hills.gap_min_m);
  HOP_TREAL("hills.gap_max_m", "m", 0, 1000, "longest flat between two hills", hills.gap_max_m);
  HOP_TREAL("hills.slippery_coverage", "1", 0, 1,
            "share of friction patches on a hills profile that are slippery (drawn as terrain.slippery.*; 0 = none)",
            hills.slippery_coverage);

  // rough
  HOP_TREAL("rough.amplitude_m", "m", 0, 1, "fBm roughness: RMS height difference over a 1 m lag", rough.amplitude_m);
  HOP_TREAL("rough.hurst", "1", 0.05, 1, "Hurst exponent of the roughness (0.5 Brownian, 1 smooth)", rough.hurst);
  HOP_TREAL("rough.segment_m", "m", 0.02, 10, "largest segment of a rough profile before simplification", rough.segment_m);

  // steps
  HOP_TREAL("steps.height_min_m", "m", 0, 0.5, "smallest step height", steps.height_min_m);
  HOP_TREAL("steps.height_max_m", "m", 0, 0.5, "largest step height", steps.height_max_m);
  HOP_TREAL("steps.spacing_min_m", "m", 0.1, 1000, "shortest flat between two steps", steps.spacing_min_m);
  HOP_TREAL("steps.spacing_max_m", "m", 0.1, 1000, "longest flat between two steps", steps.spacing_max_m);
  HOP_TREAL("steps.riser_m", "m", 0.005, 1, "horizontal run of a step riser (the profile stays x-monotone)", steps.riser_m);
  HOP_TREAL("steps.up_share", "1", 0, 1, "probability that a step goes up", steps.up_share);

  // slippery
  HOP_TREAL("slippery.patch_length_min_m", "m", 0.1, 10000, "shortest friction patch", slippery.patch_length_min_m);
  HOP_TREAL("slippery.patch_length_max_m", "m", 0.1, 10000, "longest friction patch", slippery.patch_length_max_m);
  HOP_TREAL("slippery.coverage", "1", 0, 1,
            "probability that a patch is slippery; 1 = the whole profile, run-up included", slippery.coverage);
  HOP_TREAL("slippery.mu_s_min", "1", 0, kMaterialMuMax, "static friction of a slippery patch drawn from [min, max]", slippery.mu_s_min);
  HOP_TREAL("slippery.mu_s_max", "1", 0, kMaterialMuMax, "upper end of the slippery patch static friction", slippery.mu_s_max);
  HOP_TREAL("slippery.mu_k_ratio_min", "1", 0, 1, "slippery patch mu_k = mu_s * ratio, ratio from [min, max]",
            slippery.mu_k_ratio_min);
  HOP_TREAL("slippery.mu_k_ratio_max", "1", 0, 1, "upper end of the mu_k / mu_s ratio", slippery.mu_k_ratio_max);

  // obstacles
  HOP_TINT("obstacles.count_min", "", 0, 1000, "fewest obstacles on an obstacles terrain", obstacles.count_min);
  HOP_TINT("obstacles.count_max", "", 0, 1000, "most obstacles on an obstacles terrain", obstacles.count_max);
  HOP_TREAL("obstacles.width_min_m", "m", 0.01, 10, "narrowest obstacle box", obstacles.width_min_m);
  HOP_TREAL("obstacles.width_max_m", "m", 0.01, 10, "widest obstacle box", obstacles.width_max_m);
  HOP_TREAL("obstacles.height_min_m", "m", 0.005, 2, "lowest obstacle box", obstacles.height_min_m);
  HOP_TREAL("obstacles.height_max_m", "m", 0.005, 2, "highest obstacle box (keep it low enough to hop over)",
            obstacles.height_max_m);
  HOP_TREAL("obstacles.moving_share", "1", 0, 1, "probability that an obstacle moves", obstacles.moving_share);
  HOP_TREAL("obstacles.speed_min_m_s", "m/s", 0, 10, "slowest moving obstacle", obstacles.speed_min_m_s);
  HOP_TREAL("obstacles.speed_max_m_s", "m/s", 0, 10, "fastest moving obstacle", obstacles.speed_max_m_s);
  HOP_TREAL("obstacles.travel_min_m", "m", 0, 100, "smallest half range of motion of a moving obstacle",
            obstacles.travel_min_m);
  HOP_TREAL("obstacles.travel_max_m", "m", 0, 100, "largest half range of motion of a moving obstacle",
            obstacles.travel_max_m);
  HOP_TREAL("obstacles.spacing_min_m", "m", 0.1, 1000, "least free ground between two obstacles' swept footprints",
            obstacles.spacing_min_m);
  HOP_TREAL("obstacles.ground_roughness_m", "m", 0, 1,
            "fBm amplitude (as rough.amplitude_m) of the ground under the obstacles", obstacles.ground_roughness_m);
}

#undef HOP_TREAL
#undef HOP_TINT

}  // namespace hop
