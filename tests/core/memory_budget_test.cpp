// The device memory budget for covers (core/scene/memory_budget.h): sizes as a person reads
// them, the largest N and face count that fit, the one-line refusal in the form, and
// a scene that refuses a cover above its budget and keeps what it had.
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
