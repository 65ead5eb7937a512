#include "core/realize/tube_levels.h"

#include <algorithm>
#include <cmath>

namespace bcs {

namespace {

struct Slicer {
  const SurfaceMesh& mesh;
  const std::vector<double>& s;
  const std::vector<double>& levels;
  double snap;
  LevelSlicing out;
  std::vector<std::vector<std::pair<int, int>>> points;  // per edge: (level index, vertex)

  // Indices of the levels strictly between lo and hi, as [first, last].
  std::pair<int, int> levels_between(double lo, double hi) const {
    const int first = static_cast<int>(std::upper_bound(levels.begin(), levels.end(), lo + snap) - levels.begin());
    const int last = static_cast<int>(std::lower_bound(levels.begin(), levels.end(), hi - snap) - levels.begin()) - 1;
    return {first, last};
  }
  double level(int j) const { return levels[j]; }

  void cut_edges() {
    points.assign(mesh.num_edges(), {});
    for (int e = 0; e < mesh.num_edges(); ++e) {
      const int h = mesh.edge_halfedge(e), u = mesh.tail(h), v = mesh.head(h);
      if (!std::isfinite(s[u]) || !std::isfinite(s[v])) continue;
      const auto [first, last] = levels_between(std::min(s[u], s[v]), std::max(s[u], s[v]));
      for (int j = first; j <= last; ++j) {
        const double t = (level(j) - s[u]) / (s[v] - s[u]);
        points[e].push_back({j, static_cast<int>(out.soup.positions.size())});
        out.soup.positions.push_back((1 - t) * mesh.position(u) + t * mesh.position(v));
        out.value.push_back(level(j));
        out.cuts.push_back({u, v, t});
      }
    }
  }

  // The level point at level j on the edge between corners x and y of face f.
  int point(int f, int x, int y, int j) const {
    const int h = (y == (x + 1) % 3) ? SurfaceMesh::halfedge(f, x) : SurfaceMesh::halfedge(f, y);
    for (const auto& [level, v] : points[mesh.edge(h)])
      if (level == j) return v;
    return -1;
  }

  void emit(int f, bool& first, std::array<int, 3> t, const Vec3& normal) {
    const auto& P = out.soup.positions;
    if ((P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).dot(normal) < 0) std::swap(t[1], t[2]);
    if (first) {
      out.soup.triangles[f] = t;
      first = false;
    } else {
      out.soup.triangles.push_back(t);
      out.parent_face.push_back(f);
    }
  }

  // A convex polygon (in order) into triangles: a quad by its shorter diagonal, more from `hub`
  // (the middle corner; the first vertex when the polygon does not hold it).
  void triangulate(int f, bool& first, std::vector<int> poly, int hub, const Vec3& normal) {
    poly.erase(std::unique(poly.begin(), poly.end()), poly.end());
    while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
    const auto& P = out.soup.positions;
    if (poly.size() == 3) {
      emit(f, first, {poly[0], poly[1], poly[2]}, normal);
    } else if (poly.size() == 4) {
      const bool d02 = (P[poly[0]] - P[poly[2]]).squaredNorm() <= (P[poly[1]] - P[poly[3]]).squaredNorm();
      const int o = d02 ? 0 : 1;
      emit(f, first, {poly[o], poly[o + 1], poly[(o + 2) % 4]}, normal);
      emit(f, first, {poly[o], poly[(o + 2) % 4], poly[(o + 3) % 4]}, normal);
    } else if (poly.size() >= 5) {
      const size_t n = poly.size(), k = (std::find(poly.begin(), poly.end(), hub) - poly.begin()) % n;
      for (size_t i = 1; i + 1 < n; ++i) emit(f, first, {poly[k], poly[(k + i) % n], poly[(k + i + 1) % n]}, normal);
    }
  }

  void cut_face(int f) {
    const auto& t = mesh.triangle(f);
    std::array<int, 3> c = {0, 1, 2};  // corners by increasing s
    std::sort(c.begin(), c.end(), [&](int x, int y) { return s[t[x]] < s[t[y]]; });
    const double sa = s[t[c[0]]], sb = s[t[c[1]]], sc = s[t[c[2]]];
    const auto [first_level, last_level] = levels_between(sa, sc);
    if (first_level > last_level) return;
    const Vec3 normal = (mesh.position(t[1]) - mesh.position(t[0])).cross(mesh.position(t[2]) - mesh.position(t[0]));
    // Chains from the lowest corner to the highest: along edge a-c, and along a-b-c (with b).
    std::vector<int> left = {t[c[0]]};
    std::vector<std::pair<int, double>> right = {{t[c[0]], sa}};
    for (int j = first_level; j <= last_level; ++j) left.push_back(point(f, c[0], c[2], j));
    left.push_back(t[c[2]]);
    const auto [ab_first, ab_last] = levels_between(sa, sb);
    for (int j = ab_first; j <= ab_last; ++j) right.push_back({point(f, c[0], c[1], j), level(j)});
    right.push_back({t[c[1]], sb});
    const auto [bc_first, bc_last] = levels_between(sb, sc);
    for (int j = bc_first; j <= bc_last; ++j) right.push_back({point(f, c[1], c[2], j), level(j)});
    right.push_back({t[c[2]], sc});
    bool first = true;
    for (size_t i = 0; i + 1 < left.size(); ++i) {
      const double lo = i == 0 ? sa : level(first_level + static_cast<int>(i) - 1);
      const double hi = i + 2 == left.size() ? sc : level(first_level + static_cast<int>(i));
      std::vector<int> poly = {left[i], left[i + 1]};
      for (auto r = right.rbegin(); r != right.rend(); ++r)
        if (r->second >= lo - snap && r->second <= hi + snap) poly.push_back(r->first);
      triangulate(f, first, poly, t[c[1]], normal);
    }
  }
};

}  // namespace

LevelSlicing slice_at_levels(const SurfaceMesh& mesh, const std::vector<double>& value, const std::vector<double>& levels,
                             double snap) {
  Slicer sl{mesh, value, levels, snap, {}, {}};
  sl.out.soup.positions = mesh.positions();
  sl.out.value = value;
  sl.cut_edges();
  sl.out.soup.triangles = mesh.triangles();
  sl.out.parent_face.resize(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    sl.out.parent_face[f] = f;
    const auto& t = mesh.triangle(f);
    if (std::isfinite(value[t[0]]) && std::isfinite(value[t[1]]) && std::isfinite(value[t[2]])) sl.cut_face(f);
  }
  sl.out.vertices_added = static_cast<int>(sl.out.soup.positions.size()) - mesh.num_vertices();
  sl.out.faces_added = static_cast<int>(sl.out.soup.triangles.size()) - mesh.num_faces();
  return std::move(sl.out);
}

std::vector<double> ring_levels(int rings) {
  std::vector<double> out;
  for (int j = 1; j < rings; ++j) out.push_back(static_cast<double>(j) / rings);
  return out;
}

}  // namespace bcs
