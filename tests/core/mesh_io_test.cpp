// Mesh import/export: every test mesh loads with its credited counts, OBJ/PLY round trips keep
// ids and positions exactly, memory loads equal file loads, and each format's features.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <tiny_gltf.h>
#include <vector>

#include "core/common/error.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/primitives.h"
#include "core/mesh/repair/weld.h"
#include "core/mesh/surface_mesh.h"
#include "tests/core/io_test_files.h"
#include "tests/core/test_meshes.h"

using namespace bcs;
using bcs::test::file_bytes;
using bcs::test::temp_dir;

namespace {

const std::string kData = BCS_TEST_DATA_DIR;

std::span<const std::uint8_t> as_bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TriangleSoup from_text(const std::string& text, MeshFormat format, const LoadOptions& options = {}) {
  return read_mesh_from_memory(as_bytes(text), format, "test", options);
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

void expect_same(const TriangleSoup& a, const TriangleSoup& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (size_t v = 0; v < a.positions.size(); ++v)
    ASSERT_EQ(a.positions[v], b.positions[v]) << "vertex " << v;  // bit-exact
  for (size_t f = 0; f < a.triangles.size(); ++f) ASSERT_EQ(a.triangles[f], b.triangles[f]) << "face " << f;
}

std::string base64(const std::vector<std::uint8_t>& data) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < data.size(); i += 3) {
    const unsigned n = (data[i] << 16) | ((i + 1 < data.size() ? data[i + 1] : 0) << 8) |
                       (i + 2 < data.size() ? data[i + 2] : 0);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < data.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < data.size() ? table[n & 63] : '=';
  }
  return out;
}

template <class T>
void append(std::vector<std::uint8_t>& out, T v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + sizeof v);
}

}  // namespace

// ---- test data ---------------------------------------------------------------------------

class MeshIoDataFile : public ::testing::TestWithParam<bcs_test::TestMesh> {};
class MeshIoClosedDataFile : public ::testing::TestWithParam<bcs_test::TestMesh> {};

// Counts from tests/data/CREDITS.md (the Moebius strip's 224 quads are 448 triangles; the glTF
// box is welded by default). DataMeshes.EveryFileInTheFolderIsListed checks every file has them.
TEST_P(MeshIoDataFile, LoadsWithCreditedCounts) {
  const bcs_test::TestMesh& e = GetParam();
  const TriangleSoup s = read_mesh(e.path());
  EXPECT_EQ(static_cast<int>(s.positions.size()), e.V);
  EXPECT_EQ(static_cast<int>(s.triangles.size()), e.F);
  EXPECT_EQ(s.name, std::filesystem::path(e.file).stem().string());
  for (const auto& t : s.triangles)
    for (int c : t) ASSERT_TRUE(c >= 0 && c < e.V);
}

TEST_P(MeshIoClosedDataFile, BuildsAClosedSurfaceOfItsGenus) {
  const SurfaceMesh m = SurfaceMesh::from_soup(read_mesh(GetParam().path()));
  EXPECT_EQ(m.euler_characteristic(), 2 - 2 * *GetParam().genus);
  for (int h = 0; h < m.num_halfedges(); ++h) ASSERT_GE(m.twin(h), 0);
}

TEST(MeshIo, MoebiusQuadsAreFanTriangulatedIntoConsecutiveFaces) {
  const TriangleSoup s = read_mesh(kData + "/bad_nonorientable_moebius.obj");
  // Each quad a b c d becomes (a b c), (a c d): same first corner, shared diagonal a-c.
  for (size_t q = 0; q < 224; ++q) {
    const auto& t0 = s.triangles[2 * q];
    const auto& t1 = s.triangles[2 * q + 1];
    ASSERT_EQ(t0[0], t1[0]);
    ASSERT_EQ(t0[2], t1[1]);
  }
}

