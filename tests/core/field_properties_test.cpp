// Field properties over the shipped meshes and primitives: Poincare-Hopf, prescribed sets
// read back, minimal energy against an independent dense solve, invariance under rigid
// motions and renumbering.
#include <gtest/gtest.h>

#include "tests/core/cover_test_support.h"
#include "tests/core/test_meshes.h"

#include <Eigen/Dense>
#include <algorithm>
#include <filesystem>
#include <numbers>
#include <numeric>
#include <random>

#include "core/common/error.h"
#include "core/field/designed_field.h"
#include "core/field/field_analysis.h"
#include "core/field/singularity_edits.h"
#include "core/field/smoothest_field.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/primitives.h"
#include "core/mesh/repair/require_closed_manifold.h"

using namespace bcs;

namespace {

SurfaceMesh load(const std::string& path) { return require_closed_manifold(read_mesh(path)); }

RosyField random_field(int nf, int N, unsigned seed) { return bcs_test::random_rosy_field(nf, N, seed); }

std::vector<Singularity> random_set(int nv, int N, int chi, int count, unsigned seed, bool first_order) {
  std::mt19937 rng(seed);
  std::vector<int> verts(nv);
  std::iota(verts.begin(), verts.end(), 0);
  std::shuffle(verts.begin(), verts.end(), rng);
  std::vector<Singularity> s;
  long long sum = 0;
  for (int i = 0; i < count; ++i) {
    int k = first_order ? (rng() % 2 ? 1 : -1) : static_cast<int>(rng() % 7) - 3;
    if (k == 0) k = 1;
    s.push_back({verts[i], k});
    sum += k;
  }
  long long rest = static_cast<long long>(N) * chi - sum;  // spread the remainder in +-1 steps
  for (int i = count; rest != 0; ++i) {
    const int k = rest > 0 ? 1 : -1;
    s.push_back({verts[i % nv], k});  // wraps on tiny meshes: higher order there
    rest -= k;
  }
  return normalized(s);
}

// Poincare-Hopf for a random and the smoothest field of every N (the smoothest at most N = 4
// on meshes over 5000 faces, for time): the indices sum to N chi.
void expect_poincare_hopf_for_every_n(const SurfaceMesh& m) {
  const FaceFrames fr = face_frames(m);
  const auto t = edge_transport(m, fr);
  const auto K = angle_defects(m);
  for (int N : {1, 2, 3, 4, 5, 6, 8, 20, 100}) {
    for (const RosyField& f : {random_field(m.num_faces(), N, 17 * N), smoothest_field(m, fr, t, m.num_faces() > 5000 && N > 4 ? 4 : N)}) {
      long long s = 0;
      for (int x : vertex_index_k(m, principal_matching(m, t, f), K)) s += x;  // throws on failure
      EXPECT_EQ(s, static_cast<long long>(f.N) * m.euler_characteristic()) << "N = " << f.N;
    }
  }
}

class FieldOnDataMesh : public ::testing::TestWithParam<bcs_test::TestMesh> {};

}  // namespace

TEST_P(FieldOnDataMesh, PoincareHopfSmoothestAndRandomForEveryN) {
  expect_poincare_hopf_for_every_n(load(GetParam().path()));
}

TEST(FieldProperties, PoincareHopfOnPrimitivesSmoothestAndRandomForEveryN) {
  for (const char* p : {"icosphere", "torus", "genus3"}) {
    SCOPED_TRACE(p);
    expect_poincare_hopf_for_every_n(SurfaceMesh::from_soup(make_primitive(p, 1500)));
  }
}

INSTANTIATE_TEST_SUITE_P(DataMeshes, FieldOnDataMesh, ::testing::ValuesIn(bcs_test::closed_test_meshes()),
                         bcs_test::test_mesh_name);

