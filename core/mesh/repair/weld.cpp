#include "core/mesh/repair/weld.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace bcs {

namespace {

// Grid cell coordinate, clamped so a far-away point cannot overflow the integer conversion
// (clamped cells only cost extra distance tests, never a wrong merge).
std::int64_t cell_of(double x, double h) {
  const double c = std::floor(x / h);
  return static_cast<std::int64_t>(std::clamp(c, -4e18, 4e18));
}

std::uint64_t cell_key(std::int64_t x, std::int64_t y, std::int64_t z) {
  // Distinct cells may share a key; they are told apart by the distance test.
  std::uint64_t k = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull;
  k ^= static_cast<std::uint64_t>(y) * 0xC2B2AE3D27D4EB4Full + (k << 6) + (k >> 2);
  k ^= static_cast<std::uint64_t>(z) * 0x165667B19E3779F9ull + (k << 6) + (k >> 2);
  return k;
}

}  // namespace

WeldResult weld_vertices(const TriangleSoup& soup, double relative_tolerance) {
  const auto& p = soup.positions;
  const int n = static_cast<int>(p.size());
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const Vec3& x : p)
    if (x.allFinite()) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  const double diagonal = (hi - lo).allFinite() ? (hi - lo).norm() : 0.0;
  const double tol = std::max(relative_tolerance, 0.0) * diagonal;
  const double h = tol > 0 ? tol : 1.0;  // tol 0: exact duplicates only
  const double tol2 = tol * tol;

  WeldResult r;
  r.mesh.name = soup.name;
  r.old_to_new.assign(n, -1);
  std::unordered_map<std::uint64_t, int> head;  // cell key -> last kept vertex in it
  std::vector<int> chain;                         // kept vertex -> previous kept in its cell
  std::vector<int> kept;                          // new id -> old id
  head.reserve(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    const Vec3& x = p[v];
    if (!x.allFinite()) {
      r.old_to_new[v] = static_cast<int>(kept.size());
      kept.push_back(v);
      chain.push_back(-1);
      continue;
    }
    const std::int64_t cx = cell_of(x.x(), h), cy = cell_of(x.y(), h), cz = cell_of(x.z(), h);
    int best = -1;  // smallest new id within tolerance
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = head.find(cell_key(cx + dx, cy + dy, cz + dz));
          if (it == head.end()) continue;
          for (int k = it->second; k >= 0; k = chain[k])
            if ((p[kept[k]] - x).squaredNorm() <= tol2 && (best < 0 || k < best)) best = k;
        }
    if (best >= 0) {
      r.old_to_new[v] = best;
      continue;
    }
    const int id = static_cast<int>(kept.size());
    r.old_to_new[v] = id;
    kept.push_back(v);
    auto [it, inserted] = head.try_emplace(cell_key(cx, cy, cz), id);
    chain.push_back(inserted ? -1 : it->second);
    it->second = id;
  }
  r.mesh.positions.reserve(kept.size());
  for (int old : kept) r.mesh.positions.push_back(p[old]);
  r.mesh.triangles.reserve(soup.triangles.size());
  for (const auto& t : soup.triangles) {
    std::array<int, 3> u{};
    for (int c = 0; c < 3; ++c)
      u[c] = t[c] >= 0 && t[c] < n ? r.old_to_new[t[c]] : -1;  // out of range stays out of range
    r.mesh.triangles.push_back(u);
  }
  return r;
}

}  // namespace bcs
