// The tube realization (paper 4.2.2): its realized mesh is the abstract cover's, its stations
// have the genus Riemann-Hurwitz gives them, and the presets' default layouts do not cross.
#include <gtest/gtest.h>

#include <numeric>
#include <optional>

#include "core/field/designed_field.h"
#include "core/mesh/homology.h"
#include "core/mesh/primitives.h"
#include "core/mesh/topology.h"
#include "core/realize/realization_presets.h"
#include "core/realize/self_intersections.h"
#include "core/realize/tube_chart.h"
#include "core/realize/tube_realization.h"
#include "tests/core/realize_test_support.h"

using namespace bcs;

namespace {

// The station's cover faces as a mesh of their own: one piece, N rims, the genus given.
void expect_station(const TubeRealization& r, int i, int genus) {
  const StationShape& s = r.stations[i];
  const std::vector<ComponentTopology> t = component_topology(extract_faces(r.cover_mesh(), s.faces).mesh);
  ASSERT_EQ(t.size(), 1u) << "station " << i;
  EXPECT_EQ(t[0].boundary_loops, r.N()) << "station " << i;
  EXPECT_EQ(t[0].genus, genus) << "station " << i;
  EXPECT_EQ(s.genus, genus);
  EXPECT_EQ(s.exact, r.base.regions.components[i].singular.size() == 2);
  if (!s.exact) return;
  // An exact station lies on its unit sphere with every face turned outwards: never folded.
  std::vector<Vec3> local(r.cover_mesh().num_vertices(), Vec3::Zero());
  for (size_t j = 0; j < s.vertices.size(); ++j) {
    EXPECT_NEAR(s.local[j].norm(), 1, 1e-12);
    local[s.vertices[j]] = s.local[j];
  }
  int folded = 0;
  for (int cf : s.faces) {
    const auto& t = r.cover_mesh().triangle(cf);
    folded += !(local[t[0]].dot(local[t[1]].cross(local[t[2]])) > 0);
  }
  EXPECT_EQ(folded, 0) << "station " << i;
}

// Each tube's cover faces: one cylinder (two rims, genus 0), on one layer.
void expect_tubes(const TubeRealization& r) {
  for (int i = 0; i < r.components(); ++i)
    for (int l = 0; l < r.N(); ++l) {
      std::vector<int> faces;
      for (int cf = 0; cf < r.cover_mesh().num_faces(); ++cf)
        if (r.face_part[cf] == RealizedPart::tube && r.face_component[cf] == i && r.face_layer[cf] == l) faces.push_back(cf);
      const std::vector<ComponentTopology> t = component_topology(extract_faces(r.cover_mesh(), faces).mesh);
      ASSERT_EQ(t.size(), 1u);
      EXPECT_EQ(t[0].boundary_loops, 2);
      EXPECT_EQ(t[0].chi, 0);
    }
}

long long crossings(const TubeRealization& r) {
  return count_self_intersections(r.realization.positions, r.cover_mesh().triangles());
}

struct Sphere {
  SurfaceMesh mesh;
  std::vector<DualLoop> generators;
  std::unique_ptr<PrescribedFieldSolver> solver;
  explicit Sphere(const std::string& primitive, int faces)
      : mesh(SurfaceMesh::from_soup(make_primitive(primitive, faces))), generators(homology_generators(mesh).dual_loops),
        solver(std::make_unique<PrescribedFieldSolver>(mesh, generators)) {}
  int nearest(const Vec3& p) const {
    int best = 0;
    for (int v = 1; v < mesh.num_vertices(); ++v)
      if ((mesh.position(v) - p).squaredNorm() < (mesh.position(best) - p).squaredNorm()) best = v;
    return best;
  }
};

// The realization of a designed field (holonomy made trivial for the tubes).
TubeRealization realize(const Sphere& s, int N, const std::vector<Singularity>& sing, const TubeOptions& o = {}) {
  std::vector<std::optional<int>> holonomy(s.generators.size(), 0);
  DesignedField d = design_field(s.mesh, s.generators, *s.solver, N, sing, holonomy);
  const std::vector<int> trivial = tube_holonomy(d.mesh, d.field, d.analysis.k, d.generators);
  if (trivial != d.analysis.holonomy) {
    holonomy.assign(trivial.begin(), trivial.end());
    d = design_field(s.mesh, s.generators, *s.solver, N, sing, holonomy);
  }
  return realize_tubes(d.mesh, d.field, d.analysis.k, o);
}

}  // namespace

