// The native `bcs info` and `bcs primitive` commands, run as a user would (BCS_CLI_PATH).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int status;
  std::string out, err;
};

fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("bcs_info_cli_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

CliRun bcs(const std::string& args) {
  const fs::path out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
  const std::string cmd = std::string("'") + BCS_CLI_PATH + "' " + args + " >'" + out.string() + "' 2>'" +
                          err.string() + "'";
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

std::string data(const std::string& name) { return "'" + std::string(BCS_TEST_DATA_DIR) + "/" + name + "'"; }

}  // namespace

TEST(InfoCli, JsonForAClosedMesh) {
  const CliRun r = bcs("info " + data("genus1_torus.obj") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("schema"), 1);
  EXPECT_EQ(j.at("V"), 576);
  EXPECT_EQ(j.at("F"), 1152);
  EXPECT_EQ(j.at("E"), 1728);
  EXPECT_EQ(j.at("chi"), 0);
  EXPECT_EQ(j.at("genus"), 1);
  EXPECT_EQ(j.at("components"), 1);
  EXPECT_EQ(j.at("boundary_loops"), 0);
  EXPECT_EQ(j.at("nonmanifold_edges"), 0);
  EXPECT_EQ(j.at("nonmanifold_vertices"), 0);
  EXPECT_EQ(j.at("orientable"), true);
}

TEST(InfoCli, BrokenButReadableMeshesExitZeroAndSaySo) {
  CliRun r = bcs("info " + data("bad_nonmanifold_edges_triple_vierbein.obj") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("nonmanifold_edges"), 20);
  EXPECT_TRUE(j.at("genus").is_null());
  r = bcs("info " + data("bad_nonorientable_moebius.obj") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("orientable"), false);
  EXPECT_EQ(j.at("boundary_loops"), 1);
  r = bcs("info " + data("bad_nonmanifold_vertex_hourglass_ico.obj"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("1 non-manifold vertex (pinch points"), std::string::npos) << r.out;
}

TEST(InfoCli, UnreadableFilesExitNonZeroWithOneLine) {
  const fs::path empty = scratch() / "empty.obj";
  std::ofstream(empty).close();
  const fs::path garbage = scratch() / "garbage.ply";
  std::ofstream(garbage) << "\x01\x02 not a ply at all\n";
  for (const std::string& arg : {"'" + empty.string() + "'", "'" + garbage.string() + "'",
                                 std::string("'/nonexistent/mesh.off'")}) {
    const CliRun r = bcs("info " + arg);
    EXPECT_NE(r.status, 0) << arg;
    EXPECT_TRUE(r.out.empty()) << r.out;
    ASSERT_FALSE(r.err.empty()) << arg;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_EQ(r.err.rfind("bcs: ", 0), 0u) << r.err;
  }
  EXPECT_NE(bcs("info " + std::string("'") + empty.string() + "'").err.find("empty"), std::string::npos);
  EXPECT_NE(bcs("info " + data("genus0_tet.obj") + " --no-such-option").status, 0);
  EXPECT_NE(bcs("info").status, 0);
}

TEST(InfoCli, ReportFileHoldsTheSameObject) {
  const fs::path report = scratch() / "report.json";
  const CliRun r = bcs("info " + data("genus2_eight.off") + " --json --report '" + report.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out), nlohmann::json::parse(slurp(report)));
  EXPECT_EQ(nlohmann::json::parse(slurp(report)).at("genus"), 2);
}

TEST(InfoCli, FillHolesAndWriteTheRepairedMesh) {
  const fs::path fixed = scratch() / "fixed.obj";
  CliRun r = bcs("info " + data("open_chipped-torus.obj") + " --orient --fill-holes --out '" + fixed.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("fill-holes: closed 1 boundary loop (20 edges)"), std::string::npos) << r.out;
  r = bcs("info '" + fixed.string() + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("genus"), 1);
  EXPECT_EQ(j.at("V"), 561);  // 560 kept in order, one centre appended
}

TEST(InfoCli, GltfBoxIsAClosedCubeAfterWelding) {
  const CliRun r = bcs("info " + data("genus0_box_khronos.gltf") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("V"), 8);
  EXPECT_EQ(j.at("genus"), 0);
}

TEST(InfoCli, HelpExplainsEveryOption) {
  const CliRun info = bcs("info --help");
  EXPECT_EQ(info.status, 0);
  for (const char* opt : {"--json", "--report", "--out", "--weld", "--weld-tolerance", "--orient", "--fill-holes",
                          "--remove-degenerate", "--drop-unused", "--largest-component", "--repair-all"})
    EXPECT_NE(info.out.find(opt), std::string::npos) << opt;
  const CliRun top = bcs("--help");
  EXPECT_EQ(top.status, 0);
  for (const char* word : {"info", "primitive", "--fill-holes"}) EXPECT_NE(top.out.find(word), std::string::npos) << word;
  EXPECT_NE(bcs("primitive --help").out.find("--faces"), std::string::npos);
}

TEST(PrimitiveCli, WritesAGenusThreeSurfaceThatInfoRecognises) {
  const fs::path out = scratch() / "g3.ply";
  CliRun r = bcs("primitive genus3 --faces 3000 --out '" + out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  r = bcs("info '" + out.string() + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("genus"), 3);
  r = bcs("primitive genus12 --out '" + out.string() + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("genus2"), std::string::npos) << r.err;
  EXPECT_NE(bcs("primitive torus").status, 0);  // no --out
}

TEST(InfoCli, WeldJoinsASplitTetrahedron) {
  // Each face with its own three vertices, as an exporter that splits at seams writes it.
  const fs::path split = scratch() / "split_tet.obj";
  {
    std::ofstream f(split);
    const double p[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    const int faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    for (const auto& t : faces)
      for (int v : t) f << "v " << p[v][0] << " " << p[v][1] << " " << p[v][2] << "\n";
    for (int i = 0; i < 4; ++i) f << "f " << 3 * i + 1 << " " << 3 * i + 2 << " " << 3 * i + 3 << "\n";
  }
  CliRun r = bcs("info '" + split.string() + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("V"), 12);
  EXPECT_EQ(j.at("components"), 4);
  EXPECT_TRUE(j.at("genus").is_null());
  r = bcs("info '" + split.string() + "' --weld --json");
  ASSERT_EQ(r.status, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("V"), 4);
  EXPECT_EQ(j.at("genus"), 0);
  EXPECT_EQ(j.at("renumbered"), true);
}

TEST(InfoCli, LargestComponentOfTheHourglassSaysItRenumbers) {
  const fs::path out = scratch() / "half_hourglass.obj";
  CliRun r = bcs("info " + data("bad_nonmanifold_vertex_hourglass_ico.obj") + " --largest-component --out '" +
                 out.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("kept 1 of 2 components"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("RENUMBERED"), std::string::npos) << r.out;
  r = bcs("info '" + out.string() + "' --json");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("genus"), 0);
  EXPECT_EQ(j.at("nonmanifold_vertices"), 0);
  EXPECT_EQ(j.at("F"), 20);
}

TEST(InfoCli, RepairsAreListedInTheJson) {
  const CliRun r = bcs("info " + data("open_camelhead.off") + " --fill-holes --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("repairs").size(), 1u);
  EXPECT_EQ(j.at("repairs")[0].at("name"), "fill-holes");
  EXPECT_EQ(j.at("repairs")[0].at("changed"), 1);
  EXPECT_EQ(j.at("genus"), 0);
  EXPECT_EQ(j.at("V"), 11382);
}
