// Runs the native `bcs field` binary (files named *_cli_test.cpp are not built for wasm).
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "tests/core/cli_runner.h"

using bcs_test::bcs;
using bcs_test::data;
using bcs_test::scratch;

TEST(FieldCli, PrescribedFieldReportsWhatWasWrittenAndReadsBack) {
  const std::string rosy = (scratch() / "t.rosy").string();
  auto r = bcs("field " + data("genus1_torus.obj") + " --n 4 --singularities 12:1,300:-1 --holonomy 0:1,1:2 --out " + rosy + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], 1);
  EXPECT_EQ(j["N"], 4);
  EXPECT_EQ(j["chi"], 0);
  ASSERT_EQ(j["singularities"].size(), 2u);
  EXPECT_EQ(j["singularities"][0]["vertex"], 12);
  EXPECT_EQ(j["singularities"][0]["index"], "1/4");
  EXPECT_EQ(j["singularities"][1]["index"], "-1/4");
  EXPECT_EQ(j["generators"][0]["holonomy_k"], 1);
  EXPECT_EQ(j["generators"][1]["holonomy_k"], 2);
  EXPECT_TRUE(j["poincare_hopf"]);
  EXPECT_LT(j["max_rotation_over_bound"].get<double>(), 1.0);
  // Analysing the written file gives the same singularities and holonomies.
  auto a = bcs("field " + data("genus1_torus.obj") + " --field " + rosy + " --json");
  ASSERT_EQ(a.status, 0) << a.err;
  auto k = nlohmann::json::parse(a.out);
  EXPECT_EQ(k["singularities"], j["singularities"]);
  EXPECT_EQ(k["generators"], j["generators"]);
}

TEST(FieldCli, RefinedMeshKeepsIdsAndIsWritten) {
  const std::string rosy = (scratch() / "r.rosy").string(), mesh = (scratch() / "r.obj").string();
  auto r = bcs("field " + data("genus1_torus.obj") + " --n 100 --singularities 12:1,300:-1 --out " + rosy + " --mesh-out " + mesh + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["refined_faces_added"].get<int>(), 0);
  auto a = bcs("field " + mesh + " --field " + rosy + " --json");
  ASSERT_EQ(a.status, 0) << a.err;
  auto k = nlohmann::json::parse(a.out);
  EXPECT_EQ(k["singularities"], j["singularities"]);
  EXPECT_TRUE(k["representable"]);
}

TEST(FieldCli, BadRequestsGetOneLine) {
  struct Case {
    std::string args, phrase;
  };
  const std::string torus = data("genus1_torus.obj");
  for (const Case& c : std::vector<Case>{
           {torus + " --n 4 --singularities 12:1,300:1", "indices sum to 1/2 but a torus needs 0"},
           {torus + " --n 4 --singularities 99999:1,3:-1", "vertex 99999 does not exist"},
           {torus + " --n 4 --singularities 12:x", "must be a whole number"},
           {torus + " --n 0 --smoothest", "N must be 1 or more"},
           {torus + " --n 1000000 --smoothest", "too large"},
           {torus + " --n 4", "give exactly one of"},
           {torus + " --n 4 --singularities 1:1,2:-1 --holonomy 5:1", "generator 5 does not exist"},
           {torus + " --n 100 --singularities 12:1,300:-1 --no-refine", "drop --no-refine"},
           {data("open_chipped-torus.obj") + " --n 4 --smoothest", "add --fill-holes"},
           {data("bad_nonorientable_moebius.obj") + " --n 4 --smoothest", "orientable"},
       }) {
    auto r = bcs("field " + c.args);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_NE(r.err.find(c.phrase), std::string::npos) << c.args << " -> " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}