TEST(RealizeTubes, PresetsRealizeTheirCoverWithoutCrossings) {
  for (const RealizationPreset& p : realization_presets()) {
    SCOPED_TRACE(p.name);
    const PresetField f = preset_field(p);
    TubeOptions o;
    o.groups = f.groups;
    const TubeRealization r = realize_tubes(f.mesh, f.field, f.k, o);
    bcs_test::expect_cover_topology(r.base.verified, r.realization.positions);
    EXPECT_EQ(r.base.verified.report.genus, p.genus);
    EXPECT_EQ(r.components(), static_cast<int>(p.groups.size()));
    for (int i = 0; i < r.components(); ++i) expect_station(r, i, 0);
    expect_tubes(r);
    EXPECT_EQ(r.self_intersections, 0);
    EXPECT_EQ(crossings(r), 0);  // counted again on what the realization holds
  }
}

TEST(RealizeTubes, FigureTwelveGroupsTheSameSingularitiesTwoWaysAlike) {
  const PresetField a = preset_field(realization_preset("torus-cut-a")), b = preset_field(realization_preset("torus-cut-b"));
  TubeOptions oa, ob;
  oa.groups = a.groups;
  ob.groups = b.groups;
  const TubeRealization ra = realize_tubes(a.mesh, a.field, a.k, oa), rb = realize_tubes(b.mesh, b.field, b.k, ob);
  std::vector<int> sa, sb;  // the same four singular vertices, paired differently
  for (const auto& g : a.groups) sa.insert(sa.end(), g.begin(), g.end());
  for (const auto& g : b.groups) sb.insert(sb.end(), g.begin(), g.end());
  std::sort(sa.begin(), sa.end());
  std::sort(sb.begin(), sb.end());
  EXPECT_EQ(sa, sb);
  EXPECT_NE(a.groups, b.groups);
  EXPECT_EQ(ra.base.verified.report.components_genus, rb.base.verified.report.components_genus);
  EXPECT_EQ(ra.base.verified.report.genus, 3);
}

TEST(RealizeTubes, SanityTableCasesThatTubesSupport) {
  // math.md's first-order rows, singularities spread over the whole surface (so tubes must
  // go round their layers); the grouping is rearrange's own.
  const Sphere sphere("icosphere", 1280), torus("torus", 2048);
  const double a = 0.53, b = 0.85;  // icosahedron directions
  const std::vector<Vec3> ico = {{0, a, b}, {0, -a, b}, {0, a, -b}, {0, -a, -b}, {a, b, 0}, {-a, b, 0},
                                 {a, -b, 0}, {-a, -b, 0}, {b, 0, a}, {-b, 0, a}, {b, 0, -a}, {-b, 0, -a}};
  auto on_sphere = [&](int n, int negatives) {
    std::vector<Singularity> s;
    for (int i = 0; i < n; ++i) s.push_back({sphere.nearest(ico[i]), i < n - negatives ? 1 : -1});
    return s;
  };
  auto torus_pair = [&]() {
    return std::vector<Singularity>{{torus.nearest({1.4, 0, 0}), 1}, {torus.nearest({-1.4, 0, 0}), -1}};
  };
  struct Row {
    const Sphere* base;
    int N;
    std::vector<Singularity> sing;
    int genus, station_genus;
  };
  const std::vector<Row> rows = {
      {&sphere, 2, on_sphere(4, 0), 1, 0},  {&sphere, 2, on_sphere(6, 1), 2, 0}, {&torus, 2, torus_pair(), 2, 0},
      {&torus, 4, torus_pair(), 4, 0},      {&torus, 3, torus_pair(), 3, 0},     {&sphere, 4, on_sphere(8, 0), 9, 3},
  };
  for (const Row& row : rows) {
    SCOPED_TRACE("N = " + std::to_string(row.N) + ", " + std::to_string(row.sing.size()) + " singularities");
    TubeOptions o;
    o.routing_rounds = 1;  // topology is the point here, not routing
    const TubeRealization r = realize(*row.base, row.N, row.sing, o);
    bcs_test::expect_cover_topology(r.base.verified, r.realization.positions);
    EXPECT_EQ(r.base.verified.report.genus, row.genus);
    for (int i = 0; i < r.components(); ++i) expect_station(r, i, r.stations[i].exact ? 0 : row.station_genus);
    EXPECT_EQ(r.self_intersections, crossings(r));  // what the routing reports is what is there
  }
}