TEST(MeshIo, GltfBoxIsSixSquaresAsStoredAndAClosedCubeWelded) {
  LoadOptions raw;
  raw.keep_gltf_seams = true;
  const TriangleSoup stored = read_mesh(kData + "/genus0_box_khronos.gltf", raw);
  ASSERT_EQ(stored.positions.size(), 24u);
  ASSERT_EQ(stored.triangles.size(), 12u);
  const SurfaceMesh squares = SurfaceMesh::from_soup(stored);
  EXPECT_EQ(squares.euler_characteristic(), 6);  // six disks
  int boundary = 0;
  for (int h = 0; h < squares.num_halfedges(); ++h) boundary += squares.is_boundary_halfedge(h);
  EXPECT_EQ(boundary, 24);

  const SurfaceMesh cube = SurfaceMesh::from_soup(read_mesh(kData + "/genus0_box_khronos.gltf"));
  EXPECT_EQ(cube.num_vertices(), 8);
  EXPECT_EQ(cube.num_faces(), 12);
  EXPECT_EQ(cube.euler_characteristic(), 2);
  for (int h = 0; h < cube.num_halfedges(); ++h) ASSERT_GE(cube.twin(h), 0);
  // The Khronos box is the unit cube centred at the origin.
  for (const Vec3& p : cube.positions())
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(std::abs(p[c]), 0.5);
}

TEST_P(MeshIoDataFile, MemoryLoadEqualsFileLoad) {
  const std::string path = GetParam().path();
  const auto bytes = file_bytes(path);
  const TriangleSoup a = read_mesh(path);
  const TriangleSoup b = read_mesh_from_memory(bytes, mesh_format_from_path(path), GetParam().file);
  expect_same(a, b);
  EXPECT_EQ(a.name, b.name);
}

TEST_P(MeshIoDataFile, ObjAndPlyRoundTripsKeepIdsAndPositionsExactly) {
  const auto dir = temp_dir();
  const TriangleSoup in = read_mesh(GetParam().path());
  for (const char* ext : {".obj", ".ply"}) {
    const auto out = dir / (std::string("round") + ext);
    write_mesh(out.string(), in);
    expect_same(in, read_mesh(out.string()));
  }
  std::filesystem::remove_all(dir);
}

TEST(MeshIo, RoundTripKeepsAwkwardDoublesAndNonFiniteCoordinates) {
  TriangleSoup s;
  s.positions = {Vec3(0.1, 1e-300, -1e300), Vec3(1.0 / 3.0, std::nextafter(1.0, 2.0), 5e-324),
                 Vec3(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                      -std::numeric_limits<double>::infinity())};
  s.triangles = {{0, 1, 2}};
  for (MeshFormat f : {MeshFormat::obj, MeshFormat::ply}) {
    const std::string text = f == MeshFormat::obj ? obj_string(s) : [&] {
      const auto b = ply_binary_bytes(s);
      return std::string(b.begin(), b.end());
    }();
    const TriangleSoup r = from_text(text, f);
    ASSERT_EQ(r.positions.size(), 3u);
    for (int v = 0; v < 2; ++v) EXPECT_EQ(r.positions[v], s.positions[v]);
    EXPECT_TRUE(std::isnan(r.positions[2].x()));
    EXPECT_EQ(r.positions[2].y(), std::numeric_limits<double>::infinity());
    EXPECT_EQ(r.positions[2].z(), -std::numeric_limits<double>::infinity());
  }
}

// ---- OBJ ---------------------------------------------------------------------------------

