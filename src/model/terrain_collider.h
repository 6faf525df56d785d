// terrain_collider.h: the terrain polyline as a custom ODE geom class.
//
// Sphere and box colliders against the polyline report the exact segment index of every contact in
// dContactGeom::side1 and side2. No trimesh, no heightfield, no shared mutable state: the class is
// registered once per process and each geom points at its own (const) Terrain.
#pragma once

#include <ode/ode.h>

#include "terrain/terrain.h"

namespace hop {

/// Registers the geom class (call once per process, before any parallel region).
void register_terrain_geom_class();
/// The registered class number (-1 before register_terrain_geom_class).
int terrain_geom_class();
/// A terrain geom (in no space) for `terrain`, which must outlive it. Destroy with dGeomDestroy.
dGeomID create_terrain_geom(const Terrain* terrain);

/// Sphere (centre cx, cy, radius r) against the polyline. Writes up to `max` contacts into out
/// (stride `skip` bytes), normals pointing from the ground into the sphere; returns the count.
/// `hint`, when given, is where the search for the segments under the part starts
/// (segment_index_near; the terrain geom keeps one): the same contacts, fewer comparisons.
int collide_sphere_polyline(const Terrain& t, double cx, double cy, double r, int max, dContactGeom* out,
                            int skip, int* hint = nullptr);
/// In-plane box (centre, rotation angle, half extents hx, hy) against the polyline, same output.
int collide_box_polyline(const Terrain& t, double cx, double cy, double angle, double hx, double hy, int max,
                         dContactGeom* out, int skip, int* hint = nullptr);

}  // namespace hop
