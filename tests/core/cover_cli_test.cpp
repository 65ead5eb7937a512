// Runs the native `bcs cover` and `bcs verify` (files named *_cli_test.cpp are not built for wasm).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/core/cli_runner.h"

using bcs_test::bcs;
using bcs_test::data;
using bcs_test::scratch;
using bcs_test::slurp;

namespace {
std::string tmp(const std::string& name) { return (scratch() / name).string(); }
}  // namespace

TEST(CoverCli, TorusFourFoldReportAndVerify) {
  auto r = bcs("cover " + data("genus1_torus.obj") + " --n 4 --singularities 0:1,50:-1 --out " + tmp("c.obj") +
               " --map " + tmp("c.map") + " --base-out " + tmp("b.obj") + " --field-out " + tmp("f.rosy") +
               " --cut-graph " + tmp("cg.txt") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"schema", "N", "chi_base", "chi_cover", "components", "genus", "components_genus", "handles",
                          "handles_formula", "ramification", "riemann_hurwitz", "generators", "cut_edges",
                          "essential_cut_edges", "refined_faces_added", "timings_ms"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["N"], 4);
  EXPECT_EQ(j["chi_base"], 0);
  EXPECT_EQ(j["chi_cover"], -6);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["genus"], 4);
  EXPECT_EQ(j["handles"], 4);
  EXPECT_EQ(j["handles_formula"], 4);
  EXPECT_EQ(j["riemann_hurwitz"]["lhs"], -6);
  EXPECT_EQ(j["riemann_hurwitz"]["rhs"], -6);
  EXPECT_TRUE(j["riemann_hurwitz"]["holds"]);
  ASSERT_EQ(j["ramification"].size(), 2u);
  for (const auto& ram : j["ramification"]) {
    EXPECT_EQ(ram["preimages"], 1);
    EXPECT_EQ(ram["e"], 4);
    const int k = ram["k"];
    EXPECT_EQ(ram["expected_lifted_index"], k == 1 ? -2 : -4);
    EXPECT_EQ(ram["lifted_index"], nlohmann::json::array({k == 1 ? -2 : -4}));
  }
  EXPECT_EQ(j["generators"].size(), 2u);
  for (const char* t : {"construction", "verification", "output"}) EXPECT_TRUE(j["timings_ms"].contains(t)) << t;
  // The cut-graph file lists every cut edge, the essential ones flagged.
  std::ifstream cg(tmp("cg.txt"));
  int u, w, gap, ess, lines = 0, essential = 0;
  while (cg >> u >> w >> gap >> ess) {
    ++lines;
    essential += ess;
    EXPECT_EQ(ess, gap != 0 ? 1 : 0);
  }
  EXPECT_EQ(lines, j["cut_edges"]);
  EXPECT_EQ(essential, j["essential_cut_edges"]);

  auto v = bcs("verify " + tmp("b.obj") + " " + tmp("f.rosy") + " " + tmp("c.obj") + " " + tmp("c.map") + " --json");
  ASSERT_EQ(v.status, 0) << v.out << v.err;
  const auto jv = nlohmann::json::parse(v.out);
  EXPECT_TRUE(jv["ok"]);
  EXPECT_EQ(jv["chi_cover"], -6);
  EXPECT_EQ(jv["genus"], 4);

  // A map with one direction changed is rejected, with the reason.
  std::string map = slurp(tmp("c.map"));
  const size_t line2 = map.find('\n') + 1, end2 = map.find('\n', line2);
  std::string f0 = map.substr(line2, end2 - line2);  // "f 0 L D"
  const char d = f0.back();
  f0.back() = d == '3' ? '0' : static_cast<char>(d + 1);
  map.replace(line2, end2 - line2, f0);
  std::ofstream(tmp("bad.map")) << map;
  auto bad = bcs("verify " + tmp("b.obj") + " " + tmp("f.rosy") + " " + tmp("c.obj") + " " + tmp("bad.map"));
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("FAIL: "), std::string::npos) << bad.out;
}

