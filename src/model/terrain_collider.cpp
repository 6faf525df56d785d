// terrain_collider.cpp: sphere/box vs polyline, exact segment indices, as an ODE geom class.
#include "model/terrain_collider.h"

#include <algorithm>
#include <cmath>

namespace hop {

namespace {

int g_class = -1;  // written once in register_terrain_geom_class, read-only afterwards

struct TerrainGeomData {
  const Terrain* terrain;
  int hint;  ///< the segment under the last part collided (a world collides in one thread)
};

dContactGeom* at(dContactGeom* c, int i, int skip) {
  return reinterpret_cast<dContactGeom*>(reinterpret_cast<char*>(c) + static_cast<std::ptrdiff_t>(i) * skip);
}

void put(dContactGeom* c, double px, double py, double nx, double ny, double depth, int seg) {
  c->pos[0] = px; c->pos[1] = py; c->pos[2] = 0; c->pos[3] = 0;
  c->normal[0] = nx; c->normal[1] = ny; c->normal[2] = 0; c->normal[3] = 0;
  c->depth = depth;
  c->g1 = nullptr; c->g2 = nullptr;
  c->side1 = seg; c->side2 = seg;
}

// unit upward normal of segment s
void seg_normal(const Segment& s, double* nx, double* ny) {
  double dx = s.x1 - s.x0, dy = s.y1 - s.y0, l = std::sqrt(dx * dx + dy * dy);
  *nx = -dy / l; *ny = dx / l;
}

// ODE callbacks: the terrain geom is o1, the other geom o2; normals point from o2 into o1
int collide_with(dGeomID o1, dGeomID o2, int flags, dContactGeom* contact, int skip) {
  TerrainGeomData& data = *static_cast<TerrainGeomData*>(dGeomGetClassData(o1));
  const Terrain& t = *data.terrain;
  int max = flags & 0xffff;
  int cls = dGeomGetClass(o2);
  const dReal* p = dGeomGetPosition(o2);
  int n = 0;
  if (cls == dSphereClass) {
    n = collide_sphere_polyline(t, p[0], p[1], dGeomSphereGetRadius(o2), max, contact, skip, &data.hint);
  } else if (cls == dBoxClass) {
    const dReal* R = dGeomGetRotation(o2);
    dVector3 len;
    dGeomBoxGetLengths(o2, len);
    double angle = std::atan2(R[4], R[0]);  // rotation of the box x axis in the plane
    n = collide_box_polyline(t, p[0], p[1], angle, 0.5 * len[0], 0.5 * len[1], max, contact, skip, &data.hint);
  }
  for (int i = 0; i < n; ++i) {
    dContactGeom* c = at(contact, i, skip);
    c->normal[0] = -c->normal[0];
    c->normal[1] = -c->normal[1];
    c->g1 = o1;
    c->g2 = o2;
  }
  return n;
}

dColliderFn* get_collider(int num) {
  return (num == dSphereClass || num == dBoxClass) ? &collide_with : nullptr;
}

void terrain_aabb(dGeomID g, dReal aabb[6]) {
  const Terrain& t = *static_cast<TerrainGeomData*>(dGeomGetClassData(g))->terrain;
  double ylo = 0, yhi = 0;
  for (std::size_t i = 0; i < t.segments.size(); ++i) {
    const Segment& s = t.segments[i];
    if (i == 0) ylo = yhi = s.y0;
    ylo = std::min({ylo, s.y0, s.y1});
    yhi = std::max({yhi, s.y0, s.y1});
  }
  aabb[0] = -dInfinity; aabb[1] = dInfinity;  // extended beyond both ends
  aabb[2] = -dInfinity; aabb[3] = yhi;
  aabb[4] = -dInfinity; aabb[5] = dInfinity;
}

}  // namespace

void register_terrain_geom_class() {
  if (g_class >= 0) return;
  dGeomClass c;
  c.bytes = sizeof(TerrainGeomData);
  c.collider = &get_collider;
  c.aabb = &terrain_aabb;
  c.aabb_test = nullptr;
  c.dtor = nullptr;
  g_class = dCreateGeomClass(&c);
}

int terrain_geom_class() { return g_class; }

dGeomID create_terrain_geom(const Terrain* terrain) {
  dGeomID g = dCreateGeom(g_class);
  *static_cast<TerrainGeomData*>(dGeomGetClassData(g)) = {terrain, 0};
  return g;
}

int collide_sphere_polyline(const Terrain& t, double cx, double cy, double r, int max, dContactGeom* out,
                            int skip, int* hint) {
  if (t.segments.empty() || max <= 0) return 0;
  const int i0 = segment_index_near(t, cx - r, hint), i1 = segment_index_after(t, i0, cx + r);
  // the centre inside the ground (below the profile under it): a deep penetration, the distances
  // count negative. (Until Dec 2026 the side was taken from each segment's own line, which a centre
  // beside a step's top edge and above its tread is below: a phantom contact 15 cm deep.) The
  // centre's segment is found from i0's, which lies left of it
  int centre = i0;
  const bool inside = cx >= t.x_min() && cx <= t.x_max() && cy < ground_height_near(t, cx, &centre);
  int n = 0;
  // best clamped (vertex or end) contact, used only when no segment interior touches
  double best_d = r, bx = 0, by = 0, bnx = 0, bny = 1;
  int bseg = -1;
  int last = static_cast<int>(t.segments.size()) - 1;
  for (int i = i0; i <= i1; ++i) {
    const Segment& s = t.segments[static_cast<std::size_t>(i)];
    double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
    double u = ((cx - s.x0) * dx + (cy - s.y0) * dy) / (dx * dx + dy * dy);
    // the first and last segments extend beyond the profile
    bool clamped = false;
    if (u < 0 && i > 0) { u = 0; clamped = true; }
    if (u > 1 && i < last) { u = 1; clamped = true; }
    double qx = s.x0 + u * dx, qy = s.y0 + u * dy;
    double ex = cx - qx, ey = cy - qy, d = std::sqrt(ex * ex + ey * ey);
    double nx, ny;
    seg_normal(s, &nx, &ny);
    if (inside || (ex * nx + ey * ny < 0 && !clamped)) d = -d;
    if (d >= r) continue;
    if (!clamped) {
      if (n < max) put(at(out, n++, skip), qx, qy, nx, ny, r - d, i);
    } else if (d < best_d) {
      best_d = d;
      bx = qx; by = qy;
      if (d > 1e-12) { bnx = ex / d; bny = ey / d; } else { bnx = nx; bny = ny; }
      bseg = i;
    }
  }
  if (n == 0 && bseg >= 0) put(at(out, n++, skip), bx, by, bnx, bny, r - best_d, bseg);
  return n;
}

int collide_box_polyline(const Terrain& t, double cx, double cy, double angle, double hx, double hy, int max,
                         dContactGeom* out, int skip, int* hint) {
  if (t.segments.empty() || max <= 0) return 0;
  double c = std::cos(angle), s = std::sin(angle);
  double px[4], py[4];
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  double xmin = cx, xmax = cx;
  for (int k = 0; k < 4; ++k) {
    px[k] = cx + c * sx[k] * hx - s * sy[k] * hy;
    py[k] = cy + s * sx[k] * hx + c * sy[k] * hy;
    xmin = std::min(xmin, px[k]);
    xmax = std::max(xmax, px[k]);
  }
  int n = 0;
  // the segments under the box: one search, then walks (every corner lies right of xmin)
  const int i0 = segment_index_near(t, xmin, hint), i1 = segment_index_after(t, i0, xmax);
  // box corners below the segment under them
  for (int k = 0; k < 4 && n < max; ++k) {
    int i = segment_index_after(t, i0, px[k]);
    const Segment& g = t.segments[static_cast<std::size_t>(i)];
    double nx, ny;
    seg_normal(g, &nx, &ny);
    double d = (px[k] - g.x0) * nx + (py[k] - g.y0) * ny;
    if (d < 0) put(at(out, n++, skip), px[k], py[k], nx, ny, -d, i);
  }
  // profile vertices (crests) inside the box
  for (int i = i0 + 1; i <= i1 && n < max; ++i) {
    const Segment& a = t.segments[static_cast<std::size_t>(i - 1)];
    const Segment& b = t.segments[static_cast<std::size_t>(i)];
    double vx = b.x0, vy = b.y0;
    double lx = c * (vx - cx) + s * (vy - cy), ly = -s * (vx - cx) + c * (vy - cy);
    if (std::fabs(lx) >= hx || std::fabs(ly) >= hy) continue;
    double ax, ay;
    seg_normal(a, &ax, &ay);
    if (ax * (b.x1 - b.x0) + ay * (b.y1 - b.y0) > 0) continue;  // concave vertex: corners handle it
    // the crest is inside the box: push the box out through its nearest face. (The box's support
    // along the two segments' mean normal, used until Dec 2026, took the far corner of a long box
    // resting across a step edge for a penetration: 33 mm in one step, a 15-body-weight spike.)
    double dx = hx - std::fabs(lx), dy = hy - std::fabs(ly);
    double nx, ny, depth;
    if (dy <= dx) {
      double side = ly < 0 ? 1.0 : -1.0;  // near the bottom face: the box moves along its +y
      nx = -s * side;
      ny = c * side;
      depth = dy;
    } else {
      double side = lx < 0 ? 1.0 : -1.0;  // near the rear face: the box moves along its +x
      nx = c * side;
      ny = s * side;
      depth = dx;
    }
    put(at(out, n++, skip), vx, vy, nx, ny, depth, i);
  }
  return n;
}

}  // namespace hop
