#pragma once
// Small hand-built soups for the mesh tests (each with known topology).
#include <cmath>
#include <numbers>

#include "core/mesh/triangle_soup.h"

namespace bcs::test {

// Regular-ish tetrahedron, outward oriented; `offset` shifts it (concatenate renumbers its ids).
inline TriangleSoup tetrahedron(Vec3 offset = Vec3::Zero()) {
  TriangleSoup s;
  s.name = "tet";
  s.positions = {Vec3(1, 1, 1) + offset, Vec3(1, -1, -1) + offset, Vec3(-1, 1, -1) + offset,
                 Vec3(-1, -1, 1) + offset};
  s.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  return s;
}

// Appends b to a, renumbering b's vertices after a's.
inline TriangleSoup concatenate(TriangleSoup a, const TriangleSoup& b) {
  const int n = static_cast<int>(a.positions.size());
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
  return a;
}

// A Moebius band of n quads (2n triangles): non-orientable, one boundary loop of 2n edges.
inline TriangleSoup moebius_band(int n = 12) {
  TriangleSoup s;
  s.name = "moebius";
  for (int i = 0; i < n; ++i) {
    const double u = 2 * std::numbers::pi * i / n;
    const Vec3 c(std::cos(u), std::sin(u), 0), radial = c;
    const Vec3 w = 0.3 * (std::cos(u / 2) * radial + std::sin(u / 2) * Vec3(0, 0, 1));
    s.positions.push_back(c + w);  // top_i = 2i
    s.positions.push_back(c - w);  // bottom_i = 2i + 1
  }
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1;
    int c = 2 * (i + 1), d = 2 * (i + 1) + 1;
    if (i == n - 1) {  // the half twist: top meets bottom
      c = 1;
      d = 0;
    }
    s.triangles.push_back({a, b, d});
    s.triangles.push_back({a, d, c});
  }
  return s;
}

}  // namespace bcs::test
