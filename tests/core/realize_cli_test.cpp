// `bcs cover --realize MODE` writes the realized positions with the cover's faces, the map
// and (tubes) the refined base, and --json's realization block is what the written mesh
// measures when read back (files named *_cli_test.cpp are not built for wasm).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/mesh/io/mesh_io.h"
#include "core/mesh/topology.h"
#include "core/realize/realization_presets.h"
#include "core/realize/self_intersections.h"
#include "tests/core/cli_runner.h"

using bcs_test::data;
using bcs_test::scratch;
using bcs_test::slurp;

namespace {

bcs_test::CliRun cli(const std::string& args) { return bcs_test::bcs(args); }
std::string tmp(const std::string& name) { return (scratch() / name).string(); }

bcs::SurfaceMesh read_back(const std::string& path) { return bcs::SurfaceMesh::from_soup(bcs::read_mesh(path)); }

// The realization block against the file: chi, components and genus from its own
// connectivity, the self-intersections counted on its positions.
void expect_block_measures(const nlohmann::json& block, const bcs::SurfaceMesh& m) {
  EXPECT_EQ(block["chi"], m.num_vertices() - m.num_edges() + m.num_faces());
  const std::vector<bcs::ComponentTopology> parts = bcs::component_topology(m);
  EXPECT_EQ(block["components"], static_cast<int>(parts.size()));
  if (parts.size() == 1) EXPECT_EQ(block["genus"], parts[0].genus);
  EXPECT_EQ(block["self_intersections"], bcs::count_self_intersections(m));
}

// The `bcsmap N F_base V_base F_cover V_cover` header.
std::vector<int> map_header(const std::string& path) {
  std::ifstream f(path);
  std::string tag;
  std::vector<int> h(5);
  f >> tag >> h[0] >> h[1] >> h[2] >> h[3] >> h[4];
  EXPECT_EQ(tag, "bcsmap");
  return h;
}

}  // namespace

TEST(RealizeCli, LaplacianWritesTheCoverWithRealizedPositionsAndMeasuresIt) {
  const std::string common = "cover " + data("genus1_torus.obj") + " --n 3 --singularities 0:1,50:-1 --json";
  auto plain = cli(common + " --out " + tmp("c.obj"));
  ASSERT_EQ(plain.status, 0) << plain.err;
  auto r = cli(common + " --realize laplacian --out " + tmp("l.obj") + " --map " + tmp("l.map") + " --base-out " + tmp("lb.obj"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out), jp = nlohmann::json::parse(plain.out);
  ASSERT_TRUE(j.contains("realization"));
  EXPECT_FALSE(jp.contains("realization"));  // only asked for
  EXPECT_EQ(j["realization"]["mode"], "laplacian");
  EXPECT_EQ(j["realization"]["chi"], j["chi_cover"]);
  EXPECT_EQ(j["realization"]["genus"], j["genus"]);
  EXPECT_EQ(j["cover_faces"], jp["cover_faces"]);  // the same cover, other positions
  const bcs::SurfaceMesh colocated = read_back(tmp("c.obj")), realized = read_back(tmp("l.obj"));
  EXPECT_EQ(realized.triangles(), colocated.triangles());
  EXPECT_NE(realized.positions(), colocated.positions());
  expect_block_measures(j["realization"], realized);
  EXPECT_GT(j["realization"]["self_intersections"].get<long long>(), 0);  // the layers pass each other along the cut
  EXPECT_TRUE(j["timings_ms"].contains("realization"));
  const std::vector<int> h = map_header(tmp("l.map"));
  EXPECT_EQ(h[0], 3);
  EXPECT_EQ(h[3], realized.num_faces());
  EXPECT_EQ(h[4], realized.num_vertices());
  EXPECT_EQ(h[1], read_back(tmp("lb.obj")).num_faces());
}

TEST(RealizeCli, TubesWriteTheRefinedBaseAndTheirCoverWithoutCrossings) {
  ASSERT_EQ(cli("primitive icosphere --faces 1280 --out " + tmp("s.obj")).status, 0);
  // Figure 10's sphere with four +1/2 singularities, at the preset's vertices.
  const bcs::RealizationPreset& p = bcs::realization_preset("sphere-4");
  std::string spec;
  for (const bcs::Singularity& s : bcs::preset_singularities(p, read_back(tmp("s.obj"))))
    spec += (spec.empty() ? "" : ",") + std::to_string(s.vertex) + ":" + std::to_string(s.k);
  auto r = cli("cover " + tmp("s.obj") + " --n 2 --singularities " + spec + " --realize tubes --out " + tmp("t.obj") +
               " --map " + tmp("t.map") + " --base-out " + tmp("tb.obj") + " --field-out " + tmp("tf.rosy") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["realization"]["mode"], "tubes");
  EXPECT_EQ(j["realization"]["genus"], p.genus);
  EXPECT_EQ(j["genus"], p.genus);
  const bcs::SurfaceMesh realized = read_back(tmp("t.obj")), base = read_back(tmp("tb.obj"));
  expect_block_measures(j["realization"], realized);
  EXPECT_EQ(j["realization"]["self_intersections"], 0);
  // The refined base, the map and the report all describe the written cover.
  EXPECT_GT(base.num_faces(), 1280);
  EXPECT_EQ(j["base_faces"], base.num_faces());
  EXPECT_EQ(realized.num_faces(), 2 * base.num_faces());
  EXPECT_EQ(j["cover_faces"], realized.num_faces());
  const std::vector<int> h = map_header(tmp("t.map"));
  EXPECT_EQ(h[1], base.num_faces());
  EXPECT_EQ(h[2], base.num_vertices());
  EXPECT_EQ(h[3], realized.num_faces());
  // The file set is a cover `bcs verify` reads: its structure holds on the refined base.
  auto v = cli("verify " + tmp("tb.obj") + " " + tmp("tf.rosy") + " " + tmp("t.obj") + " " + tmp("t.map") + " --json");
  const auto jv = nlohmann::json::parse(v.out);
  for (const char* check : {"closed", "orientable", "manifold", "covering_map"}) EXPECT_TRUE(jv["checks"][check]) << check;
  EXPECT_EQ(jv["chi_cover"], j["chi_cover"]);
}

TEST(RealizeCli, RefusalsAndOptionClashesAreOneLine) {
  const std::string common = "cover " + data("genus1_torus.obj") + " --n 2 --singularities 0:1,50:-1 --out " + tmp("x.obj");
  auto bad = cli(common + " --realize exploded");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("--realize must be colocated, stacked, laplacian or tubes, got 'exploded'"), std::string::npos) << bad.err;
  auto both = cli(common + " --realize stacked --realization stacked");
  EXPECT_EQ(both.status, 1);
  EXPECT_NE(both.err.find("give --realize or --realization, not both"), std::string::npos) << both.err;
  // Higher-order singularities: the tubes name the realizations that show them.
  ASSERT_EQ(cli("primitive icosphere --faces 320 --out " + tmp("s320.obj")).status, 0);
  auto hi = cli("cover " + tmp("s320.obj") + " --n 4 --singularities 0:2,1:2,2:2,3:2 --realize tubes --out " + tmp("y.obj"));
  EXPECT_EQ(hi.status, 1);
  EXPECT_NE(hi.err.find("first-order singularities only"), std::string::npos) << hi.err;
  EXPECT_NE(hi.err.find("use the laplacian, stacked or colocated realization"), std::string::npos) << hi.err;
  EXPECT_EQ(std::count(hi.err.begin(), hi.err.end(), '\n'), 1);
}
