// The sanity figures of docs/math.md (section 9) with prescribed fields, and the paper's
// property 8: a 2-RoSy on the sphere with 2g + 2 singularities has a genus-g cover.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <optional>
#include <random>

#include "core/cover/safe_base.h"
#include "core/cover/verified_cover.h"
#include "core/cover/verify_cover.h"
#include "core/field/designed_field.h"
#include "core/field/matching.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/homology.h"
#include "core/mesh/primitives.h"

using namespace bcs;

namespace {

// k values placed on distinct random vertices.
std::vector<Singularity> place(const SurfaceMesh& m, const std::vector<int>& ks, unsigned seed) {
  std::vector<int> verts(m.num_vertices());
  std::iota(verts.begin(), verts.end(), 0);
  std::shuffle(verts.begin(), verts.end(), std::mt19937(seed));
  std::vector<Singularity> s;
  for (size_t i = 0; i < ks.size(); ++i) s.push_back({verts[i], ks[i]});
  return s;
}

// A verified cover, with what the test measures itself: the indices k as principal matching
// reads the field (on the field mesh, whose vertices keep their ids in the cover base), and
// the lifts of each cover-base vertex counted from the cover's vertex map.
struct Sanity {
  CoverReport report;
  std::vector<int> k, lifts;
};

Sanity cover_of(const SurfaceMesh& m, int N, const std::vector<int>& ks, unsigned seed = 1,
                const std::vector<std::optional<int>>& holonomy = {}) {
  // Designed with refinement where the field would turn by pi/N or more across an edge (index
  // 1 at a valence-6 vertex already needs it for N = 3), so it reads back exactly.
  const auto gens = homology_generators(m).dual_loops;
  PrescribedFieldSolver solver(m, gens);
  const DesignedField d = design_field(m, gens, solver, N, place(m, ks, seed), holonomy);
  const EdgeMatching mt = principal_matching(d.mesh, edge_transport(d.mesh, face_frames(d.mesh)), d.field);
  const std::vector<int> k = vertex_index_k(d.mesh, mt, angle_defects(d.mesh));
  EXPECT_EQ(static_cast<int>(singularities(k).size()), static_cast<int>(ks.size()));
  const VerifiedCover built = build_verified_cover(d.mesh, d.field, k);
  EXPECT_TRUE(singular_edges(built.safe.mesh, built.safe.k).empty());
  std::vector<int> lifts(built.safe.mesh.num_vertices(), 0);
  for (int v : built.cover.base_vertex) ++lifts[v];
  return {built.report, k, lifts};
}

std::vector<int> repeat(int n, int k) { return std::vector<int>(n, k); }
std::vector<int> join(std::vector<int> a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST(CoverSanity, TheSanityFiguresOfDocsMath) {
  const SurfaceMesh sphere = SurfaceMesh::from_soup(make_icosphere(1280));
  const SurfaceMesh torus = SurfaceMesh::from_soup(make_torus(2400));
  struct Row {
    const SurfaceMesh* base;
    int N;
    std::vector<int> ks;
    int chi;
    std::vector<int> genus;
    std::vector<std::optional<int>> holonomy = {};  // empty: the smoothest choice
  };
  const std::vector<Row> rows = {
      {&sphere, 2, repeat(4, 1), 0, {1}},
      {&sphere, 2, join(repeat(5, 1), {-1}), -2, {2}},
      {&torus, 2, {1, -1}, -2, {2}},
      {&torus, 4, {1, -1}, -6, {4}},
      {&torus, 3, {1, -1}, -4, {3}},
      {&sphere, 4, repeat(8, 1), -16, {9}},
      {&sphere, 4, repeat(4, 2), 0, {1, 1}},
      // k a multiple of N: singular (integer index) but unramified, N separate spheres.
      {&sphere, 2, {2, 2}, 4, {0, 0}},
      {&sphere, 3, {3, 3}, 6, {0, 0, 0}},
      {&torus, 2, {2, -2}, 0, {1, 1}, {0, 0}},  // trivial holonomy: two tori
      {&torus, 2, {2, -2}, 0, {1}, {1, 0}},     // holonomy 1 joins the layers: one torus
  };
  for (const Row& row : rows) {
    for (unsigned seed : {1u, 2u}) {
      const Sanity x = cover_of(*row.base, row.N, row.ks, seed, row.holonomy);
      const CoverReport& r = x.report;
      SCOPED_TRACE("N=" + std::to_string(row.N) + " S=" + std::to_string(row.ks.size()));
      EXPECT_EQ(r.chi_cover, row.chi);
      EXPECT_EQ(r.components_genus, row.genus);
      EXPECT_EQ(r.riemann_hurwitz_rhs, row.chi);
      if (row.genus.size() == 1 && std::abs(row.ks[0]) == 1) EXPECT_EQ(r.handles_formula, row.genus[0]);
      // gcd(k, N) lifts over each singular vertex, and the lifted index (k - N)/gcd(k, N) + 1,
      // from the test's own k and count.
      for (size_t v = 0; v < x.k.size(); ++v)
        if (x.k[v] != 0) EXPECT_EQ(x.lifts[v], std::gcd(x.k[v], row.N)) << "vertex " << v;
      for (const auto& c : r.ramification) {
        const int k = x.k[c.base_vertex], d = std::gcd(k, row.N);
        EXPECT_EQ(c.k, k);
        if (k % row.N == 0) EXPECT_EQ(c.e, 1);
        ASSERT_EQ(c.lifted_index.size(), static_cast<size_t>(d));
        for (int i : c.lifted_index) EXPECT_EQ(i, (k - row.N) / d + 1);
      }
    }
  }
}

TEST(CoverSanity, SphereTwoFoldCoversGiveEveryGenus) {
  const SurfaceMesh sphere = SurfaceMesh::from_soup(make_icosphere(1280));
  for (int g = 1; g <= 8; ++g) {
    const CoverReport r = cover_of(sphere, 2, join(repeat(g + 3, 1), repeat(g - 1, -1)), 10 + g).report;
    EXPECT_EQ(r.components, 1);
    EXPECT_EQ(r.genus, g);
    EXPECT_EQ(r.handles_formula, g);
    // -1/2 lifts to -2 (paper: N I - (N - 1)), +1/2 to 0.
    for (const auto& c : r.ramification) {
      ASSERT_EQ(c.lifted_index.size(), 1u);
      EXPECT_EQ(c.lifted_index[0], c.k == 1 ? 0 : -2);
    }
  }
}