TEST(MeshIo, ObjCornerFormsNegativeIndicesAndSkippedStatements) {
  const std::string text =
      "# comment\r\n"
      "mtllib x.mtl\r\n"
      "o thing\n"
      "v 0 0 0\n"
      "v\t1 0 0 1.0\n"             // tab and a w coordinate
      "v 1 1 0 0.5 0.5 0.5\n"      // trailing colour
      "vt 0 0\nvn 0 0 1\nvp 0.5\n"
      "g group\nusemtl red\ns off\n"
      "f 1/1 2/1/1 3//1\n"
      "v 0 1 0\n"
      "f -4 -2 -1\n"              // relative: vertices 0, 2, 3
      "l 1 2\np 3\n"
      "f 1 \\\n 2 \\\n 4\n";      // line continuation
  const TriangleSoup s = from_text(text, MeshFormat::obj);
  ASSERT_EQ(s.positions.size(), 4u);
  EXPECT_EQ(s.positions[1], Vec3(1, 0, 0));
  EXPECT_EQ(s.positions[2], Vec3(1, 1, 0));
  ASSERT_EQ(s.triangles.size(), 3u);
  EXPECT_EQ(s.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(s.triangles[1], (std::array<int, 3>{0, 2, 3}));
  EXPECT_EQ(s.triangles[2], (std::array<int, 3>{0, 1, 3}));
}

TEST(MeshIo, ObjErrorNamesTheLineOfAContinuedStatement) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n\n# c\nf 1 \\\n 2 \\\n 7\n";
  try {
    from_text(text, MeshFormat::obj);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_STREQ(e.what(), "test:6: face index 7 is out of range: the file has 3 vertices");
  }
}

TEST(MeshIo, TextFormatsSkipAUtf8ByteOrderMark) {
  EXPECT_EQ(from_text("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", MeshFormat::obj).triangles.size(), 1u);
  EXPECT_EQ(from_text("\xEF\xBB\xBFOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", MeshFormat::off).triangles.size(), 1u);
}

TEST(MeshIo, ObjCommentEndingInBackslashDoesNotSwallowTheNextLine) {
  const TriangleSoup s = from_text("# exported from C:\\models\\\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", MeshFormat::obj);
  EXPECT_EQ(s.positions.size(), 3u);
}

TEST(MeshIo, ObjForwardReferencesAreAllowed) {
  const TriangleSoup s = from_text("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", MeshFormat::obj);
  EXPECT_EQ(s.triangles[0], (std::array<int, 3>{0, 1, 2}));
}