TEST(CoverCli, HigherOrderSingularitiesGiveTwoTori) {
  auto p = bcs("primitive icosphere --faces 1280 --out " + tmp("s.obj"));
  ASSERT_EQ(p.status, 0) << p.err;
  auto r = bcs("cover " + tmp("s.obj") + " --n 4 --singularities 0:2,100:2,200:2,300:2 --out " + tmp("s4.ply") +
               " --map " + tmp("s4.map") + " --base-out " + tmp("sb.obj") + " --field-out " + tmp("sf.rosy") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["chi_cover"], 0);
  EXPECT_EQ(j["components"], 2);
  EXPECT_TRUE(j["genus"].is_null());
  EXPECT_EQ(j["components_genus"], nlohmann::json::array({1, 1}));
  EXPECT_TRUE(j["handles_formula"].is_null());
  for (const auto& ram : j["ramification"]) {
    EXPECT_EQ(ram["preimages"], 2);
    EXPECT_EQ(ram["e"], 2);
    EXPECT_EQ(ram["lifted_index"], nlohmann::json::array({0, 0}));  // (2 - 4)/2 + 1
  }
  auto v = bcs("verify " + tmp("sb.obj") + " " + tmp("sf.rosy") + " " + tmp("s4.ply") + " " + tmp("s4.map"));
  EXPECT_EQ(v.status, 0) << v.out << v.err;
}

TEST(CoverCli, RefusalsAreOneLine) {
  auto big = bcs("cover " + data("genus1_torus.obj") + " --n 1000 --smoothest --out " + tmp("x.obj") + " --max-memory 10");
  EXPECT_EQ(big.status, 1);
  EXPECT_NE(big.err.find("MB"), std::string::npos) << big.err;
  EXPECT_NE(big.err.find("--max-memory"), std::string::npos) << big.err;
  EXPECT_EQ(std::count(big.err.begin(), big.err.end(), '\n'), 1);

  // Vertices 0 and 1 share an edge in this mesh (its first face is `f 13 2 1`, 1-based).
  auto adj = bcs("cover " + data("genus1_torus.obj") + " --n 2 --singularities 0:1,1:-1 --out " + tmp("y.obj") +
                 " --no-refine");
  EXPECT_EQ(adj.status, 1);
  EXPECT_NE(adj.err.find("multi-edges"), std::string::npos) << adj.err;
  auto split = bcs("cover " + data("genus1_torus.obj") + " --n 2 --singularities 0:1,1:-1 --out " + tmp("y.obj") + " --json");
  ASSERT_EQ(split.status, 0) << split.err;
  EXPECT_GE(nlohmann::json::parse(split.out)["refined_faces_added"].get<int>(), 2);

  auto layers = bcs("cover " + data("genus1_torus.obj") + " --n 2 --smoothest --out " + tmp("z.obj") + " --layers sideways");
  EXPECT_EQ(layers.status, 1);
  EXPECT_NE(layers.err.find("colocated or stacked"), std::string::npos);
  // A realization mode the cover command does not compute yet is refused like a typo.
  auto laplacian = bcs("cover " + data("genus1_torus.obj") + " --n 2 --smoothest --out " + tmp("z.obj") + " --realization laplacian");
  EXPECT_EQ(laplacian.status, 1);
  EXPECT_NE(laplacian.err.find("--realization must be colocated or stacked, got 'laplacian'"), std::string::npos) << laplacian.err;
  auto noout = bcs("cover " + data("genus1_torus.obj") + " --n 2 --smoothest");
  EXPECT_EQ(noout.status, 1);
  EXPECT_NE(noout.err.find("--out"), std::string::npos);
}

TEST(CoverCli, StackedGlbForViewers) {
  auto r = bcs("cover " + data("genus1_torus.obj") + " --n 3 --singularities 0:1,50:-1 --layers stacked --out " +
               tmp("v.glb"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(slurp(tmp("v.glb")).size(), 1000u);
  // --layers is the older name of --realization: the same file either way.
  auto again = bcs("cover " + data("genus1_torus.obj") + " --n 3 --singularities 0:1,50:-1 --realization stacked --out " +
                   tmp("w.glb"));
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(slurp(tmp("w.glb")), slurp(tmp("v.glb")));
  auto colocated = bcs("cover " + data("genus1_torus.obj") + " --n 3 --singularities 0:1,50:-1 --out " + tmp("c.glb"));
  ASSERT_EQ(colocated.status, 0) << colocated.err;
  EXPECT_NE(slurp(tmp("c.glb")), slurp(tmp("v.glb")));
}
