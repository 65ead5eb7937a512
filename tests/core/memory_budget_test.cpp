// The device memory budget (core/scene/memory_budget.h): sizes as a person reads them, the
// largest N and face count that fit, the one-line refusal in the form, and a scene
// that refuses a cover, a factorisation, a smoothest field or a realization above its budget
// and keeps what it had.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/cover/cover_memory.h"
#include "core/scene/memory_budget.h"
#include "core/scene/scene.h"

using namespace bcs;

namespace {
constexpr std::int64_t MB = 1 << 20;
}

TEST(MemoryBudget, SizesReadAsAPersonWritesThem) {
  EXPECT_EQ(memory_size(600 * MB), "600 MB");
  EXPECT_EQ(memory_size(4402 * MB), "4.2 GB");  // rounded down: never more than there is
  EXPECT_EQ(memory_size(12 * 1024), "12 kB");
  EXPECT_EQ(memory_size(9 * MB + MB / 2), "9.5 MB");
  EXPECT_EQ(memory_size(0), "0 bytes");
}

TEST(MemoryBudget, TheLargestNAndFaceCountFitTheBudgetAndOneMoreDoesNot) {
  const std::int64_t budget = 300 * MB, in_use = 10 * MB;
  const int faces = 10000;
  const int n = largest_n_within(budget, in_use, faces, 100000);
  EXPECT_LE(cover_peak_bytes(in_use, n, faces), budget);
  EXPECT_GT(cover_peak_bytes(in_use, n + 1, faces), budget);
  EXPECT_EQ(largest_n_within(budget, in_use, faces, 50), 50) << "capped by the scene's largest N";
  const int f = largest_faces_within(budget, in_use, 200);
  EXPECT_LE(cover_peak_bytes(in_use, 200, f), budget);
  EXPECT_EQ(f % 100, 0) << f << " is rounded to two significant digits";
  EXPECT_EQ(largest_n_within(budget, budget + 1, faces, 100), 0);
}

TEST(MemoryBudget, TheRefusalSaysWhatIsNeededWhatIsAvailableAndWhatFits) {
  const MemoryBudget b{300 * MB, [] { return std::int64_t{10} * MB; }};
  EXPECT_NO_THROW(check_cover_budget(b, 100, 10000, 400));
  try {
    check_cover_budget(b, 200, 10000, 400);
    FAIL();
  } catch (const CoverError& e) {
    // 10 MB + 200 x 10000 x 180 bytes = 353 MB; 290 MB hold 168 layers of 10000 faces, or a
    // surface of 8446 faces (8.4k) at N = 200.
    EXPECT_STREQ(e.what(), "353 MB needed, 300 MB available here: try N <= 168 or an 8.4k-face surface");
  }
  try {
    check_cover_budget({600 * MB, nullptr}, 24, 1'000'000, 1000);
    FAIL();
  } catch (const CoverError& e) {
    EXPECT_STREQ(e.what(), "4.0 GB needed, 600 MB available here: try N <= 3 or a 140k-face surface");
  }
  EXPECT_NO_THROW(check_cover_budget({}, 1000, 1'000'000, 1000)) << "no budget: nothing to check";
}