TEST(MeshIo, ObjPolygonIsFanTriangulatedFromItsFirstVertex) {
  const TriangleSoup s = from_text("v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n", MeshFormat::obj);
  ASSERT_EQ(s.triangles.size(), 3u);
  EXPECT_EQ(s.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(s.triangles[1], (std::array<int, 3>{0, 2, 3}));
  EXPECT_EQ(s.triangles[2], (std::array<int, 3>{0, 3, 4}));
}

TEST(MeshIo, NanAndInfTokensAreKeptForValidation) {
  const TriangleSoup s = from_text("v nan 0 0\nv 1 inf 0\nv 0 1 -Infinity\nf 1 2 3\n", MeshFormat::obj);
  EXPECT_TRUE(std::isnan(s.positions[0].x()));
  EXPECT_EQ(s.positions[1].y(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.positions[2].z(), -std::numeric_limits<double>::infinity());
  const TriangleSoup o = from_text("OFF\n3 1 0\n1e999 0 0\n0 NaN 0\n0 0 1\n3 0 1 2\n", MeshFormat::off);
  EXPECT_EQ(o.positions[0].x(), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(o.positions[1].y()));
}

// ---- OFF ---------------------------------------------------------------------------------

TEST(MeshIo, OffVariantsCommentsAndColours) {
  const std::string quad = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  const std::string a = "# leading comment\nOFF\n# counts next\n4 2 0\n" + quad + "3 0 1 2\n3 0 2 3\n";
  const std::string b = "OFF 4 1 0\r\n" + quad + "4 0 1 2 3 255 0 0\r\n";  // counts on the header line
  const std::string c = "COFF\n4 1 0\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n1 1 0 1 0 0 1\n0 1 0 1 0 0 1\n4 0 1 2 3\n";
  const std::string d = "NOFF\n4 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\n4 0 1 2 3 # quad\n";
  const std::string e = "STOFF 4 1 0\n0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1\n4 0 1 2 3\n";
  for (const std::string& text : {a, b, c, d, e}) {
    SCOPED_TRACE(text.substr(0, 10));
    const TriangleSoup s = from_text(text, MeshFormat::off);
    ASSERT_EQ(s.positions.size(), 4u);
    EXPECT_EQ(s.positions[2], Vec3(1, 1, 0));
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_EQ(s.triangles[0], (std::array<int, 3>{0, 1, 2}));
    EXPECT_EQ(s.triangles[1], (std::array<int, 3>{0, 2, 3}));
  }
}

// ---- PLY ---------------------------------------------------------------------------------

namespace {

// Four vertices, a quad and a triangle, in a PLY with an awkward layout: a `material` element
// with a list before the vertices, x y z among properties of other types in another order,
// `vertex_index` as a uint32/uint16 list between other face properties, an `edge` element.
std::string awkward_ply(const std::string& format) {
  const bool big = format == "binary_big_endian";
  const bool ascii = format == "ascii";
  std::string header = "ply\nformat " + format + " 1.0\ncomment awkward\nobj_info test\n"
                       "element material 2\nproperty list ushort float weights\nproperty uint8 id\n"
                       "element vertex 4\nproperty uchar red\nproperty float64 z\nproperty int16 q\n"
                       "property float x\nproperty double y\n"
                       "element face 2\nproperty int8 flags\nproperty list uint32 uint16 vertex_index\n"
                       "property list uchar float texcoord\n"
                       "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
                       "end_header\n";
  const double xyz[4][3] = {{0, 0, 0.5}, {1, 0, 0.5}, {1, 1, -0.25}, {0, 1, 1e-3}};
  if (ascii) {
    std::string d = header;
    d += "3 0.1 0.2 0.3 7\n0 2\n";
    for (int v = 0; v < 4; ++v) {
      char line[128];
      std::snprintf(line, sizeof line, "200 %.17g -5 %.9g %.17g\n", xyz[v][2], xyz[v][0], xyz[v][1]);
      d += line;
    }
    d += "1 4 0 1 2 3 2 0.5 0.5\n-1 3 2 3 0 0\n0 1\n";
    return d;
  }
  std::vector<std::uint8_t> b(header.begin(), header.end());
  auto put = [&](auto v) {
    const size_t at = b.size();
    append(b, v);
    if (big) std::reverse(b.begin() + at, b.end());
  };
  put(std::uint16_t(3)); put(0.1f); put(0.2f); put(0.3f); put(std::uint8_t(7));
  put(std::uint16_t(0)); put(std::uint8_t(2));
  for (int v = 0; v < 4; ++v) {
    put(std::uint8_t(200)); put(double(xyz[v][2])); put(std::int16_t(-5)); put(float(xyz[v][0])); put(double(xyz[v][1]));
  }
  put(std::int8_t(1)); put(std::uint32_t(4));
  for (std::uint16_t i : {0, 1, 2, 3}) put(i);
  put(std::uint8_t(2)); put(0.5f); put(0.5f);
  put(std::int8_t(-1)); put(std::uint32_t(3));
  for (std::uint16_t i : {2, 3, 0}) put(i);
  put(std::uint8_t(0));
  put(std::int32_t(0)); put(std::int32_t(1));
  return std::string(b.begin(), b.end());
}

}  // namespace

TEST(MeshIo, PlyAnyFormatPropertyOrderTypesAndSkippedElements) {
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    SCOPED_TRACE(format);
    const TriangleSoup s = from_text(awkward_ply(format), MeshFormat::ply);
    ASSERT_EQ(s.positions.size(), 4u);
    EXPECT_EQ(s.positions[1], Vec3(1, 0, 0.5));
    EXPECT_EQ(s.positions[2], Vec3(1, 1, -0.25));
    EXPECT_EQ(s.positions[3], Vec3(0, 1, 1e-3));
    ASSERT_EQ(s.triangles.size(), 3u);
    EXPECT_EQ(s.triangles[0], (std::array<int, 3>{0, 1, 2}));
    EXPECT_EQ(s.triangles[1], (std::array<int, 3>{0, 2, 3}));
    EXPECT_EQ(s.triangles[2], (std::array<int, 3>{2, 3, 0}));
  }
}

TEST(MeshIo, PlyFacesMayComeBeforeVertices) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
      "3 0 1 2\n0 0 0\n1 0 0\n0 1 0\n";
  const TriangleSoup s = from_text(text, MeshFormat::ply);
  EXPECT_EQ(s.positions.size(), 3u);
  EXPECT_EQ(s.triangles[0], (std::array<int, 3>{0, 1, 2}));
}

