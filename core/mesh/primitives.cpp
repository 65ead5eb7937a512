#include "core/mesh/primitives.h"

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "core/common/error.h"
#include "core/common/quoted.h"
#include "core/mesh/catmull_clark.h"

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

namespace bcs {

namespace {

// Boundary quads of a one-voxel-thick slab of grid cells, oriented outward. `solid(i, j)`
// says whether cell (i, j) of an nx-by-ny grid is filled; xs/ys/zs are the grid planes.
QuadMesh voxel_slab(int nx, int ny, const std::vector<double>& xs, const std::vector<double>& ys,
                    const std::vector<double>& zs, const std::vector<std::vector<bool>>& solid) {
  QuadMesh m;
  std::map<std::array<int, 3>, int> id;
  auto vertex = [&](std::array<int, 3> g) {
    auto [it, fresh] = id.emplace(g, static_cast<int>(m.positions.size()));
    if (fresh) m.positions.push_back({xs[g[0]], ys[g[1]], zs[g[2]]});
    return it->second;
  };
  auto filled = [&](int i, int j, int k) {
    return k == 0 && i >= 0 && j >= 0 && i < nx && j < ny && solid[i][j];
  };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      if (!solid[i][j]) continue;
      const std::array<int, 3> cell{i, j, 0};
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
          std::array<int, 3> nb = cell;
          nb[axis] += side ? 1 : -1;
          if (filled(nb[0], nb[1], nb[2])) continue;
          // Corners base, +b, +b+c, +c with (axis, b, c) cyclic: normal +axis; reversed for -axis.
          const int b = (axis + 1) % 3, c = (axis + 2) % 3;
          std::array<int, 3> base = cell;
          base[axis] += side;
          std::array<std::array<int, 3>, 4> g{base, base, base, base};
          g[1][b] += 1;
          g[2][b] += 1;
          g[2][c] += 1;
          g[3][c] += 1;
          std::array<int, 4> q{vertex(g[0]), vertex(g[1]), vertex(g[2]), vertex(g[3])};
          if (!side) std::swap(q[1], q[3]);
          m.quads.push_back(q);
        }
    }
  return m;
}

// Grid planes for cells alternating bar (even index) and hole (odd index) widths.
std::vector<double> planes(int cells, double bar, double hole) {
  std::vector<double> p{0.0};
  for (int i = 0; i < cells; ++i) p.push_back(p.back() + (i % 2 ? hole : bar));
  const double mid = p.back() / 2;
  for (double& x : p) x -= mid;
  return p;
}

}  // namespace

TriangleSoup make_genus_surface(int genus, int target_faces) {
  check_target(target_faces);
  if (genus < 2 || genus > 8)
    throw Error("genus " + std::to_string(genus) + " surfaces are built for 2..8; use torus for genus 1");
  const int rows = genus <= 3 ? 1 : 2;
  const int cols = (genus + rows - 1) / rows;
  const int nx = 2 * cols + 1, ny = 2 * rows + 1;
  std::vector<std::vector<bool>> solid(nx, std::vector<bool>(ny, true));
  for (int h = 0; h < genus; ++h) solid[2 * (h % cols) + 1][2 * (h / cols) + 1] = false;
  QuadMesh m = voxel_slab(nx, ny, planes(nx, 0.8, 1.0), planes(ny, 0.8, 1.0), {-0.45, 0.45}, solid);
  // Subdivision level: at least one; each multiplies the triangle count by 4.
  const double base = 2.0 * m.quads.size();
  int level = 1;
  while (std::abs(std::log(base * std::pow(4, level + 1) / target_faces)) <
         std::abs(std::log(base * std::pow(4, level) / target_faces)))
    ++level;
  for (int l = 0; l < level; ++l) m = catmull_clark(m);
  TriangleSoup s = triangulate_quads(m);
  s.name = "genus" + std::to_string(genus);
  return s;
}

const std::vector<std::string>& primitive_names() {
  static const std::vector<std::string> names = {"icosphere", "torus",  "genus2", "genus3", "genus4",
                                                 "genus5",    "genus6", "genus7", "genus8"};
  return names;
}

TriangleSoup make_primitive(const std::string& name, int target_faces) {
  if (name == "icosphere") return make_icosphere(target_faces);
  if (name == "torus") return make_torus(target_faces);
  if (name.size() == 6 && name.rfind("genus", 0) == 0 && name[5] >= '2' && name[5] <= '8')
    return make_genus_surface(name[5] - '0', target_faces);
  std::string list;
  for (const auto& n : primitive_names()) list += (list.empty() ? "" : ", ") + n;
  throw Error("unknown primitive " + quoted(name) + ": choose one of " + list);
}

}  // namespace bcs
