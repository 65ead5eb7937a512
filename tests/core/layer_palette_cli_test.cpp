// The CLI's .glb colours each cover face with its layer's colour from the one palette
// (core/cover/layer_palette.h), the palette the app draws and exports with. Runs the native
// `bcs` (files named *_cli_test.cpp are not built for wasm).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>

#include "core/cover/layer_palette.h"
#include "tests/core/cli_runner.h"

using bcs_test::data;
using bcs_test::scratch;
using bcs_test::slurp;

namespace {

std::uint32_t u32_at(const std::string& b, size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;  // glTF is little-endian, as every machine the tests run on
}

// Per corner of the .glb's one primitive, its COLOR_0 (a float VEC3 accessor).
std::vector<bcs::Rgb> glb_corner_colours(const std::string& glb) {
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  const std::uint32_t json_length = u32_at(glb, 12);
  const nlohmann::json j = nlohmann::json::parse(glb.substr(20, json_length));
  const size_t bin = 20 + json_length + 8;  // after the BIN chunk's length and type
  const int accessor = j["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"];
  const nlohmann::json& a = j["accessors"][accessor];
  EXPECT_EQ(a["type"], "VEC3");
  EXPECT_EQ(a["componentType"], 5126);  // float
  const size_t offset = bin + j["bufferViews"][a["bufferView"].get<int>()].value("byteOffset", 0) + a.value("byteOffset", 0);
  std::vector<bcs::Rgb> out(a["count"].get<size_t>());
  std::memcpy(out.data(), glb.data() + offset, out.size() * sizeof(bcs::Rgb));
  return out;
}

}  // namespace

TEST(LayerPaletteCli, CoverGlbColoursEachFaceWithItsLayersPaletteColour) {
  const std::string out = (scratch() / "palette.glb").string();
  auto r = bcs_test::bcs("cover " + data("genus1_torus.obj") + " --n 3 --singularities 0:1,50:-1 --out '" + out + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const int N = j["N"], cover_faces = j["cover_faces"];
  const int base_faces = cover_faces / N;  // cover face id = layer * F + base face
  const std::vector<bcs::Rgb> corners = glb_corner_colours(slurp(out));
  ASSERT_EQ(corners.size(), static_cast<size_t>(3 * cover_faces));
  std::set<bcs::Rgb> seen;
  for (int f = 0; f < cover_faces; ++f)
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(corners[3 * f + c], bcs::layer_colour(f / base_faces)) << "face " << f;
      seen.insert(corners[3 * f + c]);
    }
  EXPECT_EQ(seen.size(), 3u) << "three layers, three colours";
  // Layer 0 is Okabe-Ito orange, layer 1 sky blue, layer 2 bluish green.
  EXPECT_EQ(corners[0], (bcs::Rgb{0.902f, 0.624f, 0.000f}));
  EXPECT_EQ(corners[3 * base_faces], (bcs::Rgb{0.337f, 0.706f, 0.914f}));
  EXPECT_EQ(corners[3 * 2 * base_faces], (bcs::Rgb{0.000f, 0.620f, 0.451f}));
}
