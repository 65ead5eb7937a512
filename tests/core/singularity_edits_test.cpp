#include <gtest/gtest.h>

#include <random>

#include "core/common/error.h"
#include "core/field/designed_field.h"
#include "core/field/singularity_edits.h"
#include "core/mesh/homology.h"
#include "core/mesh/primitives.h"

using namespace bcs;

namespace {
long long sum_k(const SingularitySet& s) {
  long long t = 0;
  for (const auto& x : s) t += x.k;
  return t;
}
}  // namespace

TEST(SingularityEdits, OperationsKeepTheSum) {
  SingularitySet s = {{1, 1}, {2, 1}, {3, 1}, {4, 1}};  // N=2 sphere: sum 4
  s = add_pair(s, 10, 11);
  EXPECT_EQ(sum_k(s), 4);
  EXPECT_EQ(s.size(), 6u);
  s = move_singularity(s, 10, 12);
  EXPECT_EQ(k_at(s, 12), 1);
  EXPECT_EQ(k_at(s, 10), 0);
  s = merge_singularities(s, 1, 2);
  EXPECT_EQ(k_at(s, 2), 2);
  s = split_singularity(s, 2, 1, 1);
  EXPECT_EQ(k_at(s, 1), 1);
  s = remove_pair(s, 12, 11);
  EXPECT_EQ(s, (SingularitySet{{1, 1}, {2, 1}, {3, 1}, {4, 1}}));
  EXPECT_THROW(remove_pair(s, 1, 2), FieldError);
  EXPECT_THROW(move_singularity(s, 99, 1), FieldError);
  EXPECT_THROW(split_singularity(s, 1, 1, 5), FieldError);
}

TEST(SingularityEdits, ChangingNRescalesAndSaysWhat) {
  const RescaledSingularities s = rescale_for_n({{1, 1}, {2, 1}, {3, 1}, {4, 1}}, 2, 4, 2, 0);
  EXPECT_EQ(sum_k(s.singularities), 8);
  EXPECT_EQ(s.singularities, (SingularitySet{{1, 2}, {2, 2}, {3, 2}, {4, 2}}));
  EXPECT_EQ(s.what_changed, "N 2 -> 4: every index kept");
  // 1/4 each -> 1/3 each sums to 4, not 6: the two steps go to the first two (ties).
  const RescaledSingularities t = rescale_for_n({{1, 1}, {2, 1}, {3, 1}, {4, 1}}, 4, 3, 2, 0);
  EXPECT_EQ(t.singularities, (SingularitySet{{1, 2}, {2, 2}, {3, 1}, {4, 1}}));
  EXPECT_EQ(t.what_changed,
            "N 4 -> 3: 4 indices rounded to the nearest k/3 (vertex 1: +1/4 -> +2/3, vertex 2: +1/4 -> +2/3, "
            "vertex 3: +1/4 -> +1/3, and 1 more) so that they sum to N chi = 6");
  EXPECT_EQ(index_text(-3, 6), "-1/2");
  EXPECT_EQ(index_text(4, 2), "+2");
}

TEST(SingularityEdits, ChangingNKeepsEverySingularityUnlessPoincareHopfForbids) {
  // +-1/4 on a torus to N = 2: nearest is 0, but each stays a singularity (+-1/2).
  const RescaledSingularities a = rescale_for_n({{3, 1}, {8, -1}}, 4, 2, 0, 0);
  EXPECT_EQ(a.singularities, (SingularitySet{{3, 1}, {8, -1}}));
  EXPECT_EQ(a.what_changed,
            "N 4 -> 2: 2 indices rounded to the nearest k/2 (vertex 3: +1/4 -> +1/2, vertex 8: -1/4 -> -1/2) "
            "so that they sum to N chi = 0");
  // Twelve +1/6 on a sphere to N = 2: sum k' must be 4, so 8 of them must go (the first ones).
  SingularitySet twelve;
  for (int v = 0; v < 12; ++v) twelve.push_back({v, 1});
  const RescaledSingularities b = rescale_for_n(twelve, 6, 2, 2, 0);
  EXPECT_EQ(b.singularities, (SingularitySet{{8, 1}, {9, 1}, {10, 1}, {11, 1}}));
  EXPECT_NE(b.what_changed.find("12 indices rounded"), std::string::npos) << b.what_changed;
  EXPECT_NE(b.what_changed.find("vertex 0: +1/6 -> removed"), std::string::npos) << b.what_changed;
  // The round trip to the design's N gives the design back exactly.
  EXPECT_EQ(rescale_for_n(twelve, 6, 6, 2, 0).singularities, twelve);
  EXPECT_EQ(rescale_for_n(twelve, 6, 6, 2, 0).what_changed, "N 6 -> 6: every index kept");
}

TEST(SingularityEdits, RandomEditSequencesKeepPrescribedSetAndPoincareHopf) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(900));
  const auto loops = homology_generators(m).dual_loops;
  PrescribedFieldSolver solver(m, loops);
  std::mt19937 rng(3);
  auto vertex = [&] { return static_cast<int>(rng() % m.num_vertices()); };
  SingularitySet s;
  for (int step = 0; step < 25; ++step) {
    const int op = static_cast<int>(rng() % 3);
    try {
      if (op == 0 || s.empty()) s = add_pair(s, vertex(), vertex());
      else if (op == 1) s = move_singularity(s, s[rng() % s.size()].vertex, vertex());
      else s = merge_singularities(s, s[rng() % s.size()].vertex, s[rng() % s.size()].vertex);
    } catch (const FieldError&) {
      continue;  // e.g. the same vertex twice
    }
    const DesignedField d = design_field(m, loops, solver, 4, s, {});
    std::vector<int> want(d.mesh.num_vertices(), 0);
    for (const auto& x : s) want[x.vertex] = x.k;
    ASSERT_EQ(d.analysis.k, want) << "step " << step;
  }
}
