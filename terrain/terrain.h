// terrain.h: the terrain profile and what the rest of hopbench asks of it.
//
// A profile is an x-monotone polyline of segments, each with its own material, plus box obstacles
// resting on it. This header is plain C++ (no CGAL): the simulator, the evaluator and the CLI use it.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace hop {

/// Contact material of one terrain segment or obstacle.
struct Material {
  double mu_s = 0.9;          ///< static friction coefficient, [0, 5]
  double mu_k = 0.7;          ///< sliding friction coefficient, [0, mu_s]
  double restitution = 0.0;   ///< coefficient of restitution, [0, 1]
  double stiffness = 2.0e5;   ///< contact stiffness, N/m, [1e3, 1e9] (terrain/params.h kMaterial*)
  double damping = 2.0e3;     ///< contact damping, N·s/m, [0, 1e7]
};

/// One straight piece of ground from (x0, y0) to (x1, y1), x1 > x0, metres.
struct Segment {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  Material material;
};

/// A box obstacle on the ground. A moving obstacle slides horizontally back and forth at speed
/// |vx| between x - travel and x + travel (starting at x, moving towards +vx), kept on the ground.
struct Obstacle {
  double x = 0;        ///< centre x of the box at t = 0, m
  double width = 0.3;  ///< m
  double height = 0.1; ///< m
  double vx = 0;       ///< m/s; 0 = stationary
  double travel = 0;   ///< half range of motion, m
  Material material;
};

/// Where an obstacle is at time t: its centre x and the y of its bottom face.
struct ObstaclePose {
  double x = 0;
  double y_bottom = 0;
};

/// A whole terrain: the profile, its obstacles, and where it came from.
struct Terrain {
  int index = 0;                    ///< terrain number in the batch (T0000 = 0)
  std::string terrain_class;        ///< flat, hills, rough, steps, slippery, obstacles, or "file"
  std::uint64_t seed = 0;           ///< the per-terrain seed it was generated from
  std::vector<Segment> segments;    ///< sorted by x, contiguous (segments[i].x1 == segments[i+1].x0)
  std::vector<Obstacle> obstacles;  ///< sorted by x
  double start_x = 0;               ///< where the hopper starts (on the run-up), m
  double difficulty = NAN;          ///< level in [0, 1] (terrain/difficulty.h); NaN = not levelled

  double x_min() const { return segments.empty() ? 0.0 : segments.front().x0; }
  double x_max() const { return segments.empty() ? 0.0 : segments.back().x1; }
  double length() const { return x_max() - x_min(); }
};

// --- queries on the bare profile (no obstacles); O(log n) by binary search on x -----------------

/// Index of the segment under x (clamped to the first/last segment outside the profile).
int segment_index_at(const Terrain& t, double x);
/// The same index, found by a walk forward from segment `from`, which must not lie beyond it (the
/// segment of a point left of x): cheaper than the search over the few segments under a part.
int segment_index_after(const Terrain& t, int from, double x);
/// Ground height of the bare profile at x, m.
double ground_height_at(const Terrain& t, double x);
/// The same, with x's segment found from *hint (segment_index_near).
double ground_height_near(const Terrain& t, double x, int* hint);
/// Slope angle of the bare profile at x, radians (positive = uphill towards +x).
double ground_slope_at(const Terrain& t, double x);
/// The same index, found by a walk from `hint` (an earlier answer for a point near x; any index, or
/// -1): a part moves a few millimetres a step, so the walk is a step or two where the search is
/// log2 of the segments. *hint becomes the answer; without a hint (nullptr) it is the search.
int segment_index_near(const Terrain& t, double x, int* hint);
/// Highest point of the bare profile over [xa, xb] (xa <= xb), m: the ends and the vertices between.
double ground_max_height(const Terrain& t, double xa, double xb);
/// The same, with xa's segment found from *hint (segment_index_near): for a part queried every step.
double ground_max_height(const Terrain& t, double xa, double xb, int* hint);
/// Pose of obstacle o at time t (moving obstacles move along the ground).
ObstaclePose obstacle_pose_at(const Terrain& terrain, const Obstacle& o, double t);

}  // namespace hop
