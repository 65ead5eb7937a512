#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numeric>

#include "core/animate/ramification_inflation.h"
#include "core/common/number_text.h"
#include "core/realize/edge_distances.h"
#include "core/realize/laplacian_connection.h"
#include "core/realize/realized_field.h"
#include "core/realize/self_intersections.h"
#include "tests/core/animate_test_support.h"

using namespace bcs;

namespace {

// The two scenes the defaults are checked on: a torus with a +- pair at N = 2 (genus 2 cover,
// two ramification points of index e = 2) and a sphere with six +1/3 at N = 3 (genus 4, six
// points of e = 3).
Scene torus_pair() { return bcs_test::realize_scene("torus", 1200, 2, {{10, 1}, {300, -1}}); }
Scene sphere_thirds() { return bcs_test::realize_scene("icosphere", 1280, 3, {{0, 1}, {5, 1}, {20, 1}, {40, 1}, {60, 1}, {100, 1}}); }

std::vector<int> faces_of(const std::vector<MorphPart>& part, MorphPart which) {
  std::vector<int> out;
  for (size_t f = 0; f < part.size(); ++f)
    if (part[f] == which) out.push_back(static_cast<int>(f));
  return out;
}

// The parameters that choose point v and leave everything else automatic.
RamificationInflationParams at(int v) {
  RamificationInflationParams p;
  p.vertex = v;
  return p;
}

// Pairs of crossing faces with one face in `a` and the other in `b`.
int crossings(const std::vector<Vec3>& x, const SurfaceMesh& m, const std::vector<MorphPart>& part, MorphPart a, MorphPart b) {
  int n = 0;
  for (const auto& [f, g] : self_intersecting_pairs(x, m.triangles()))
    n += (part[f] == a && part[g] == b) || (part[f] == b && part[g] == a);
  return n;
}

// The morph's contract, and at t = 1 R on the hemisphere with its point at the pole.
void expect_inflation_contract(const VerifiedCover& c, const RamificationInflation& inf) {
  bcs_test::expect_morph_contract(c, inf);
  const std::vector<Vec3> x = inf.positions(1);
  const double r = inf.hemisphere_radius();
  double worst = 0;
  for (int v : inf.region().vertex) worst = std::max(worst, hemisphere_distance(inf.frame(), r, x[v]));
  EXPECT_LT(worst, 1e-12 * r);
  EXPECT_LT((x[inf.vertex()] - inf.frame().centre - r * inf.frame().axis).norm(), 1e-12 * r);
}

// Each ramification point of both scenes, inflated with the automatic values.
void for_default_points(const std::function<void(const VerifiedCover&, const RamificationInflation&)>& check) {
  for (const Scene& s : {torus_pair(), sphere_thirds()}) {
    const VerifiedCover& c = s.cover();
    for (int p : ramification_points(c.cover)) {
      SCOPED_TRACE("N = " + std::to_string(c.cover.N) + ", point " + std::to_string(p));
      const RamificationInflation inf(c.cover, c.safe.mesh, c.cover.mesh.positions(), at(p));
      check(c, inf);
    }
  }
}

}  // namespace

TEST(AnimateRamification, FramesAreManifoldFixedStaysAndTheTargetIsReached) {
  for_default_points([](const VerifiedCover& c, const RamificationInflation& inf) {
    ASSERT_TRUE(inf.ready());
    EXPECT_GT(inf.num_transition(), 0);
    expect_inflation_contract(c, inf);
  });
}