TEST(FieldProperties, PrescribedSetsReadBackOnRealMeshes) {
  int cases = 0;
  for (const char* name : {"genus1_torus.obj", "genus1_bob_small.ply", "genus0_tet.obj", "genus4_thingi_1146164.off"}) {
    const SurfaceMesh m = load(bcs_test::test_mesh(name).path());
    const auto loops = homology_generators(m).dual_loops;
    PrescribedFieldSolver solver(m, loops);
    const int chi = m.euler_characteristic();
    for (int N : {1, 2, 4, 5, 20, 100}) {
      for (bool first : {true, false}) {
        if (N == 100 && m.num_faces() > 4000) continue;  // the refinement grows big: slow suite
        // bob has a vertex with angle defect 2.9 rad and valence 7: at N = 100 it needs
        // valence > N K / pi = 92 (docs/math.md, "Valence bound"), beyond the refinement cap: refused (below).
        if (N == 100 && std::string(name) == "genus1_bob_small.ply") continue;
        const auto req = random_set(m.num_vertices(), N, chi, std::min(4, m.num_vertices() / 2), N * 31 + first, first);
        SCOPED_TRACE(std::string(name) + " N=" + std::to_string(N) + (first ? " first order" : " higher order"));
        std::vector<std::optional<int>> hol(loops.size());
        for (size_t i = 0; i < hol.size(); ++i) hol[i] = static_cast<int>((i * 7 + N) % N);
        DesignedField d;
        try {
          d = design_field(m, loops, solver, N, req, hol);
        } catch (const std::exception& e) {
          ADD_FAILURE() << e.what();
          continue;
        }
        const FieldAnalysis a = analyze_field(d.mesh, d.field, d.generators);
        std::vector<int> want(d.mesh.num_vertices(), 0);
        for (const auto& s : req) want[s.vertex] += s.k;
        EXPECT_EQ(a.k, want) << name << " N=" << N;
        for (size_t i = 0; i < hol.size(); ++i) EXPECT_EQ(a.holonomy[i], *hol[i]) << name << " N=" << N;
        EXPECT_TRUE(a.representable);
        ++cases;
      }
    }
  }
  EXPECT_GT(cases, 40);
}

TEST(FieldProperties, SharpVertexAtLargeNIsRefusedWithTheFigure) {
  const SurfaceMesh m = load(bcs_test::test_mesh("genus1_bob_small.ply").path());
  const auto loops = homology_generators(m).dual_loops;
  PrescribedFieldSolver solver(m, loops);
  try {
    design_field(m, loops, solver, 100, {{7, 1}, {120, -1}}, {}, {.allow_refine = true, .max_faces = 20000});
    FAIL() << "expected a refusal";
  } catch (const FieldError& e) {
    EXPECT_NE(std::string(e.what()).find("x pi/N across an edge after refining"), std::string::npos) << e.what();
  }
}

