#include "core/animate/ramification_loop.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/common/error.h"
#include "core/mesh/geometry.h"

namespace bcs {

namespace {

// Barycentric coordinates of z in the chart triangle (a, b, c); the chart is one-to-one, so
// its triangles have positive area.
Vec3 chart_barycentric(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& z) {
  const auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double area = cross(b - a, c - a);
  return Vec3(cross(b - z, c - z), cross(c - z, a - z), cross(a - z, b - z)) / area;
}

Vec3 at_bary(const std::array<int, 3>& t, const Vec3& w, const std::vector<Vec3>& x) {
  return w[0] * x[t[0]] + w[1] * x[t[1]] + w[2] * x[t[2]];
}

}  // namespace

RamificationLoop ramification_loop(const BranchedCover& cover, const SurfaceMesh& base, const RamificationInflation& inflation,
                                   double radius, int samples) {
  if (!(radius > 0 && radius < 1)) throw CoverError("the loop's radius in the chart must lie between 0 and 1");
  if (samples < 8) throw CoverError("a loop needs at least 8 samples");
  if (!inflation.ready()) throw InternalError("ramification_loop: the inflation is not ready");
  const RegionPatch& region = inflation.region();
  const std::vector<Eigen::Vector2d>& uv = inflation.chart().uv();
  RamificationLoop loop;
  loop.vertex = inflation.vertex();
  loop.base_vertex = cover.base_vertex[loop.vertex];
  loop.e = inflation.ramification_index();
  for (int i = 0; i < samples; ++i) {
    const double a = 2 * std::numbers::pi * i / samples;
    const Eigen::Vector2d z(radius * std::cos(a), radius * std::sin(a));
    // The chart face holding z: the one whose smallest barycentric coordinate is largest
    // (exactly one holds it inside; on a shared edge either will do).
    int best = -1;
    Vec3 best_w;
    for (int j = 0; j < region.mesh.num_faces(); ++j) {
      const auto& t = region.mesh.triangle(j);
      const Vec3 w = chart_barycentric(uv[t[0]], uv[t[1]], uv[t[2]], z);
      if (best < 0 || w.minCoeff() > best_w.minCoeff()) best = j, best_w = w;
    }
    if (best < 0 || best_w.minCoeff() < -1e-9) throw InternalError("ramification_loop: a point of the circle lies in no chart face");
    loop.face.push_back(region.face[best]);
    loop.bary.push_back(best_w.cwiseMax(0) / best_w.cwiseMax(0).sum());
  }
  // The winding of the shadow round the base vertex, in its tangent plane.
  const std::vector<Vec3> shadow = loop_shadow(loop, cover, base);
  const Vec3 centre = base.position(loop.base_vertex), n = vertex_normals(base)[loop.base_vertex];
  const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
  double size = 0;
  for (const Vec3& s : shadow) size = std::max(size, (s - centre).norm());
  std::vector<double> angle;
  for (const Vec3& s : shadow) {
    const Vec3 d = s - centre;
    if (std::hypot(d.dot(u), d.dot(v)) < 1e-9 * size) throw InternalError("ramification_loop: the shadow passes over the base vertex");
    angle.push_back(std::atan2(d.dot(v), d.dot(u)));
  }
  const auto step = [](double from, double to) { return std::remainder(to - from, 2 * std::numbers::pi); };
  double total = 0;
  for (int i = 0; i < samples; ++i) {
    if (i > 0) total += step(angle[i - 1], angle[i]);
    loop.turns_until.push_back(total / (2 * std::numbers::pi));
  }
  total += step(angle.back(), angle.front());
  loop.turns = total / (2 * std::numbers::pi);
  return loop;
}

std::vector<Vec3> loop_points(const RamificationLoop& loop, const SurfaceMesh& cover_mesh, const std::vector<Vec3>& positions) {
  std::vector<Vec3> out;
  out.reserve(loop.face.size());
  for (size_t i = 0; i < loop.face.size(); ++i) out.push_back(at_bary(cover_mesh.triangle(loop.face[i]), loop.bary[i], positions));
  return out;
}

std::vector<Vec3> loop_shadow(const RamificationLoop& loop, const BranchedCover& cover, const SurfaceMesh& base) {
  std::vector<Vec3> out;
  out.reserve(loop.face.size());
  for (size_t i = 0; i < loop.face.size(); ++i) {
    const auto& t = cover.mesh.triangle(loop.face[i]);
    out.push_back(at_bary({cover.base_vertex[t[0]], cover.base_vertex[t[1]], cover.base_vertex[t[2]]}, loop.bary[i], base.positions()));
  }
  return out;
}

double loop_turns_at(const RamificationLoop& loop, double at) {
  if (loop.face.empty()) return 0;
  const int n = static_cast<int>(loop.face.size());
  const double s = std::clamp(at, 0.0, 1.0) * n;
  const int i = std::min(static_cast<int>(s), n - 1);
  const double next = i + 1 < n ? loop.turns_until[i + 1] : loop.turns;
  return loop.turns_until[i] + (s - i) * (next - loop.turns_until[i]);
}

}  // namespace bcs