// ---- glTF --------------------------------------------------------------------------------

namespace {

// A glTF document with one embedded buffer; `body` holds meshes/nodes/scenes/accessors.
std::string gltf_with_buffer(const std::vector<std::uint8_t>& buffer, const std::string& body,
                             const std::string& uri = "") {
  const std::string u = uri.empty() ? "data:application/octet-stream;base64," + base64(buffer) : uri;
  return R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":)" + std::to_string(buffer.size()) +
         R"(,"uri":")" + u + R"("}],)" + body + "}";
}

// Four positions of a unit square (float VEC3) followed by six ushort indices of two triangles.
std::vector<std::uint8_t> square_buffer() {
  std::vector<std::uint8_t> b;
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) append(b, v);
  for (std::uint16_t i : {0, 1, 2, 0, 2, 3}) append(b, i);
  return b;
}

const std::string kSquareViews =
    R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12}],)"
    R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},)"
    R"({"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}],)";

}  // namespace

TEST(MeshIo, GltfNodeHierarchyTransformsAndInstancing) {
  // Mesh 0 drawn twice: translated by (10,0,0) through a parent matrix and a child TRS scale,
  // and mirrored (scale -1 in x), which must flip the winding to keep the orientation.
  const std::string body = kSquareViews +
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
      R"("nodes":[{"matrix":[1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1],"children":[1]},)"
      R"({"mesh":0,"scale":[2,2,2]},{"mesh":0,"scale":[-1,1,1]}],)"
      R"("scenes":[{"nodes":[2]},{"nodes":[0,2]}],"scene":1)";
  LoadOptions raw;
  raw.keep_gltf_seams = true;
  const TriangleSoup s = from_text(gltf_with_buffer(square_buffer(), body), MeshFormat::gltf, raw);
  ASSERT_EQ(s.positions.size(), 8u);
  EXPECT_EQ(s.positions[2], Vec3(12, 2, 0));
  EXPECT_EQ(s.positions[5], Vec3(-1, 0, 0));
  ASSERT_EQ(s.triangles.size(), 4u);
  EXPECT_EQ(s.triangles[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(s.triangles[2], (std::array<int, 3>{4, 6, 5}));  // mirrored: winding flipped
}

TEST(MeshIo, GltfStripFanNonIndexedAndIndexTypes) {
  std::vector<std::uint8_t> b;
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) append(b, v);
  for (std::uint8_t i : {0, 1, 3, 2}) append(b, i);  // strip: (0 1 3), (3 1 2)
  for (std::uint32_t i : {0, 1, 2, 3}) append(b, i);  // fan: (0 1 2), (0 2 3)
  const std::string body =
      R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":4},)"
      R"({"buffer":0,"byteOffset":52,"byteLength":16}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"},)"
      R"({"bufferView":1,"componentType":5121,"count":4,"type":"SCALAR"},)"
      R"({"bufferView":2,"componentType":5125,"count":4,"type":"SCALAR"},)"
      R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":5},)"
      R"({"attributes":{"POSITION":0},"indices":2,"mode":6},{"attributes":{"POSITION":3}},)"
      R"({"attributes":{"POSITION":0},"mode":1}]}])";  // no scenes: every mesh; lines skipped
  LoadOptions raw;
  raw.keep_gltf_seams = true;
  const TriangleSoup s = from_text(gltf_with_buffer(b, body), MeshFormat::gltf, raw);
  ASSERT_EQ(s.positions.size(), 11u);
  ASSERT_EQ(s.triangles.size(), 5u);
  EXPECT_EQ(s.triangles[0], (std::array<int, 3>{0, 1, 3}));
  EXPECT_EQ(s.triangles[1], (std::array<int, 3>{3, 1, 2}));
  EXPECT_EQ(s.triangles[2], (std::array<int, 3>{4, 5, 6}));
  EXPECT_EQ(s.triangles[3], (std::array<int, 3>{4, 6, 7}));
  EXPECT_EQ(s.triangles[4], (std::array<int, 3>{8, 9, 10}));
  // Welded, the three copies of the square collapse onto its 4 corners.
  const TriangleSoup w = from_text(gltf_with_buffer(b, body), MeshFormat::gltf);
  EXPECT_EQ(w.positions.size(), 4u);
  EXPECT_EQ(w.triangles[4], (std::array<int, 3>{0, 1, 2}));
}

