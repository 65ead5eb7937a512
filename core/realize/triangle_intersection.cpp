#include "core/realize/triangle_intersection.h"

#include <algorithm>
#include <cmath>

#include "core/realize/exact_predicates.h"

namespace bcs {

namespace {

// 2D tests in the coordinate plane that drops axis k (coordinates k + 1 and k + 2, cyclic).
struct Plane2 {
  int i, j;
  explicit Plane2(int k) : i((k + 1) % 3), j((k + 2) % 3) {}
  int orient(const Vec3& a, const Vec3& b, const Vec3& c) const { return orient2d(a[i], a[j], b[i], b[j], c[i], c[j]); }
  // r on the closed segment pq, given that the three are collinear (in this plane).
  bool within(const Vec3& p, const Vec3& q, const Vec3& r) const {
    return std::min(p[i], q[i]) <= r[i] && r[i] <= std::max(p[i], q[i]) && std::min(p[j], q[j]) <= r[j] &&
           r[j] <= std::max(p[j], q[j]);
  }
  bool segments_meet(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) const {
    const int o1 = orient(p, q, r), o2 = orient(p, q, s), o3 = orient(r, s, p), o4 = orient(r, s, q);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && within(p, q, r)) || (o2 == 0 && within(p, q, s)) || (o3 == 0 && within(r, s, p)) ||
           (o4 == 0 && within(r, s, q));
  }
  // Closed triangle, non-degenerate in this plane.
  bool inside(const Vec3& p, const TriangleCorners& t) const {
    const int a = orient(*t[0], *t[1], p), b = orient(*t[1], *t[2], p), c = orient(*t[2], *t[0], p);
    return !((a < 0 || b < 0 || c < 0) && (a > 0 || b > 0 || c > 0));
  }
  bool segment_meets_triangle(const Vec3& p, const Vec3& q, const TriangleCorners& t) const {
    return inside(p, t) || inside(q, t) || segments_meet(p, q, *t[0], *t[1]) || segments_meet(p, q, *t[1], *t[2]) ||
           segments_meet(p, q, *t[2], *t[0]);
  }
};

bool no_opposite_signs(int a, int b, int c) { return !((a < 0 || b < 0 || c < 0) && (a > 0 || b > 0 || c > 0)); }
bool strictly_one_side(const int s[3]) { return (s[0] > 0 && s[1] > 0 && s[2] > 0) || (s[0] < 0 && s[1] < 0 && s[2] < 0); }

// Closed segment pq against the non-degenerate triangle t; sp, sq: the sides of p and q
// (orient3d with t's corners).
bool segment_meets_triangle(const Vec3& p, const Vec3& q, int sp, int sq, const TriangleCorners& t, int t_axis) {
  if (sp * sq > 0) return false;
  if (sp == 0 && sq == 0) return Plane2(t_axis).segment_meets_triangle(p, q, t);
  // The line crosses t's plane at one point of the segment; it is in the closed triangle
  // iff the line passes on no two opposite sides of t's edges.
  return no_opposite_signs(orient3d(p, q, *t[0], *t[1]), orient3d(p, q, *t[1], *t[2]), orient3d(p, q, *t[2], *t[0]));
}

// Closed segments in space (for two degenerate triangles).
bool segments_meet(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
  if (orient3d(p, q, r, s) != 0) return false;
  for (const TriangleCorners& t : {TriangleCorners{&p, &q, &r}, {&p, &q, &s}, {&r, &s, &p}, {&r, &s, &q}}) {
    const int k = projection_axis(t);
    if (k >= 0) return Plane2(k).segments_meet(p, q, r, s);
  }
  // All four on one line: drop the axis along which the line moves least.
  const Vec3* pts[4] = {&p, &q, &r, &s};
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      if (*pts[a] != *pts[b]) {
        const Vec3 d = (*pts[b] - *pts[a]).cwiseAbs();
        const int k = static_cast<int>(std::min_element(d.data(), d.data() + 3) - d.data());
        return Plane2(k).segments_meet(p, q, r, s);
      }
  return true;  // four copies of one point
}

bool degenerate_meets(const TriangleCorners& s, const TriangleCorners& t, int t_axis) {
  for (int i = 0; i < 3; ++i) {
    const Vec3 &p = *s[i], &q = *s[(i + 1) % 3];
    if (t_axis >= 0) {
      if (segment_meets_triangle(p, q, orient3d(*t[0], *t[1], *t[2], p), orient3d(*t[0], *t[1], *t[2], q), t, t_axis))
        return true;
    } else {
      for (int j = 0; j < 3; ++j)
        if (segments_meet(p, q, *t[j], *t[(j + 1) % 3])) return true;
    }
  }
  return false;
}

}  // namespace

int projection_axis(const TriangleCorners& t) {
  const Vec3 n = (*t[1] - *t[0]).cross(*t[2] - *t[0]).cwiseAbs();
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int a, int b) { return n[a] > n[b]; });
  for (int k : order)
    if (Plane2(k).orient(*t[0], *t[1], *t[2]) != 0) return k;
  return -1;
}

bool triangles_intersect(const TriangleCorners& s, int s_axis, const TriangleCorners& t, int t_axis) {
  if (s_axis < 0) return degenerate_meets(s, t, t_axis);
  if (t_axis < 0) return degenerate_meets(t, s, s_axis);
  int side_t[3], side_s[3];  // t's corners against s's plane, and s's against t's
  for (int i = 0; i < 3; ++i) side_t[i] = orient3d(*s[0], *s[1], *s[2], *t[i]);
  if (strictly_one_side(side_t)) return false;
  if (side_t[0] == 0 && side_t[1] == 0 && side_t[2] == 0) {
    const Plane2 plane(s_axis);  // coplanar: s's projection is faithful on the common plane
    for (int i = 0; i < 3; ++i)
      if (plane.segment_meets_triangle(*t[i], *t[(i + 1) % 3], s)) return true;
    return plane.inside(*s[0], t);  // s inside t
  }
  for (int i = 0; i < 3; ++i) side_s[i] = orient3d(*t[0], *t[1], *t[2], *s[i]);
  if (strictly_one_side(side_s)) return false;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (segment_meets_triangle(*s[i], *s[j], side_s[i], side_s[j], t, t_axis)) return true;
    if (segment_meets_triangle(*t[i], *t[j], side_t[i], side_t[j], s, s_axis)) return true;
  }
  return false;
}

bool triangles_intersect(const TriangleCorners& s, const TriangleCorners& t) {
  return triangles_intersect(s, projection_axis(s), t, projection_axis(t));
}

}  // namespace bcs
