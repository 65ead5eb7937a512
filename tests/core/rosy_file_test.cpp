#include <gtest/gtest.h>

#include <numbers>

#include "core/common/error.h"
#include "core/field/matching.h"
#include "core/field/rosy_file.h"
#include "core/field/singularities.h"
#include "core/field/smoothest_field.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/primitives.h"

using namespace bcs;

namespace {
std::string message_of(const std::string& text) {
  try {
    parse_rosy(text, "f.rosy");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(RosyFile, RoundTripKeepsMatchingAndIndices) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(320));
  const FaceFrames fr = face_frames(m);
  const auto t = edge_transport(m, fr);
  const RosyField f = smoothest_field(m, fr, t, 5);
  const RosyField g = rosy_field_on_mesh(parse_rosy(rosy_string(fr, f), "x"), fr, 5);
  ASSERT_EQ(g.N, 5);
  for (size_t i = 0; i < f.angle.size(); ++i)
    EXPECT_NEAR(std::remainder(f.angle[i] - g.angle[i], 2 * std::numbers::pi), 0, 1e-12);
  const auto K = angle_defects(m);
  EXPECT_EQ(vertex_index_k(m, principal_matching(m, t, f), K), vertex_index_k(m, principal_matching(m, t, g), K));
}

TEST(RosyFile, RefusesMismatchAndBadInput) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(80));
  const FaceFrames fr = face_frames(m);
  EXPECT_THROW(rosy_field_on_mesh(parse_rosy("rosy 4 1\n1 0 0\n", "x"), fr, 4), FieldError);
  std::string text = "rosy 4 80\n";
  for (int i = 0; i < 80; ++i) text += "1 2 3\n";
  EXPECT_THROW(rosy_field_on_mesh(parse_rosy(text, "x"), fr, 3), FieldError);
  EXPECT_NO_THROW(rosy_field_on_mesh(parse_rosy(text, "x"), fr, 0));
  EXPECT_NE(message_of("").find("file is empty"), std::string::npos);
  EXPECT_NE(message_of("rosy 0 1\n1 0 0\n").find("N must be"), std::string::npos);
  EXPECT_NE(message_of("rosy 4 2\n1 0 0\n").find("has only 1"), std::string::npos);
  EXPECT_NE(message_of("rosy 4 1\n1 0\n").find("f.rosy:2: expected three numbers"), std::string::npos);
  EXPECT_NE(message_of("rosy 4 2000000000\n1 0 0\n").find("face count"), std::string::npos);
  EXPECT_NE(message_of("rosy 4 1000000\n1 0 0\n").find("too short"), std::string::npos);
  EXPECT_NE(message_of("rosy 4 1\n1 0 0\n2 0 0\n").find("unexpected data"), std::string::npos);
  std::string zero = "rosy 1 80\n";
  for (int i = 0; i < 80; ++i) zero += i == 7 ? "0 0 0\n" : "1 2 3\n";
  try {
    rosy_field_on_mesh(parse_rosy(zero, "x"), fr, 1);
    FAIL();
  } catch (const FieldError& e) {
    EXPECT_NE(std::string(e.what()).find("face 7"), std::string::npos);
  }
}