TEST(AnimateRamification, TheHemisphereIsEmbeddedAndCarriesTheLiftedIndexAtItsPole) {
  for_default_points([](const VerifiedCover& c, const RamificationInflation& inf) {
    const int N = c.cover.N, p = inf.vertex();
    const std::vector<Vec3> x = inf.positions(1);
    // No two faces of R cross, and every one faces outwards.
    EXPECT_EQ(crossings(x, c.cover.mesh, inf.face_parts(), MorphPart::region, MorphPart::region), 0);
    for (int f : inf.region().face) {
      const auto& t = c.cover.mesh.triangle(f);
      const Vec3 n = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]), m = (x[t[0]] + x[t[1]] + x[t[2]]) / 3;
      EXPECT_GT(n.dot(m - inf.frame().centre), 0) << f;
    }
    // The lifted field pushed forward onto the inflated cover: index (k - N) / gcd + 1 at
    // the pole (N I - (N - 1) for first order), 0 elsewhere on the hemisphere.
    int k = 0;
    for (const Ramification& ram : c.cover.ramification)
      if (ram.base_vertex == c.cover.base_vertex[p]) k = ram.k;
    SurfaceMesh realized = c.cover.mesh;
    realized.positions() = x;
    const std::vector<int> index = realized_lifted_indices(c.cover, c.safe.mesh, c.safe.field, realized);
    EXPECT_EQ(index[p], (k - N) / std::gcd(k, N) + 1);
    for (size_t i = 0; i < inf.region().vertex.size(); ++i) {
      const int v = inf.region().vertex[i];
      if (v != p && !inf.region().mesh.is_boundary_vertex(static_cast<int>(i))) EXPECT_EQ(index[v], 0) << v;
    }
  });
}

// What is checked of the automatic choice, on both scenes and every point: R is a disk round
// p that holds p's whole star and no other lift of a singular vertex; H has R's area (in the
// cover's metric); H's axis is the base's normal side at p (the rest pose is the colocated
// cover); and at t = 1 no face of H crosses a fixed face.
TEST(AnimateRamification, DefaultsAreSensibleOnATorusPairAndOnASphereWithThirds) {
  for_default_points([](const VerifiedCover& c, const RamificationInflation& inf) {
    const double rho = bounds_of(c.safe.mesh.positions()).radius;
    const int p = inf.vertex();
    const RamificationInflationParams r = inf.resolved().ramification;
    ASSERT_TRUE(r.size && r.transition && r.radius && r.centre && r.axis);
    EXPECT_EQ(*r.transition, *r.size);
    EXPECT_LE(*r.size, 0.5);
    const SurfaceMesh& R = inf.region().mesh;
    EXPECT_EQ(region_shape_problem(R, 1, 1), "");
    for (int h : c.cover.mesh.outgoing_halfedges(p)) {
      const int local = inf.region().local[c.cover.mesh.head(h)];
      ASSERT_GE(local, 0);
      EXPECT_FALSE(R.is_boundary_vertex(local));  // a second ring at least
    }
    for (int q : ramification_points(c.cover)) EXPECT_TRUE(q == p || inf.region().local[q] < 0);
    double area = 0;
    for (int f = 0; f < R.num_faces(); ++f) area += face_area(R, f);
    EXPECT_NEAR(2 * std::numbers::pi * std::pow(*r.radius * rho, 2), area, 1e-12 * area);
    const Vec3 base_normal = vertex_normals(c.safe.mesh)[c.cover.base_vertex[p]];
    EXPECT_GT(Vec3((*r.axis)[0], (*r.axis)[1], (*r.axis)[2]).dot(base_normal), 0.95);
    EXPECT_EQ(crossings(inf.positions(1), c.cover.mesh, inf.face_parts(), MorphPart::region, MorphPart::fixed), 0);
  });
}

