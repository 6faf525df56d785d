// generator.cpp: the six terrain classes, their materials and obstacles (no CGAL here; the
// simplification is in simplify.cpp).
#include "generator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "difficulty.h"
#include "geometry.h"
#include "util/rng.h"
#include "util/units.h"

namespace hop {

namespace {

constexpr double kMinVertexGap = 0.005;  // m, no breakpoint closer than this to a vertex (no sliver segments)

struct Vertex {
  double x, y;
};
using Polyline = std::vector<Vertex>;

/// A stretch [x0, x1) of ground with one material.
struct Patch {
  double x0, x1;
  Material m;
};

double tan_deg(double deg) { return std::tan(rad_from_deg(deg)); }

// rounds to a multiple of q so that "%.6f" (or "%.1f") prints it exactly and reading it back
// gives the same double
double quantize(double v, double q) { return static_cast<double>(std::llround(v / q)) * q; }
double quantize6(double v) { return static_cast<double>(std::llround(v * 1e6)) / 1e6; }
double quantize1(double v) { return static_cast<double>(std::llround(v * 10.0)) / 10.0; }

Material quantize(Material m) {
  m.mu_s = quantize6(m.mu_s);
  m.mu_k = std::min(quantize6(m.mu_k), m.mu_s);
  m.restitution = quantize6(m.restitution);
  m.stiffness = quantize1(m.stiffness);
  m.damping = quantize1(m.damping);
  return m;
}

/// Appends (x, y) unless it is beyond `end`, where the polyline ends level instead.
/// Returns false once the end is reached.
bool add_until(Polyline& pl, double x, double y, double end) {
  const Vertex& last = pl.back();
  if (x - last.x < 0.01) return true;  // degenerate piece (e.g. a zero gap): skip
  if (x >= end) {
    // the feature that would cross the end is dropped: level ground to the end
    pl.push_back({end, last.y});
    return false;
  }
  pl.push_back({x, y});
  return true;
}

// --- classes: each makes the polyline from (x0, 0) to (end, ...) ------------------------------

Polyline flat_profile(double x0, double end) { return {{x0, 0.0}, {end, 0.0}}; }

Polyline hills_profile(const HillParams& h, double x0, double end, SplitMix64& rng) {
  Polyline pl{{x0, 0.0}};
  double y = 0;
  // gap, up ramp, down ramp: every hill has a crest
  while (true) {
    double x = pl.back().x;
    if (!add_until(pl, x + rng.uniform(h.gap_min_m, h.gap_max_m), y, end)) break;
    x = pl.back().x;
    double up = rng.uniform(h.length_min_m, h.length_max_m);
    y += up * tan_deg(rng.uniform(h.grade_min_deg, h.grade_max_deg));
    if (!add_until(pl, x + up, y, end)) break;
    x = pl.back().x;
    double down = rng.uniform(h.length_min_m, h.length_max_m);
    y -= down * tan_deg(rng.uniform(h.grade_min_deg, h.grade_max_deg));
    if (!add_until(pl, x + down, y, end)) break;
  }
  return pl;
}

/// Fractional Brownian profile by random midpoint displacement: the variance of height differences
/// over a lag d is amplitude^2 * d^(2H) (d in metres), then slope-limited to max_grade.
Polyline fbm_profile(double amplitude, double hurst, double segment, double max_grade_deg, double x0,
                     double end, SplitMix64& rng) {
  double span = end - x0;
  int levels = static_cast<int>(std::ceil(std::log2(std::max(1.0, span / segment))));
  levels = std::clamp(levels, 1, 20);
  std::size_t n = std::size_t{1} << levels;
  double dx = span / static_cast<double>(n);
  std::vector<double> y(n + 1, 0.0);
  y[n] = amplitude * std::pow(span, hurst) * rng.normal();
  // midpoint displacement, coarse to fine
  double shrink = std::sqrt(std::max(0.0, 1.0 - std::pow(2.0, 2.0 * hurst - 2.0)));
  for (std::size_t step = n; step > 1; step /= 2) {
    std::size_t half = step / 2;
    double sd = amplitude * std::pow(static_cast<double>(half) * dx, hurst) * shrink;
    for (std::size_t i = half; i < n; i += step) y[i] = 0.5 * (y[i - half] + y[i + half]) + sd * rng.normal();
  }
  // slope limiter: no segment steeper than max_grade
  double dmax = std::max(0.0, tan_deg(max_grade_deg) * (dx - 2e-6) - 2e-6);  // margin for the 1e-6 m rounding
  y[0] = 0.0;
  for (std::size_t i = 1; i <= n; ++i) y[i] = std::clamp(y[i], y[i - 1] - dmax, y[i - 1] + dmax);
  Polyline pl;
  pl.reserve(n + 1);
  for (std::size_t i = 0; i <= n; ++i) pl.push_back({i == n ? end : x0 + static_cast<double>(i) * dx, y[i]});
  return pl;
}

Polyline steps_profile(const StepParams& s, double x0, double end, SplitMix64& rng) {
  Polyline pl{{x0, 0.0}};
  double y = 0;
  // flat, then a riser up or down
  while (true) {
    double x = pl.back().x;
    if (!add_until(pl, x + rng.uniform(s.spacing_min_m, s.spacing_max_m), y, end)) break;
    x = pl.back().x;
    double h = rng.uniform(s.height_min_m, s.height_max_m);
    y += rng.chance(s.up_share) ? h : -h;
    if (!add_until(pl, x + s.riser_m, y, end)) break;
  }
  return pl;
}

// --- materials ----------------------------------------------------------------------------------

Material ground_material(const TerrainMaterialParams& m, SplitMix64& rng) {
  Material g;
  g.mu_s = m.mu_s;
  g.mu_k = m.mu_k;
  g.restitution = rng.uniform(m.restitution_min, m.restitution_max);
  double u = rng.uniform();
  g.stiffness = m.stiffness_min * std::pow(m.stiffness_max / m.stiffness_min, u);
  g.damping = m.damping;
  return g;
}

Material slippery_material(const SlipperyParams& s, const Material& base, SplitMix64& rng) {
  Material m = base;
  m.mu_s = rng.uniform(s.mu_s_min, s.mu_s_max);
  m.mu_k = m.mu_s * rng.uniform(s.mu_k_ratio_min, s.mu_k_ratio_max);
  return m;
}

/// Friction patches of the slippery class; coverage 1 makes the whole profile slippery.
std::vector<Patch> slippery_patches(const SlipperyParams& s, const Material& base, double runup, double end,
                                    SplitMix64& rng) {
  std::vector<Patch> patches;
  bool everywhere = s.coverage >= 1.0;
  patches.push_back({0.0, runup, everywhere ? slippery_material(s, base, rng) : base});
  double x = runup;
  while (x < end) {
    double x1 = std::min(end, x + rng.uniform(s.patch_length_min_m, s.patch_length_max_m));
    if (end - x1 < 0.1) x1 = end;  // no sliver at the end
    bool slippy = everywhere || rng.chance(s.coverage);
    patches.push_back({x, x1, slippy ? slippery_material(s, base, rng) : base});
    x = x1;
  }
  return patches;
}

// --- obstacles ----------------------------------------------------------------------------------

/// Boxes in equal slots after the run-up, each swept footprint inside its slot with spacing_min_m
/// of free ground between slots. Only x extents here; the ground decides their height.
std::vector<Obstacle> place_obstacles(const ObstacleParams& o, const Material& m, double runup, double end,
                                      SplitMix64& rng) {
  std::vector<Obstacle> out;
  int count = rng.uniform_int(o.count_min, o.count_max);
  double a0 = runup + o.spacing_min_m, a1 = end - o.spacing_min_m;
  if (count <= 0 || a1 <= a0) return out;
  double slot = (a1 - a0) / count;
  for (int i = 0; i < count; ++i) {
    double lo = a0 + i * slot + 0.5 * o.spacing_min_m, hi = a0 + (i + 1) * slot - 0.5 * o.spacing_min_m;
    Obstacle b;
    b.width = quantize6(quantize(rng.uniform(o.width_min_m, o.width_max_m), 2e-6));  // even micrometres
    b.height = quantize6(rng.uniform(o.height_min_m, o.height_max_m));
    bool moving = rng.chance(o.moving_share);
    double speed = rng.uniform(o.speed_min_m_s, o.speed_max_m_s);
    double dir = rng.chance(0.5) ? 1.0 : -1.0;
    double travel = rng.uniform(o.travel_min_m, o.travel_max_m);
    double centre_u = rng.uniform();
    if (hi - lo < b.width + 0.01) continue;  // slot too small for this box
    if (moving && speed > 0) {
      b.travel = quantize6(std::min(travel, 0.5 * (hi - lo - b.width) - 1e-3));
      if (b.travel > 0) b.vx = quantize6(dir * speed);
      else b.travel = 0;
    }
    double e = 0.5 * b.width + b.travel;
    b.x = quantize6(lo + e + centre_u * (hi - lo - 2 * e));
    b.material = m;
    out.push_back(b);
  }
  return out;
}

// --- assembling ----------------------------------------------------------------------------------

/// Inserts a vertex at each breakpoint x (interpolated), unless a vertex is already within
/// kMinVertexGap of it.
Polyline insert_breakpoints(const Polyline& pl, std::vector<double> xs) {
  std::sort(xs.begin(), xs.end());
  Polyline out;
  out.reserve(pl.size() + xs.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pl.size(); ++i) {
    if (i > 0) {
      const Vertex &a = pl[i - 1], &b = pl[i];
      for (; k < xs.size() && xs[k] < b.x; ++k) {
        if (xs[k] - a.x < kMinVertexGap || b.x - xs[k] < kMinVertexGap) continue;
        double u = (xs[k] - a.x) / (b.x - a.x);
        out.push_back({xs[k], a.y + u * (b.y - a.y)});
      }
    }
    out.push_back(pl[i]);
  }
  return out;
}

const Material& material_at(const std::vector<Patch>& patches, const Material& base, double x) {
  for (const Patch& p : patches)
    if (x >= p.x0 && x < p.x1) return p.m;
  return base;
}

const char* pick_class(const TerrainClassWeights& w, SplitMix64& rng) {
  const double weights[] = {w.flat, w.hills, w.rough, w.steps, w.slippery, w.obstacles};
  const char* names[] = {"flat", "hills", "rough", "steps", "slippery", "obstacles"};
  double total = 0;
  for (double v : weights) total += v;
  double u = rng.uniform() * total, cum = 0;
  int last = 0;
  for (int i = 0; i < 6; ++i) {
    if (weights[i] <= 0) continue;
    cum += weights[i];
    last = i;
    if (u < cum) return names[i];
  }
  return names[last];
}

void require(bool ok, const std::string& msg) {
  if (!ok) throw std::invalid_argument(msg);
}

void require_range(double lo, double hi, const char* lo_key, const char* hi_key) {
  if (!(lo <= hi)) {
    std::ostringstream s;
    s << "terrain." << lo_key << " (" << lo << ") must not exceed terrain." << hi_key << " (" << hi << ")";
    require(false, s.str());
  }
}

}  // namespace

std::uint64_t terrain_seed(std::uint64_t batch_seed, int index) {
  return mix64(batch_seed ^ mix64(static_cast<std::uint64_t>(static_cast<std::uint32_t>(index)) +
                                  0x632BE59BD9B4E019ull));
}

double default_start_x(const Terrain& t) {
  if (t.segments.empty()) return 0.0;
  // leading (nearly) level ground
  double flat_end = t.x_min();
  for (const Segment& s : t.segments) {
    if (std::fabs(s.y1 - s.y0) > 1e-3 * (s.x1 - s.x0)) break;
    flat_end = s.x1;
  }
  double run = flat_end - t.x_min();
  if (run <= 0) run = 0.1 * t.length();
  return quantize6(t.x_min() + std::min(3.0, 0.5 * run));
}

void validate_terrain_params(const TerrainParams& p) {
  const TerrainClassWeights& w = p.classes;
  require(w.flat + w.hills + w.rough + w.steps + w.slippery + w.obstacles > 0,
          "all class weights (terrain.classes.*) are 0: at least one class must have a positive weight");
  require(p.runup + 1.0 <= p.length, "terrain.runup must be at least 1 m shorter than terrain.length");
  require(p.material.mu_k <= p.material.mu_s, "terrain.material.mu_k must not exceed terrain.material.mu_s");
  require_range(p.material.restitution_min, p.material.restitution_max, "material.restitution_min",
                "material.restitution_max");
  require_range(p.material.stiffness_min, p.material.stiffness_max, "material.stiffness_min",
                "material.stiffness_max");
  require_range(p.hills.grade_min_deg, p.hills.grade_max_deg, "hills.grade_min_deg", "hills.grade_max_deg");
  require_range(p.hills.grade_max_deg, p.max_grade_deg, "hills.grade_max_deg", "max_grade_deg");
  require_range(p.hills.length_min_m, p.hills.length_max_m, "hills.length_min_m", "hills.length_max_m");
  require_range(p.hills.gap_min_m, p.hills.gap_max_m, "hills.gap_min_m", "hills.gap_max_m");
  require_range(p.steps.height_min_m, p.steps.height_max_m, "steps.height_min_m", "steps.height_max_m");
  require_range(p.steps.spacing_min_m, p.steps.spacing_max_m, "steps.spacing_min_m", "steps.spacing_max_m");
  require_range(p.slippery.patch_length_min_m, p.slippery.patch_length_max_m, "slippery.patch_length_min_m",
                "slippery.patch_length_max_m");
  require_range(p.slippery.mu_s_min, p.slippery.mu_s_max, "slippery.mu_s_min", "slippery.mu_s_max");
  require_range(p.slippery.mu_k_ratio_min, p.slippery.mu_k_ratio_max, "slippery.mu_k_ratio_min",
                "slippery.mu_k_ratio_max");
  require_range(p.obstacles.count_min, p.obstacles.count_max, "obstacles.count_min", "obstacles.count_max");
  require_range(p.obstacles.width_min_m, p.obstacles.width_max_m, "obstacles.width_min_m", "obstacles.width_max_m");
  require_range(p.obstacles.height_min_m, p.obstacles.height_max_m, "obstacles.height_min_m",
                "obstacles.height_max_m");
  require_range(p.obstacles.speed_min_m_s, p.obstacles.speed_max_m_s, "obstacles.speed_min_m_s",
                "obstacles.speed_max_m_s");
  require_range(p.obstacles.travel_min_m, p.obstacles.travel_max_m, "obstacles.travel_min_m",
                "obstacles.travel_max_m");
  require_range(p.difficulty.slippery_mu_s_drop, p.difficulty.slippery_mu_s, "difficulty.slippery_mu_s_drop",
                "difficulty.slippery_mu_s");  // friction stays >= 0 at difficulty 1
}

std::string terrain_class_of(const TerrainParams& p, std::uint64_t batch_seed, int index) {
  SplitMix64 rng(terrain_seed(batch_seed, index));
  return pick_class(p.classes, rng);
}

Terrain generate_terrain(const TerrainParams& params, std::uint64_t batch_seed, int index, double difficulty) {
  Terrain t;
  t.index = index;
  t.seed = terrain_seed(batch_seed, index);
  SplitMix64 rng(t.seed);
  t.terrain_class = pick_class(params.classes, rng);
  const std::string& cls = t.terrain_class;
  // a levelled terrain: its class's knobs at that difficulty
  const bool levelled = std::isfinite(difficulty);
  const TerrainParams p = levelled ? params_at_difficulty(params, cls, difficulty) : params;
  t.difficulty = levelled ? difficulty : NAN;
  const double end = p.length, x0 = p.runup;
  Material base = quantize(ground_material(p.material, rng));

  // ground geometry after the run-up
  Polyline ground;
  if (cls == "hills") ground = hills_profile(p.hills, x0, end, rng);
  else if (cls == "rough")
    ground = fbm_profile(p.rough.amplitude_m, p.rough.hurst, p.rough.segment_m, p.max_grade_deg, x0, end, rng);
  else if (cls == "steps") ground = steps_profile(p.steps, x0, end, rng);
  else if (cls == "obstacles")
    ground = fbm_profile(p.obstacles.ground_roughness_m, p.rough.hurst, p.rough.segment_m, p.max_grade_deg, x0,
                         end, rng);
  else ground = flat_profile(x0, end);
  ground.insert(ground.begin(), Vertex{0.0, 0.0});  // the run-up

  // material patches and obstacle footprints become vertices
  std::vector<Patch> patches;
  if (cls == "slippery") patches = slippery_patches(p.slippery, base, x0, end, rng);
  if (cls == "hills" && p.hills.slippery_coverage > 0) {
    // mixed friction on the hills: the slippery class's patches at the hills' own coverage
    SlipperyParams mixed = p.slippery;
    mixed.coverage = p.hills.slippery_coverage;
    patches = slippery_patches(mixed, base, x0, end, rng);
  }
  if (cls == "obstacles") t.obstacles = place_obstacles(p.obstacles, base, x0, end, rng);
  std::vector<double> breaks;
  for (const Patch& pa : patches) breaks.push_back(pa.x0);
  for (const Obstacle& o : t.obstacles) {
    breaks.push_back(o.x - 0.5 * o.width - o.travel);
    breaks.push_back(o.x + 0.5 * o.width + o.travel);
  }
  ground = insert_breakpoints(ground, breaks);

  // segments, quantized
  t.segments.reserve(ground.size());
  for (std::size_t i = 1; i < ground.size(); ++i) {
    Segment s;
    s.x0 = quantize6(ground[i - 1].x);
    s.y0 = quantize6(ground[i - 1].y);
    s.x1 = quantize6(ground[i].x);
    s.y1 = quantize6(ground[i].y);
    s.material = quantize(material_at(patches, base, 0.5 * (s.x0 + s.x1)));
    t.segments.push_back(s);
  }
  if (p.simplify_tolerance_m > 0) t.segments = simplify_profile(t, p.simplify_tolerance_m, {x0});
  t.start_x = default_start_x(t);
  return t;
}

}  // namespace hop
