#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/scene/base64.h"
#include "core/scene/scene.h"

#include <fstream>
#include <sstream>

using namespace bcs;

TEST(Scene, DefaultSceneIsAVerifiedGenusTwoCoverOfTheTorus) {
  Scene s;
  EXPECT_EQ(s.params().N, 2);
  EXPECT_EQ(s.mesh().base.euler_characteristic(), 0);
  const CoverReport& r = s.cover().report;
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.chi_cover, -2);  // sanity table: torus, N = 2, (+1, -1)
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 2);
  EXPECT_TRUE(r.riemann_hurwitz_holds);
}

TEST(Scene, EditsUndoRedoAndFailedEditsKeepTheScene) {
  Scene s;
  const int mesh_rev = s.mesh_revision();
  const auto before = s.params().singularities;
  s.set_n(4);
  EXPECT_EQ(s.params().N, 4);
  // Changing N keeps the indices (+-1/2 become k = +-2 of N = 4): chi = 0 - 2 (4 - gcd(2, 4)).
  EXPECT_EQ(s.params().singularities[0].k * s.params().singularities[1].k, -4);
  EXPECT_EQ(s.cover().report.chi_cover, -4);
  EXPECT_EQ(s.mesh_revision(), mesh_rev);    // the mesh was not reloaded
  const int v = s.params().singularities[0].vertex;
  s.move_singularity(v, s.mesh().base.head(s.mesh().base.vertex_halfedge(v)));
  EXPECT_EQ(s.cover().report.chi_cover, -4);
  const auto params = s.params();
  const int rev = s.revision();
  EXPECT_THROW(s.move_singularity(99999, 3), FieldError);
  EXPECT_THROW(s.set_holonomy(7, 1), FieldError);
  EXPECT_THROW(s.edit([](SceneParams& p) { p.singularities.push_back({5, 3}); }), FieldError);  // wrong sum
  EXPECT_EQ(s.revision(), rev);
  EXPECT_EQ(s.params().singularities, params.singularities);
  ASSERT_TRUE(s.undo());  // the move
  ASSERT_TRUE(s.undo());  // N 4 -> 2
  EXPECT_EQ(s.params().N, 2);
  EXPECT_EQ(s.params().singularities, before);
  EXPECT_FALSE(s.undo());
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.params().N, 4);
}

TEST(Scene, JsonRoundTripAndBadJson) {
  Scene s;
  s.set_n(3);
  s.add_pair(10, 500);
  s.set_holonomy(0, 1);
  const std::string json = scene_to_json(s.params());
  Scene t(scene_from_json(json));
  EXPECT_EQ(t.params().N, 3);
  EXPECT_EQ(t.params().singularities, s.params().singularities);
  EXPECT_EQ(t.cover().report.chi_cover, s.cover().report.chi_cover);
  EXPECT_EQ(t.field().analysis.holonomy, s.field().analysis.holonomy);
  EXPECT_EQ(scene_to_json(t.params()), json);
  for (const char* bad : {"", "{", "[]", "{\"schema\":2}", "{\"schema\":1}",
                          "{\"schema\":1,\"mesh\":{\"kind\":\"x\",\"name\":\"y\"},\"N\":2,\"field\":{}}",
                          "{\"schema\":1,\"mesh\":{\"kind\":\"primitive\",\"name\":\"torus\",\"faces\":100},\"N\":0,\"field\":{}}"}) {
    EXPECT_THROW(scene_from_json(bad), Error) << bad;
  }
}

TEST(Scene, UserFileMeshAndSmoothestMode) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  SceneParams p;
  p.mesh = {"file", "tet.obj", 0, std::make_shared<const std::string>(obj)};
  p.N = 1;
  p.field_mode = "smoothest";
  Scene s(p);
  EXPECT_EQ(s.field().analysis.sum_k, 2);
  EXPECT_TRUE(s.cover().report.ok());
  s.set_field_mode("prescribed");  // continues from the measured singularities
  EXPECT_EQ(s.params().singularities, s.field().analysis.singularities);
  // A broken file is refused and the scene stays.
  EXPECT_THROW(s.edit([](SceneParams& q) { q.mesh = {"file", "x.obj", 0, std::make_shared<const std::string>("v 0 0\n")}; }), Error);
  EXPECT_EQ(s.params().mesh.name, "tet.obj");
}

TEST(Scene, BinaryMeshFileSurvivesTheSceneJson) {
  std::ifstream f(std::string(BCS_TEST_DATA_DIR) + "/genus1_bob_small.ply", std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  SceneParams p;
  p.mesh = {"file", "bob.ply", 0, std::make_shared<const std::string>(ss.str())};
  p.N = 2;
  p.singularities = {{3, 1}, {100, -1}};
  Scene s(p);
  const std::string json = scene_to_json(s.params());
  const SceneParams back = scene_from_json(json);
  ASSERT_TRUE(back.mesh.data);
  EXPECT_EQ(*back.mesh.data, ss.str());
  Scene t(back);
  EXPECT_EQ(t.cover().report.chi_cover, s.cover().report.chi_cover);
  EXPECT_EQ(base64_decode(base64_encode("ab")), "ab");
  EXPECT_EQ(base64_encode("abc"), "YWJj");
  EXPECT_EQ(base64_encode("a"), "YQ==");
  EXPECT_THROW(base64_decode("YQ="), Error);
  EXPECT_THROW(base64_decode("Y*=="), Error);
}