TEST(MeshIo, GltfExternalBufferFromFileButNotFromMemory) {
  const auto dir = temp_dir();
  const auto buffer = square_buffer();
  std::ofstream(dir / "square.bin", std::ios::binary).write(reinterpret_cast<const char*>(buffer.data()), buffer.size());
  const std::string text = gltf_with_buffer(
      buffer, kSquareViews + R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}])", "square.bin");
  write_text(dir / "square.gltf", text);
  const TriangleSoup s = read_mesh((dir / "square.gltf").string());
  EXPECT_EQ(s.positions.size(), 4u);
  EXPECT_EQ(s.triangles.size(), 2u);
  try {
    from_text(text, MeshFormat::gltf);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("a memory load cannot read"), std::string::npos) << e.what();
  }
  // A buffer is looked up beside the .gltf only, never in the current directory.
  std::filesystem::create_directories(dir / "elsewhere");
  std::filesystem::rename(dir / "square.bin", dir / "elsewhere" / "square.bin");
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir / "elsewhere");
  EXPECT_THROW(read_mesh((dir / "square.gltf").string()), ParseError);
  std::filesystem::current_path(cwd);
  std::filesystem::remove_all(dir);
}

// ---- writers -----------------------------------------------------------------------------

TEST(MeshIo, GlbIsValidGltfWithPerFaceColoursNormalsAndPositions) {
  const TriangleSoup mesh = make_icosphere(80);
  std::vector<std::array<float, 3>> colors(mesh.triangles.size());
  for (size_t f = 0; f < colors.size(); ++f) colors[f] = {float(f) / colors.size(), 0.5f, 1.0f};
  const std::vector<std::uint8_t> glb = glb_bytes(mesh, colors);

  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromMemory(&model, &err, &warn, glb.data(), static_cast<unsigned>(glb.size()), ""))
      << err;
  EXPECT_TRUE(warn.empty()) << warn;
  ASSERT_EQ(model.meshes.size(), 1u);
  const auto& prim = model.meshes[0].primitives.at(0);
  ASSERT_EQ(prim.mode, TINYGLTF_MODE_TRIANGLES);
  auto floats = [&](const char* attribute) {
    const auto& a = model.accessors.at(prim.attributes.at(attribute));
    EXPECT_EQ(a.count, 3 * mesh.triangles.size());
    const auto& v = model.bufferViews.at(a.bufferView);
    const auto* p = reinterpret_cast<const float*>(model.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset);
    return std::vector<float>(p, p + 3 * a.count);
  };
  const auto pos = floats("POSITION"), nrm = floats("NORMAL"), col = floats("COLOR_0");
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int c = 0; c < 3; ++c) {
      const size_t k = 3 * (3 * f + c);
      for (int d = 0; d < 3; ++d) {
        EXPECT_FLOAT_EQ(pos[k + d], float(mesh.positions[mesh.triangles[f][c]][d]));
        EXPECT_FLOAT_EQ(col[k + d], colors[f][d]);
      }
      EXPECT_NEAR(Eigen::Vector3f(nrm[k], nrm[k + 1], nrm[k + 2]).norm(), 1.0f, 1e-6);
      // Outward normal of the icosphere face.
      EXPECT_GT(Eigen::Vector3f(nrm[k], nrm[k + 1], nrm[k + 2]).dot(Eigen::Vector3f(pos[k], pos[k + 1], pos[k + 2])), 0);
    }
  // Our own reader sees 3 vertices per face as stored, and the sphere again once welded.
  LoadOptions raw;
  raw.keep_gltf_seams = true;
  const TriangleSoup split = read_mesh_from_memory(glb, MeshFormat::glb, "ico.glb", raw);
  EXPECT_EQ(split.positions.size(), 3 * mesh.triangles.size());
  const TriangleSoup welded = read_mesh_from_memory(glb, MeshFormat::glb, "ico.glb");
  EXPECT_EQ(welded.positions.size(), mesh.positions.size());
  EXPECT_EQ(SurfaceMesh::from_soup(welded).euler_characteristic(), 2);
}

