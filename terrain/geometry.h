// geometry.h: exact terrain geometry (CGAL inside geometry.cpp / simplify.cpp; no CGAL type here).
#pragma once

#include <vector>

#include "terrain.h"

namespace hop {

/// One straight piece of the ground silhouette (upper envelope of the ground and obstacle tops).
struct SilhouettePiece {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int segment = -1;   ///< terrain segment, or -1 when the piece is an obstacle top
  int obstacle = -1;  ///< obstacle index, or -1 when the piece is ground
};

/// The true ground seen from above at time t: the profile and the tops of the obstacles (moving
/// obstacles at their pose at t), computed as an upper envelope (CGAL Envelope_2, exact kernel).
/// Queries are O(log n) on plain doubles; the object is immutable and safe to share between threads.
class GroundGeometry {
 public:
  explicit GroundGeometry(const Terrain& t, double time = 0.0);
  /// True ground height at x (obstacle tops included), m. At an obstacle's side, the higher side.
  double height_at(double x) const;
  /// Slope angle of the true ground at x, radians (positive = uphill towards +x; 0 on a box top).
  double slope_at(double x) const;
  /// Terrain segment under x, or -1 if x is on an obstacle top.
  int segment_at(double x) const;
  /// Obstacle whose top is at x, or -1.
  int obstacle_at(double x) const;
  /// The silhouette, sorted by x, contiguous in x.
  const std::vector<SilhouettePiece>& pieces() const { return pieces_; }

 private:
  int piece_index(double x) const;
  std::vector<SilhouettePiece> pieces_;
};

/// Exact validation with CGAL's exact kernel: at least one segment, every segment x0 < x1, segments
/// contiguous, the polygon under the profile simple, obstacles with positive size inside the profile,
/// not overlapping one another's swept footprint. Throws std::invalid_argument (one line).
void validate_profile_exact(const Terrain& t);

/// Simplifies the profile with a true vertical error bound `tolerance` (m): every removed vertex
/// lies within `tolerance` vertically of the simplified ground. Simplified together with the
/// obstacles in one constrained triangulation (CGAL Polyline_simplification_2, custom cost), so the
/// ground never cuts an obstacle; material boundaries and the ground under each obstacle's swept
/// footprint are kept exactly, and so is any vertex at an x of `keep_x` (e.g. the end of the run-up).
/// Returns the new segments (a subset of the old vertices).
std::vector<Segment> simplify_profile(const Terrain& t, double tolerance, const std::vector<double>& keep_x = {});

}  // namespace hop