TEST(AnimateRamification, OnlyRamificationPointsAndGoodValuesAreAccepted) {
  const Scene s = torus_pair();
  const VerifiedCover& c = s.cover();
  const std::vector<Vec3>& rest = c.cover.mesh.positions();
  const std::vector<int> points = ramification_points(c.cover);
  ASSERT_EQ(points.size(), 2u);
  const std::string which = std::to_string(points[0]) + ", " + std::to_string(points[1]);
  const auto refused = [&](RamificationInflationParams p) {
    return bcs_test::cover_error_of([&] { RamificationInflation(c.cover, c.safe.mesh, rest, p); });
  };
  EXPECT_EQ(refused(at(0)), "cover vertex 0 is not a ramification point: choose one of the cover vertices " + which +
                              " (the lifts with ramification index > 1)");
  EXPECT_EQ(refused(at(-3)), "cover vertex -3 does not exist: choose one of the cover vertices " + which +
                               " (the lifts with ramification index > 1)");
  RamificationInflationParams p = at(points[0]);
  p.size = 3;
  const RamificationInflation automatic(c.cover, c.safe.mesh, rest, at(points[0]));
  const std::string size = short_number(*automatic.resolved().ramification.size);
  EXPECT_EQ(refused(p).substr(0, 60), "the neighbourhood of size 3 radii round cover vertex " + std::to_string(points[0]) + " is");
  EXPECT_NE(refused(p).find("choose a smaller size (the automatic one is " + size + " radii)"), std::string::npos) << refused(p);
  p.size = 0.001;
  EXPECT_NE(refused(p).find("is not a disk round it (it has no face): choose a size of at least"), std::string::npos) << refused(p);
  p.size = -1;
  EXPECT_EQ(refused(p), "the inflation size -1 is not a finite number > 0");
  p.size = NAN;
  EXPECT_EQ(refused(p), "the inflation size nan is not a finite number > 0");
  p.size.reset();
  p.transition = -0.1;
  EXPECT_EQ(refused(p), "the transition width -0.1 is not a finite number >= 0");
  p.transition.reset();
  p.radius = 0;
  EXPECT_EQ(refused(p), "the hemisphere radius 0 is not a finite number > 0");
  p.radius.reset();
  p.axis = {0, 0, 0};
  EXPECT_EQ(refused(p), "the hemisphere axis is the zero vector: give a direction");
  p.axis.reset();
  p.centre = {0, INFINITY, 0};
  EXPECT_EQ(refused(p), "the hemisphere centre has a coordinate that is not a finite number");
  p.centre.reset();
  EXPECT_EQ(bcs_test::cover_error_of([&] { automatic.positions(1.5); }), "the animation time t = 1.5 is not between 0 and 1");
  EXPECT_EQ(bcs_test::cover_error_of([&] { automatic.positions(NAN); }), "the animation time t = nan is not between 0 and 1");
  // A cover without ramification points: a torus with no singularity gives two tori.
  const Scene plain = bcs_test::realize_scene("torus", 600, 2, {});
  EXPECT_EQ(bcs_test::cover_error_of([&] { RamificationInflation(plain.cover().cover, plain.cover().safe.mesh, plain.cover().cover.mesh.positions(), at(0)); }),
            "this cover has no ramification point (no singular base vertex has ramification index > 1): there is nothing to inflate");
}

TEST(AnimateRamification, ATransitionOfZeroMovesROnItsOwn) {
  const Scene s = sphere_thirds();
  const VerifiedCover& c = s.cover();
  RamificationInflationParams p = at(ramification_points(c.cover)[0]);
  p.transition = 0;
  const RamificationInflation inf(c.cover, c.safe.mesh, c.cover.mesh.positions(), p);
  EXPECT_EQ(inf.num_transition(), 0);
  // The faces joining R to the rest are the transition faces: each has a vertex of each part.
  const std::vector<int> joining = faces_of(inf.face_parts(), MorphPart::transition);
  EXPECT_FALSE(joining.empty());
  for (int f : joining) {
    int region = 0, fixed = 0;
    for (int v : c.cover.mesh.triangle(f)) {
      region += inf.vertex_parts()[v] == MorphPart::region;
      fixed += inf.vertex_parts()[v] == MorphPart::fixed;
    }
    EXPECT_TRUE(region > 0 && fixed > 0) << f;
  }
  expect_inflation_contract(c, inf);
}