TEST(MemoryBudget, ASceneRefusesACoverAboveItsBudgetAndKeepsItsCover) {
  Scene s;
  s.set_mesh({MeshSourceKind::primitive, "torus", 10000, nullptr, {}});
  const int faces = s.field_mesh().num_faces();
  s.set_memory_budget({64 * MB, [] { return std::int64_t{0}; }});
  const int n = largest_n_within(64 * MB, 0, faces, 100000);
  s.set_n(n);
  EXPECT_EQ(s.params().N, n);
  try {
    s.set_n(n + 1);
    FAIL() << "N = " << n + 1 << " is above the budget";
  } catch (const CoverError& e) {
    EXPECT_NE(std::string(e.what()).find("64 MB available here: try N <= " + std::to_string(n)), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.params().N, n);
  EXPECT_EQ(s.cover().cover.N, n);
}

TEST(MemoryBudget, EachHeavyStageIsRefusedInOneLineWithWhatFits) {
  const MemoryBudget b{100 * MB, [] { return std::int64_t{4} * MB; }};
  const int per = stage_cost(HeavyStage::factorisation).per_unit;
  const int fits = static_cast<int>(96 * MB / per);
  EXPECT_NO_THROW(check_stage_budget(b, HeavyStage::factorisation, 1, fits, 1));
  try {
    check_stage_budget(b, HeavyStage::factorisation, 1, fits + 1000, 1);
    FAIL();
  } catch (const CoverError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(" needed for the surface's factorisation, 100 MB available here: try a"), std::string::npos) << m;
    EXPECT_EQ(m.find("N <="), std::string::npos) << "a field has no N to offer: " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
  // A realization offers N and a face count, from its own figure per cover triangle.
  for (const HeavyStage stage : {HeavyStage::laplacian, HeavyStage::tubes, HeavyStage::deformation}) {
    const int faces = 5000;
    const StageCost c = stage_cost(stage);
    const int n = static_cast<int>((96 * MB - c.fixed) / (static_cast<std::int64_t>(faces) * c.per_unit));
    EXPECT_NO_THROW(check_stage_budget(b, stage, n, faces, 255)) << stage_name(stage);
    try {
      check_stage_budget(b, stage, n + 1, faces, 255);
      FAIL() << stage_name(stage);
    } catch (const CoverError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(std::string("needed for ") + stage_name(stage) + ", 100 MB available here: try N <= " + std::to_string(n) + " or a"),
                std::string::npos) << m;
    }
  }
  // The tubes' fixed part: where it alone is over the budget no N or surface fits.
  const StageCost tubes = stage_cost(HeavyStage::tubes);
  ASSERT_GT(tubes.fixed, 0);
  try {
    check_stage_budget({tubes.fixed, [] { return std::int64_t{0}; }}, HeavyStage::tubes, 2, 100, 255);
    FAIL() << "a tube realization needs more than its fixed part";
  } catch (const CoverError& e) {
    EXPECT_NE(std::string(e.what()).find("available here: close other scenes or use a device with more memory"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(check_stage_budget({}, HeavyStage::smoothest, 1, 10'000'000, 1)) << "no budget: nothing to check";
}

TEST(MemoryBudget, ASceneRefusesAFactorisationOrASmoothestFieldAboveItsBudgetAndKeepsItsScene) {
  Scene s;
  const SceneParams before = s.params();
  const int faces = 20000;
  const std::int64_t factorisation = static_cast<std::int64_t>(stage_cost(HeavyStage::factorisation).per_unit) * faces;
  s.set_memory_budget({factorisation - MB, [] { return std::int64_t{0}; }});
  try {
    s.set_mesh({MeshSourceKind::primitive, "torus", faces, nullptr, {}});
    FAIL() << "the factorisation of " << faces << " faces is above the budget";
  } catch (const CoverError& e) {
    EXPECT_NE(std::string(e.what()).find("needed for the surface's factorisation"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.params(), before) << "the scene is kept";
  // Room for the factorisation, not for the smoothest field's (a new mesh's field: the old
  // singularities are another mesh's vertices).
  const std::int64_t smoothest = static_cast<std::int64_t>(stage_cost(HeavyStage::smoothest).per_unit) * faces;
  ASSERT_LT(factorisation + MB, smoothest) << "the test needs a smoothest field dearer than the factorisation";
  s.set_memory_budget({factorisation + MB, [] { return std::int64_t{0}; }});
  try {
    s.set_mesh({MeshSourceKind::primitive, "torus", faces, nullptr, {}});
    FAIL() << "the smoothest field of " << faces << " faces is above the budget";
  } catch (const CoverError& e) {
    EXPECT_NE(std::string(e.what()).find("needed for the smoothest field"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.params(), before);
  // With room for both it is built.
  s.set_memory_budget({smoothest + MB, [] { return std::int64_t{0}; }});
  s.set_mesh({MeshSourceKind::primitive, "torus", faces, nullptr, {}});
  EXPECT_EQ(s.params().mesh.faces, faces);
  EXPECT_EQ(s.params().field_mode, FieldMode::smoothest);
}

TEST(MemoryBudget, ASceneRefusesARealizationAboveItsBudgetAndKeepsItsRealization) {
  Scene s;
  s.set_mesh({MeshSourceKind::primitive, "torus", 4000, nullptr, {}});
  const int faces = s.cover_base().num_faces();
  const std::int64_t laplacian = static_cast<std::int64_t>(stage_cost(HeavyStage::laplacian).per_unit) * 2 * faces;
  s.set_memory_budget({laplacian - MB / 4, [] { return std::int64_t{0}; }});
  try {
    s.set_realization(RealizationMode::laplacian);
    FAIL() << "the Laplacian connection of the 2-fold cover of " << faces << " faces is above the budget";
  } catch (const CoverError& e) {
    EXPECT_NE(std::string(e.what()).find("needed for the Laplacian layer connection"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("try N <= 1 or a"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.params().realization, RealizationMode::colocated);
  EXPECT_EQ(s.realization().mode, RealizationMode::colocated);
  s.set_memory_budget({laplacian + MB, [] { return std::int64_t{0}; }});
  s.set_realization(RealizationMode::laplacian);
  EXPECT_EQ(s.realization().mode, RealizationMode::laplacian) << "within the budget it is built";
}

