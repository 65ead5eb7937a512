// The Topology panel's lines from a CoverReport (core/cover/cover_report_summary.h), on real
// scenes: the Riemann-Hurwitz equation with the numbers of the cover shown.
#include <gtest/gtest.h>

#include "core/cover/cover_report_summary.h"
#include "core/field/singularity_edits.h"
#include "core/scene/scene.h"

using namespace bcs;

TEST(CoverReportSummary, DefaultTorusSceneFillsInRiemannHurwitz) {
  const Scene s;  // torus, N = 2, +-1/2: the genus-2 double cover
  const CoverReport& r = s.cover().report;
  EXPECT_EQ(riemann_hurwitz_text(r), "-2 = 2*0 - 2*(2-1)");
  EXPECT_EQ(components_genus_text(r), "2");
  EXPECT_TRUE(preimages_as_expected(r));
  EXPECT_TRUE(all_checks_hold(r));
  EXPECT_STREQ(kRiemannHurwitzFormula, "chi(B) = N chi(S) - sum (N - gcd(k, N))");
}

TEST(CoverReportSummary, TermsAreGroupedByGcd) {
  Scene s;
  s.set_n(4);  // k = +-2: two terms 4 - gcd(2, 4)
  EXPECT_EQ(riemann_hurwitz_text(s.cover().report), "-4 = 4*0 - 2*(4-2)");
  // A +-1/4 pair at two regular vertices: two terms 4 - 1 more, listed first (gcd ascending).
  const SurfaceMesh& m = s.input_mesh();
  std::vector<int> free;
  for (int v = 0; v < m.num_vertices() && free.size() < 2; v += 97)
    if (k_at(s.params().singularities, v) == 0) free.push_back(v);
  ASSERT_EQ(free.size(), 2u);
  s.add_pair(free[0], free[1]);
  const CoverReport& r = s.cover().report;
  EXPECT_EQ(r.chi_cover, -10);
  EXPECT_EQ(riemann_hurwitz_text(r), "-10 = 4*0 - 2*(4-1) - 2*(4-2)");
  EXPECT_TRUE(all_checks_hold(r));
}

TEST(CoverReportSummary, NoSingularitiesWritesMinusZero) {
  Scene s;
  const auto sing = s.params().singularities;
  s.remove_pair(sing[0].vertex, sing[1].vertex);
  const CoverReport& r = s.cover().report;
  EXPECT_EQ(riemann_hurwitz_text(r), "0 = 2*0 - 0");
  EXPECT_EQ(components_genus_text(r, ","), r.components == 1 ? "1" : "1,1");
}

TEST(CoverReportSummary, AFailedCheckIsSaid) {
  const Scene s;
  CoverReport r = s.cover().report;
  r.ramification[0].preimages += 1;
  EXPECT_FALSE(preimages_as_expected(r));
  EXPECT_FALSE(all_checks_hold(r));
  CoverReport open = s.cover().report;
  open.closed = false;
  EXPECT_TRUE(preimages_as_expected(open));
  EXPECT_FALSE(all_checks_hold(open));
}