TEST(MeshIo, GlbRefusesMismatchedColoursAndNonFiniteCoordinates) {
  TriangleSoup s = make_icosphere(80);
  EXPECT_THROW(glb_bytes(s, {{1, 0, 0}}), Error);
  s.positions[3].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(glb_bytes(s, {}), Error);
  s.positions[3].x() = 1e300;  // finite, but not as a float
  EXPECT_THROW(glb_bytes(s, {}), Error);
  s.positions[3].x() = 1e30;
  EXPECT_NO_THROW(glb_bytes(s, {}));
}

TEST(MeshIo, WriteMeshRefusesUnknownExtensions) {
  EXPECT_THROW(write_mesh("/tmp/x.stl", make_icosphere(80)), Error);
  EXPECT_THROW(write_mesh("/tmp/x.off", make_icosphere(80)), Error);
}

// ---- welding -----------------------------------------------------------------------------

TEST(MeshIo, WeldMergesWithinToleranceInFirstOccurrenceOrder) {
  TriangleSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1e-9, 0, 0), Vec3(0, 1, 0), Vec3(1, 1e-9, 0),
                 Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0), Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0),
                 Vec3(0, 1, 1e-3)};
  s.triangles = {{0, 1, 3}, {2, 4, 7}, {5, 6, 0}};
  const WeldResult r = weld_vertices(s, 1e-6);
  EXPECT_EQ(r.old_to_new, (std::vector<int>{0, 1, 0, 2, 1, 3, 4, 5}));
  EXPECT_EQ(r.mesh.positions.size(), 6u);
  EXPECT_EQ(r.mesh.positions[5], Vec3(0, 1, 1e-3));
  EXPECT_EQ(r.mesh.triangles[1], (std::array<int, 3>{0, 1, 5}));
  // Tolerance 0: exact duplicates only.
  s.positions.push_back(Vec3(0, 1, 0));
  EXPECT_EQ(weld_vertices(s, 0).old_to_new.back(), 3);
  EXPECT_EQ(weld_vertices(s, 0).old_to_new[2], 2);
}

TEST(MeshIo, WeldOptionAppliesToOtherFormats) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 4 6 5\n";
  EXPECT_EQ(from_text(text, MeshFormat::obj).positions.size(), 6u);
  LoadOptions weld;
  weld.weld = true;
  const TriangleSoup s = from_text(text, MeshFormat::obj, weld);
  EXPECT_EQ(s.positions.size(), 4u);
  EXPECT_EQ(s.triangles[1], (std::array<int, 3>{1, 3, 2}));
}

INSTANTIATE_TEST_SUITE_P(DataMeshes, MeshIoDataFile, ::testing::ValuesIn(bcs_test::test_meshes()), bcs_test::test_mesh_name);
INSTANTIATE_TEST_SUITE_P(DataMeshes, MeshIoClosedDataFile, ::testing::ValuesIn(bcs_test::closed_test_meshes()),
                         bcs_test::test_mesh_name);
