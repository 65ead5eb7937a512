// The `.rosy` field file on arbitrary text. A refusal is a one-line ParseError naming the file.
// A file read has 1 <= N <= kMaxRosyN, writes back (`rosy N F` and %.17g vectors) to text that
// reads as the same field, and when it has one vector per face of a tetrahedron it gives a
// field of finite angles on it or a one-line FieldError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/common/error.h"
#include "core/field/face_frames.h"
#include "core/field/rosy_file.h"
#include "core/mesh/surface_mesh.h"
#include "tests/fuzz/fuzz_check.h"

using namespace bcs;
using bcs::fuzz::require;

namespace {

const std::string kName = "fuzz.rosy";

std::string written(const RosyFile& file) {
  std::string s = "rosy " + std::to_string(file.N) + " " + std::to_string(file.vectors.size()) + "\n";
  char buf[96];
  for (const Vec3& v : file.vectors) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", v.x(), v.y(), v.z());
    s += buf;
  }
  return s;
}

const FaceFrames& tetrahedron_frames() {
  static const FaceFrames frames = face_frames(SurfaceMesh::from_triangles(
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}));
  return frames;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  RosyFile file;
  try {
    file = parse_rosy(fuzz::text_of(data, size), kName);
  } catch (const ParseError& e) {
    fuzz::require_one_line(e, kName);
    return 0;
  }
  require(file.N >= 1 && file.N <= kMaxRosyN, "N out of range");
  RosyFile back;
  try {
    back = parse_rosy(written(file), "back.rosy");
  } catch (const ParseError& e) {
    require(false, "a written field file does not read back:", e.what());
  }
  require(back.N == file.N && back.vectors.size() == file.vectors.size(), "the field changed when written");
  for (std::size_t f = 0; f < file.vectors.size(); ++f)
    for (int c = 0; c < 3; ++c) require(fuzz::same_double(file.vectors[f][c], back.vectors[f][c]), "a vector changed when written");

  if (file.vectors.size() != 4) return 0;
  try {
    const RosyField field = rosy_field_on_mesh(file, tetrahedron_frames(), 0);
    require(field.N == file.N && field.angle.size() == 4, "the field on the mesh has the wrong size");
    for (double a : field.angle) require(std::isfinite(a), "a field angle is not finite");
  } catch (const FieldError& e) {
    fuzz::require_one_line(e, "field");
  }
  return 0;
}