// New target values are one back-substitution on the same factorisations and give what a
// fresh inflation gives; a new size or transition is not a retarget. A new rest pose (here
// the Laplacian connection's) is also just a back-substitution, and t = 0 is that pose.
TEST(AnimateRamification, RetargetAndNewRestPosesMatchFreshInflations) {
  const Scene s = torus_pair();
  const VerifiedCover& c = s.cover();
  InflationParams p;
  p.kind = InflationKind::ramification;
  p.ramification.vertex = ramification_points(c.cover)[1];
  RamificationInflation inf(c.cover, c.safe.mesh, c.cover.mesh.positions(), p.ramification);
  p.ramification.radius = 0.2;
  p.ramification.spin_deg = 40;
  p.ramification.axis = {0, 0, 1};
  EXPECT_TRUE(inf.retarget(p));
  const RamificationInflation fresh(c.cover, c.safe.mesh, c.cover.mesh.positions(), p.ramification);
  const std::vector<Vec3> a = inf.positions(0.6), b = fresh.positions(0.6);
  for (size_t v = 0; v < a.size(); ++v) ASSERT_LT((a[v] - b[v]).norm(), 1e-12) << v;
  EXPECT_EQ(*inf.resolved().ramification.radius, 0.2);
  InflationParams bad = p;
  bad.ramification.radius = -1;
  EXPECT_EQ(bcs_test::cover_error_of([&] { inf.retarget(bad); }), "the hemisphere radius -1 is not a finite number > 0");
  EXPECT_EQ(inf.positions(0.6), a);  // unchanged by the refused retarget
  InflationParams other = p;
  other.ramification.size = 0.2;
  EXPECT_FALSE(inf.retarget(other));
  other = p;
  other.ramification.transition = 0.05;
  EXPECT_FALSE(inf.retarget(other));

  const std::vector<Vec3> laplacian =
      laplacian_realization(c.cover, c.safe.mesh, layer_placement(c.safe.mesh, 2, {}), kDefaultConnectionThreshold).positions;
  inf.set_rest(laplacian);
  EXPECT_EQ(inf.positions(0), laplacian);
  const RamificationInflation on_laplacian(c.cover, c.safe.mesh, laplacian, p.ramification);
  const std::vector<Vec3> d = inf.positions(1), e = on_laplacian.positions(1);
  for (size_t v = 0; v < d.size(); ++v) ASSERT_LT((d[v] - e[v]).norm(), 1e-12) << v;
  expect_inflation_contract(c, on_laplacian);
}

TEST(AnimateRamification, SteppedPreparationEqualsOneShot) {
  const Scene s = sphere_thirds();
  const VerifiedCover& c = s.cover();
  const RamificationInflationParams p = at(ramification_points(c.cover)[2]);
  const RamificationInflation now(c.cover, c.safe.mesh, c.cover.mesh.positions(), p);
  RamificationInflation steps(c.cover, c.safe.mesh, c.cover.mesh.positions(), p, Factorise::in_steps);
  EXPECT_FALSE(steps.ready());
  EXPECT_THROW(steps.positions(0.5), InternalError);
  double progress = -1;
  while (!steps.prepare(0)) {
    EXPECT_GE(steps.prepare_progress(), progress);
    progress = steps.prepare_progress();
  }
  EXPECT_EQ(steps.prepare_progress(), 1);
  EXPECT_EQ(steps.positions(0.5), now.positions(0.5));
  // make_inflation builds the same from the scene's data.
  InflationParams q;
  q.kind = InflationKind::ramification;
  q.ramification = p;
  const std::unique_ptr<Inflation> made = make_inflation(c.cover, c.safe.mesh, c.cover.mesh.positions(), q, {});
  EXPECT_EQ(made->positions(0.5), now.positions(0.5));
  q.kind = InflationKind::none;
  EXPECT_EQ(bcs_test::cover_error_of([&] { make_inflation(c.cover, c.safe.mesh, c.cover.mesh.positions(), q, {}); }),
            "no inflation is chosen: pick a ramification point or a handle loop");
}
