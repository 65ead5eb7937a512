#include "core/mesh/primitives.h"

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "core/common/error.h"

namespace bcs {

namespace {
void check_target(int target_faces) {
  if (target_faces < 8 || target_faces > 2'000'000)
    throw Error("primitive resolution " + std::to_string(target_faces) +
                " faces is out of range: choose between 8 and 2000000");
}
}  // namespace

TriangleSoup make_icosphere(int target_faces) {
  check_target(target_faces);
  // Subdivision level l gives 20 * 4^l faces; pick the level closest in log scale.
  int level = 0;
  while (level < 9 && std::abs(std::log(20.0 * std::pow(4, level + 1) / target_faces)) <
                          std::abs(std::log(20.0 * std::pow(4, level) / target_faces)))
    ++level;
  TriangleSoup s;
  s.name = "icosphere";
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  s.positions = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : s.positions) p.normalize();
  s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      s.positions.push_back((s.positions[a] + s.positions[b]).normalized());
      const int id = static_cast<int>(s.positions.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<std::array<int, 3>> next;
    next.reserve(s.triangles.size() * 4);
    for (const auto& f : s.triangles) {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    s.triangles = std::move(next);
  }
  return s;
}

TriangleSoup make_torus(int target_faces, double R, double r) {
  check_target(target_faces);
  if (!(R > r && r > 0)) throw Error("torus needs major radius > minor radius > 0");
  // Cells roughly square: u-count / v-count = R / r; 2 * nu * nv faces.
  const double cells = target_faces / 2.0;
  int nv = std::max(3, static_cast<int>(std::lround(std::sqrt(cells * r / R))));
  int nu = std::max(3, static_cast<int>(std::lround(cells / nv)));
  TriangleSoup s;
  s.name = "torus";
  for (int i = 0; i < nu; ++i) {
    const double u = 2 * std::numbers::pi * i / nu;
    for (int j = 0; j < nv; ++j) {
      const double v = 2 * std::numbers::pi * j / nv;
      s.positions.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                             r * std::sin(v)});
    }
  }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      // Split along the shorter diagonal for better angles.
      if ((s.positions[a] - s.positions[c]).squaredNorm() <= (s.positions[b] - s.positions[d]).squaredNorm()) {
        s.triangles.push_back({a, b, c});
        s.triangles.push_back({a, c, d});
      } else {
        s.triangles.push_back({a, b, d});
        s.triangles.push_back({b, c, d});
      }
    }
  return s;
}

}  // namespace bcs