TEST(FieldProperties, EnergyEqualsIndependentDenseMinimalNormSolve) {
  // Small torus: build the constraints densely, from scratch, and take the minimum over the
  // integer lifts of the holonomies; the solver's field must reach exactly that energy.
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(160));
  const auto loops = homology_generators(m).dual_loops;
  PrescribedFieldSolver solver(m, loops);
  const int N = 3;
  const std::vector<Singularity> req = {{3, 1}, {40, -1}};
  const FaceFrames fr = face_frames(m);
  const auto t = edge_transport(m, fr);
  const auto K = angle_defects(m);
  const int nv = m.num_vertices(), ne = m.num_edges(), ng = static_cast<int>(loops.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nv + ng, ne);
  Eigen::VectorXd bv(nv);
  auto sign = [&](int h) { return m.edge_halfedge(m.edge(h)) == h ? 1.0 : -1.0; };
  for (int v = 0; v < nv; ++v) {
    for (int h : m.outgoing_halfedges(v)) A(v, m.edge(SurfaceMesh::prev(h))) += sign(SurfaceMesh::prev(h));
    int k = 0;
    for (const auto& s : req) if (s.vertex == v) k = s.k;
    bv[v] = 2 * std::numbers::pi * k / N - K[v];
  }
  std::vector<double> T(ng, 0.0);
  for (int i = 0; i < ng; ++i)
    for (int h : loops[i].halfedges) {
      A(nv + i, m.edge(h)) += sign(h);
      T[i] += sign(h) * t[m.edge(h)];
    }
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
  // Where the holonomy lifts sit: the real-valued holonomy of the vertex-only minimum.
  const Eigen::MatrixXd Av = A.topRows(nv);
  const Eigen::VectorXd delta0 = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(Av).solve(bv);
  const double sector = 2 * std::numbers::pi / N;
  double sigma[2];
  for (int i = 0; i < ng; ++i) sigma[i] = (A.row(nv + i).dot(delta0) + T[i]) / sector;
  for (int h0 = 0; h0 < N; ++h0)
    for (int h1 = 0; h1 < N; ++h1) {
      double best = 1e300;
      for (int m0 = -2; m0 <= 2; ++m0)
        for (int m1 = -2; m1 <= 2; ++m1) {
          Eigen::VectorXd b(nv + ng);
          b.head(nv) = bv;
          const int s[2] = {h0 + N * (static_cast<int>(std::lround((sigma[0] - h0) / N)) + m0),
                            h1 + N * (static_cast<int>(std::lround((sigma[1] - h1) / N)) + m1)};
          for (int i = 0; i < ng; ++i) b[nv + i] = 2 * std::numbers::pi * s[i] / N - T[i];
          const Eigen::VectorXd delta = cod.solve(b);
          ASSERT_LT((A * delta - b).norm(), 1e-8);
          best = std::min(best, delta.squaredNorm());
        }
      const PrescribedField pf = solver.solve(N, req, {h0, h1});
      EXPECT_NEAR(pf.energy, best, 1e-9 * std::max(1.0, best)) << h0 << "," << h1;
      // ...and the written field's principal rotations carry that energy.
      if (pf.max_rotation_over_bound < 1) {
        const FieldAnalysis a = analyze_field(m, pf.field, loops);
        EXPECT_NEAR(a.energy, best, 1e-9 * std::max(1.0, best));
      }
    }
}

TEST(FieldProperties, RigidMotionAndRenumberingKeepPrescribedSingularities) {
  const TriangleSoup soup = read_mesh(bcs_test::test_mesh("genus1_bob_small.ply").path());
  const std::vector<Singularity> req = {{7, 1}, {120, -1}, {200, 2}, {33, -2}};
  auto measured = [&](const TriangleSoup& s, const std::vector<Singularity>& r) {
    const SurfaceMesh m = SurfaceMesh::from_soup(s);
    const auto loops = homology_generators(m).dual_loops;
    PrescribedFieldSolver solver(m, loops);
    const DesignedField d = design_field(m, loops, solver, 4, r, {});
    return analyze_field(d.mesh, d.field, d.generators).singularities;
  };
  const auto base = measured(soup, req);
  // Rotate and translate.
  TriangleSoup moved = soup;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (auto& p : moved.positions) p = R * p + Vec3(3, -1, 2);
  EXPECT_EQ(measured(moved, req), base);
  // Renumber vertices and faces (and rotate each face's corner order).
  std::mt19937 rng(9);
  std::vector<int> perm(soup.positions.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  TriangleSoup shuffled;
  shuffled.positions.resize(soup.positions.size());
  for (size_t v = 0; v < perm.size(); ++v) shuffled.positions[perm[v]] = soup.positions[v];
  for (const auto& t : soup.triangles) shuffled.triangles.push_back({perm[t[1]], perm[t[2]], perm[t[0]]});
  std::shuffle(shuffled.triangles.begin(), shuffled.triangles.end(), rng);
  std::vector<Singularity> req2;
  for (const auto& s : req) req2.push_back({perm[s.vertex], s.k});
  auto got = measured(shuffled, req2);
  std::vector<Singularity> back;
  for (const auto& s : got) back.push_back({static_cast<int>(std::find(perm.begin(), perm.end(), s.vertex) - perm.begin()), s.k});
  std::sort(back.begin(), back.end(), [](auto& a, auto& b) { return a.vertex < b.vertex; });
  EXPECT_EQ(back, base);
}
