#include "core/realize/realization_presets.h"

#include <cmath>
#include <numbers>
#include <optional>

#include "core/common/error.h"
#include "core/common/quoted.h"
#include "core/field/designed_field.h"
#include "core/mesh/homology.h"
#include "core/mesh/primitives.h"
#include "core/realize/tube_base.h"

namespace bcs {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// A point of the unit sphere at latitude `lat`, nudged east (+y) by `east` before projection.
Vec3 on_sphere(double lat, double east) {
  return Vec3(std::cos(lat * kDeg), east, std::sin(lat * kDeg)).normalized();
}

// A point of the built-in torus (major radius 1, minor 0.4) at angles u about z, v about its tube.
Vec3 on_torus(double u, double v) {
  const double rho = 1 + 0.4 * std::cos(v * kDeg);
  return {rho * std::cos(u * kDeg), rho * std::sin(u * kDeg), 0.4 * std::sin(v * kDeg)};
}

// Figure 10: groups stacked by latitude on the +x side; the two end groups are the +1/2
// pairs Poincare-Hopf needs, the middle ones +- pairs.
RealizationPreset sphere_preset(int singularities) {
  const int groups = singularities / 2;
  RealizationPreset p{"sphere-" + std::to_string(singularities), "10", "icosphere", 1280, 2, {}, {}, groups - 1};
  const double spacing = 112.0 / std::max(groups - 1, 1);
  for (int g = 0; g < groups; ++g) {
    const double lat = groups == 2 ? (g == 0 ? 25 : -25) : 56 - spacing * g;
    const bool chi_group = g == 0 || g == groups - 1;
    p.singularities.push_back({on_sphere(lat, -0.16), 1});
    p.singularities.push_back({on_sphere(lat, 0.16), chi_group ? 1 : -1});
    p.groups.push_back({2 * g, 2 * g + 1});
  }
  return p;
}

// Figure 11: one +- pair facing +x, or two at u = +-30 degrees; members one above the other.
RealizationPreset torus_preset(int N, int pairs) {
  RealizationPreset p{"torus-" + std::to_string(N) + (pairs == 1 ? "-pair" : "-two-pairs"), "11", "torus", 2048, N, {}, {},
                      N + (pairs - 1) * (N - 1)};
  for (int i = 0; i < pairs; ++i) {
    const double u = pairs == 1 ? 0 : (i == 0 ? 30 : -30);
    p.singularities.push_back({on_torus(u, 25), 1});
    p.singularities.push_back({on_torus(u, -25), -1});
    p.groups.push_back({2 * i, 2 * i + 1});
  }
  return p;
}

// Figure 12: four singularities on a square facing +x, paired along u (a) or along v (b).
RealizationPreset torus_cut_preset(bool along_v) {
  RealizationPreset p{along_v ? "torus-cut-b" : "torus-cut-a", "12", "torus", 2048, 2, {}, {}, 3};
  p.singularities = {{on_torus(-11.5, 40), 1}, {on_torus(11.5, 40), -1}, {on_torus(-11.5, -40), -1}, {on_torus(11.5, -40), 1}};
  p.groups = along_v ? std::vector<std::vector<int>>{{0, 2}, {3, 1}} : std::vector<std::vector<int>>{{0, 1}, {3, 2}};
  return p;
}

std::vector<RealizationPreset> make_presets() {
  std::vector<RealizationPreset> out;
  for (int s : {4, 6, 8, 10}) out.push_back(sphere_preset(s));
  for (int N : {2, 3, 4})
    for (int pairs : {1, 2}) out.push_back(torus_preset(N, pairs));
  out.push_back(torus_cut_preset(false));
  out.push_back(torus_cut_preset(true));
  return out;
}

}  // namespace

const std::vector<RealizationPreset>& realization_presets() {
  static const std::vector<RealizationPreset> presets = make_presets();
  return presets;
}

const RealizationPreset& realization_preset(const std::string& name) {
  std::string names;
  for (const RealizationPreset& p : realization_presets()) {
    if (p.name == name) return p;
    names += (names.empty() ? "" : ", ") + p.name;
  }
  throw Error("unknown realization preset " + bcs::quoted(name) + ": choose one of " + names);
}

std::vector<Singularity> preset_singularities(const RealizationPreset& p, const SurfaceMesh& mesh) {
  std::vector<Singularity> out;
  for (const PresetSingularity& s : p.singularities) {
    int best = 0;
    for (int v = 1; v < mesh.num_vertices(); ++v)
      if ((mesh.position(v) - s.near).squaredNorm() < (mesh.position(best) - s.near).squaredNorm()) best = v;
    for (const Singularity& o : out)
      if (o.vertex == best)
        throw Error("preset " + p.name + " puts two singularities on vertex " + std::to_string(best) +
                    ": give its primitive more faces");
    out.push_back({best, s.k});
  }
  return out;
}

std::vector<std::vector<int>> preset_groups(const RealizationPreset& p, const SurfaceMesh& mesh) {
  const std::vector<Singularity> s = preset_singularities(p, mesh);
  std::vector<std::vector<int>> out;
  for (const std::vector<int>& g : p.groups) {
    out.emplace_back();
    for (int i : g) out.back().push_back(s.at(i).vertex);
  }
  return out;
}

PresetField preset_field(const RealizationPreset& p) {
  const SurfaceMesh mesh = SurfaceMesh::from_soup(make_primitive(p.primitive, p.faces));
  const std::vector<DualLoop> generators = homology_generators(mesh).dual_loops;
  const PrescribedFieldSolver solver(mesh, generators);
  const std::vector<Singularity> singular = preset_singularities(p, mesh);
  std::vector<std::optional<int>> holonomy(generators.size(), 0);
  DesignedField d = design_field(mesh, generators, solver, p.N, singular, holonomy);
  const std::vector<std::vector<int>> groups = preset_groups(p, mesh);
  const std::vector<int> trivial = tube_holonomy(d.mesh, d.field, d.analysis.k, d.generators, groups);
  if (trivial != d.analysis.holonomy) {  // a generator passes between the members of a pair
    holonomy.assign(trivial.begin(), trivial.end());
    d = design_field(mesh, generators, solver, p.N, singular, holonomy);
  }
  return {std::move(d.mesh), std::move(d.field), std::move(d.analysis.k), std::move(d.analysis.holonomy), groups};
}

}  // namespace bcs