TEST(RealizeTubes, PairsAndGroupsUpToNEight) {
  // A +- pair on the torus for N = 2 .. 8 (genus N, one sphere station with N holes); two
  // groups of N singularities of index 1/N on the sphere (genus (N - 1)^2, stations of genus
  // (N - 1)(N - 2) / 2, not embedded: their crossings are counted and stay inside them).
  const Sphere torus("torus", 2048), sphere("icosphere", 1280);
  for (int N = 2; N <= 8; ++N) {
    SCOPED_TRACE("torus, N = " + std::to_string(N));
    const TubeRealization r =
        realize(torus, N, {{torus.nearest({1.4, 0, 0.3}), 1}, {torus.nearest({1.4, 0, -0.3}), -1}});
    bcs_test::expect_cover_topology(r.base.verified, r.realization.positions);
    EXPECT_EQ(r.base.verified.report.genus, N);
    expect_station(r, 0, 0);
    EXPECT_EQ(crossings(r), 0);
  }
  for (int N = 3; N <= 5; ++N) {
    SCOPED_TRACE("sphere, N = " + std::to_string(N));
    std::vector<Singularity> s;
    for (int g = 0; g < 2; ++g)
      for (int j = 0; j < N; ++j)
        s.push_back({sphere.nearest(Vec3(std::cos(g ? -0.5 : 0.5), 0.3 * (j - 0.5 * (N - 1)), std::sin(g ? -0.5 : 0.5))), 1});
    const TubeRealization r = realize(sphere, N, s);
    bcs_test::expect_cover_topology(r.base.verified, r.realization.positions);
    EXPECT_EQ(r.base.verified.report.genus, (N - 1) * (N - 1));
    // What the harmonic stations reach (measured 90, 324 and 635 per station; docs/realization.md).
    const long long reach[] = {0, 0, 0, 100, 360, 700};
    long long inside = 0;
    for (int i = 0; i < r.components(); ++i) {
      expect_station(r, i, (N - 1) * (N - 2) / 2);
      std::vector<std::array<int, 3>> tri;
      for (int cf : r.stations[i].faces) tri.push_back(r.cover_mesh().triangle(cf));
      const long long here = count_self_intersections(r.realization.positions, tri);
      EXPECT_GT(here, 0);  // a harmonic station of genus > 0 folds
      EXPECT_LE(here, reach[N]);
      inside += here;
    }
    EXPECT_EQ(crossings(r), inside);  // ... and nothing else crosses
    EXPECT_EQ(r.self_intersections, inside);
  }
}

TEST(RealizeTubes, UnramifiedCoversAreLayersAlone) {
  // No singularity, trivial holonomy: N separate tori, no tube, no station.
  const Sphere torus("torus", 800);
  const DesignedField d = design_field(torus.mesh, torus.generators, *torus.solver, 3, {}, {0, 0});
  const TubeRealization r = realize_tubes(d.mesh, d.field, d.analysis.k);
  EXPECT_EQ(r.components(), 0);
  EXPECT_EQ(r.base.verified.report.components, 3);
  bcs_test::expect_cover_topology(r.base.verified, r.realization.positions);
  EXPECT_EQ(crossings(r), 0);  // the layers are spread on a ring
  for (int cf = 0; cf < r.cover_mesh().num_faces(); ++cf) EXPECT_EQ(r.face_part[cf], RealizedPart::layer);
}
