// The bad-input corpus (tests/bad_inputs/): every file (a mesh, a .rosy field, a .map cover
// map) gives a ParseError whose one-line message names the file and says what is wrong. Large cases (garbage, huge polygons, deep
// glTF hierarchies) are generated in a temp folder; a fuzz-style test truncates and corrupts
// valid files at many offsets and accepts only ParseError or a well-formed mesh.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/cover/cover_map_file.h"
#include "core/field/rosy_file.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/primitives.h"
#include "tests/core/io_test_files.h"
#include "tests/core/test_meshes.h"

using namespace bcs;
using bcs::test::file_bytes;
using bcs::test::temp_dir;

namespace {

const std::string kData = BCS_TEST_DATA_DIR;
const std::string kBad = std::string(BCS_TEST_DATA_DIR) + "/../bad_inputs";

struct Case {
  const char* file;
  const char* phrase;  // the message must contain it
};

const Case kCorpus[] = {
    {"obj_index_out_of_range.obj", "obj_index_out_of_range.obj:4: face index 9 is out of range: the file has 3 vertices"},
    {"obj_index_zero.obj", ":4: face index 0: OBJ indices start at 1"},
    {"obj_negative_before_first.obj", ":4: face index -5 refers before the first vertex"},
    {"obj_face_two_vertices.obj", ":4: face has 2 vertices; a face needs at least 3"},
    {"obj_bad_coordinate.obj", ":2: vertex coordinate 'abc' is not a number"},
    {"obj_vertex_two_coords.obj", ":1: vertex has 2 coordinates, needs x y z"},
    {"obj_bad_corner.obj", ":4: face corner '1/a' is not an index"},
    {"obj_unknown_statement.obj", ":4: unknown OBJ statement 'face'"},
    {"obj_no_faces.obj", "no faces found (3 vertices)"},
    {"obj_only_comments.obj", "no faces found (0 vertices)"},
    {"obj_nul_byte.obj", "byte 13: NUL byte in an OBJ file"},
    {"obj_huge_index.obj", ":4: face corner '99999999999999999999' is not an index"},
    {"obj_empty.obj", "obj_empty.obj: file is empty"},
    {"off_no_header.off", ":1: not an OFF file: it must start with OFF"},
    {"off_truncated_vertices.off", "file ends after 2 of the 4 vertices the header declares"},
    {"off_truncated_faces.off", "file ends after 1 of the 4 faces the header declares"},
    {"off_counts_lie.off", ":2: header declares 4 vertices and 1 faces but only 12 bytes follow"},
    {"off_huge_counts.off", ":2: header declares 2147483647 vertices and 2147483647 faces but only 6 bytes follow"},
    {"off_negative_count.off", ":2: vertex count '-4' is not a non-negative integer"},
    {"off_index_out_of_range.off", ":7: face 0 refers to vertex 4, out of range: the file has 4 vertices"},
    {"off_negative_index.off", ":7: face 0 refers to vertex -1, out of range"},
    {"off_face_two_vertices.off", ":7: face 0 has 2 vertices; a face needs at least 3"},
    {"off_absurd_polygon.off", ":7: face 0 declares 1000000000 vertices but the line is far too short"},
    {"off_face_missing_indices.off", ":7: face 0 declares 4 vertices but the line has only 3 indices"},
    {"off_extra_data.off", ":8: more data after the 1 faces the header declares"},
    {"off_4d.off", ":1: '4OFF': only 3D OFF files are supported"},
    {"off_binary.off", "binary OFF is not supported"},
    {"off_missing_counts.off", "the counts 'V F E' are missing"},
    {"off_bad_coordinate.off", ":4: vertex coordinate 'x' is not a number"},
    {"off_vertex_two_coords.off", ":3: vertex 0 has 2 coordinates, needs x y z"},
    {"off_empty.off", "off_empty.off: file is empty"},
    {"ply_not_ply.ply", "not a PLY file: it must start with the line 'ply'"},
    {"ply_no_end_header.ply", "the PLY header has no end_header line"},
    {"ply_no_format.ply", "the PLY header has no format line"},
    {"ply_unknown_format.ply", ":2: unknown PLY format 'binary_middle_endian'"},
    {"ply_unknown_type.ply", ":4: unknown property type 'float128'"},
    {"ply_huge_vertex_count_binary.ply", "header declares 2147483647 items of element 'vertex'"},
    {"ply_too_many_vertices.ply", ":3: too many vertices (2147483648)"},
    {"ply_huge_face_count_ascii.ply", "header declares 4000000000000 items of element 'face'"},
    {"ply_huge_face_count_binary.ply", "header declares 1099511627776 items of element 'face'"},
    {"ply_truncated_binary.ply", "byte 205: list of 3 entries in element 'face' item 0 of 1 runs past the end"},
    {"ply_truncated_ascii.ply", ":15: file ends in element 'face' item 1 of 2"},
    {"ply_index_out_of_range_binary.ply", "face 0 refers to vertex 3, out of range: the file has 3 vertices"},
    {"ply_negative_index_binary_be.ply", "face 0 refers to vertex -1, out of range"},
    {"ply_negative_index_ascii.ply", ":13: face 0 refers to vertex -2, out of range"},
    {"ply_face_two_vertices.ply", ":13: face 0 has 2 vertices; a face needs at least 3"},
    {"ply_huge_list_binary.ply", "list of 4000000000 entries in element 'face' item 0 of 1 runs past the end"},
    {"ply_negative_list_length.ply", "negative list length in element 'face' item 0 of 1"},
    {"ply_no_vertex_z.ply", ":3: the vertex element has no 'z' property"},
    {"ply_no_vertex_element.ply", "the PLY header has no 'vertex' element"},
    {"ply_face_without_indices.ply", ":7: the face element has no 'vertex_indices' list property"},
    {"ply_property_before_element.ply", ":3: property before any element"},
    {"ply_extra_data_ascii.ply", ":14: more data after the last element the header declares"},
    {"ply_extra_bytes_binary.ply", "13 bytes after the last element the header declares"},
    {"ply_list_count_float.ply", ":8: list count type 'float' is not an integer type"},
    {"ply_non_integer_index_ascii.ply", ":13: '1.5' in element 'face' item 0 of 1 is not an integer"},
    {"ply_bad_number_ascii.ply", ":11: 'zero' in element 'vertex' item 1 of 3 is not a number"},
    {"ply_no_faces.ply", "no faces found (3 vertices)"},
    {"ply_negative_count.ply", ":3: element count '-3' is not a non-negative integer"},
    {"ply_unknown_keyword.ply", ":3: unknown PLY header keyword 'elemental'"},
    {"ply_empty.ply", "ply_empty.ply: file is empty"},
    {"gltf_not_json.gltf", "invalid glTF: "},
    {"gltf_no_meshes.gltf", "no triangle primitives in the file"},
    {"gltf_accessor_count_huge.gltf", "accessor 0) declares 2147483647 elements, more than its buffer view's 48 bytes hold"},
    {"gltf_index_count_huge.gltf", "accessor 1) declares 4294967295 elements, more than its buffer view's 12 bytes hold"},
    {"gltf_view_past_buffer.gltf", "buffer view 1 runs past the end of its buffer (60 bytes)"},
    {"gltf_index_out_of_range.gltf", "mesh 0 primitive 0: index 4 (entry 5) is out of range: the primitive has 4 vertices"},
    {"gltf_missing_bin.gltf", "missing_buffer.bin"},
    {"gltf_node_cycle.gltf", "node 0 is its own ancestor (a cycle in the node hierarchy)"},
    {"gltf_no_position.gltf", "mesh 0 primitive 0 has no POSITION attribute"},
    {"gltf_bad_accessor_index.gltf", "mesh 0 primitive 0 POSITION refers to accessor 7, which does not exist"},
    {"gltf_points_only.gltf", "no triangle primitives in the file (points and lines are not surfaces)"},
    {"gltf_wrong_position_type.gltf", "POSITION (accessor 0) has the wrong element type"},
    {"gltf_bad_base64.gltf", "invalid glTF: "},
    {"gltf_empty.gltf", "gltf_empty.gltf: file is empty"},
    {"glb_bad_magic.glb", "invalid GLB: Invalid magic."},
    {"glb_length_lies.glb", "invalid GLB: Invalid glTF binary."},
    {"glb_empty.glb", "glb_empty.glb: file is empty"},
    {"unknown_extension.stl", "unknown mesh format '.stl': use .obj, .off, .ply, .gltf or .glb"},
    {"no_extension", "unknown mesh format '(no extension)'"},
    // Found by fuzzing (tests/fuzz): a value quoted in the message keeps it one short line.
    {"rosy_carriage_return_in_count.rosy", "rosy_carriage_return_in_count.rosy:1: first line must be `rosy N F`"},
    {"rosy_long_number.rosy", ":1: N must be a whole number from 1 to 100000, got '777777777777777777777777777777'"},
    // Found by fuzzing: a buffer URI with a CR in it, quoted by the loader's message.
    {"gltf_uri_carriage_return.gltf", "data:application/octet-st"},
};

// The message of the ParseError reading `path` throws ("" if it does not throw one): a field
// file (.rosy), a cover map (.map) or else a mesh.
std::string parse_error(const std::string& path, const LoadOptions& options = {}) {
  try {
    const auto ext = std::filesystem::path(path).extension();
    if (ext == ".rosy") read_rosy_file(path);
    else if (ext == ".map") read_cover_map(path);
    else read_mesh(path, options);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

std::string memory_parse_error(std::span<const std::uint8_t> bytes, MeshFormat format, const std::string& name) {
  try {
    read_mesh_from_memory(bytes, format, name);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}



void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

void expect_one_line(const std::string& message) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_LT(message.size(), 400u) << message;
}

}  // namespace

TEST(BadInput, EveryCorpusFileGivesItsParseError) {
  for (const auto& c : kCorpus) {
    SCOPED_TRACE(c.file);
    const std::string path = kBad + "/" + c.file;
    ASSERT_TRUE(std::filesystem::exists(path));
    const std::string message = parse_error(path);
    EXPECT_EQ(message.rfind(path, 0), 0u) << "message does not start with the path: " << message;
    EXPECT_NE(message.find(c.phrase), std::string::npos) << "got: " << message;
    expect_one_line(message);
  }
}

TEST(BadInput, EveryCorpusFileIsListed) {
  for (const auto& entry : std::filesystem::directory_iterator(kBad)) {
    const std::string name = entry.path().filename().string();
    if (name == "README.md") continue;
    bool listed = false;
    for (const auto& c : kCorpus) listed = listed || name == c.file;
    EXPECT_TRUE(listed) << name << " is in tests/bad_inputs but not in this test's table";
  }
}

TEST(BadInput, MemoryLoadsGiveTheSameMessagesWithTheBufferName) {
  for (const auto& c : kCorpus) {
    const std::string path = kBad + "/" + c.file;
    MeshFormat format;
    try {
      format = mesh_format_from_path(path);
    } catch (const ParseError&) {
      continue;  // unknown extensions have no format to load from memory
    }
    if (std::string(c.file) == "gltf_missing_bin.gltf") continue;  // external: see below
    SCOPED_TRACE(c.file);
    const std::string message = memory_parse_error(file_bytes(path), format, c.file);
    EXPECT_EQ(message.rfind(c.file, 0), 0u) << message;
    EXPECT_NE(message.find(c.phrase), std::string::npos) << "got: " << message;
  }
  const std::string message =
      memory_parse_error(file_bytes(kBad + "/gltf_missing_bin.gltf"), MeshFormat::gltf, "upload.gltf");
  EXPECT_NE(message.find("missing_buffer.bin"), std::string::npos) << message;
  EXPECT_NE(message.find("a memory load cannot read"), std::string::npos) << message;
}

TEST(BadInput, MissingFileDirectoryAndEmptyBuffer) {
  EXPECT_EQ(parse_error(kBad + "/does_not_exist.obj"), kBad + "/does_not_exist.obj: no such file");
  EXPECT_EQ(parse_error(kData), kData + ": is a directory, not a mesh file");
  const auto dir = temp_dir();
  std::filesystem::create_directories(dir / "looks_like.obj");
  EXPECT_NE(parse_error((dir / "looks_like.obj").string()).find("is a directory"), std::string::npos);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(memory_parse_error({}, MeshFormat::ply, "upload.ply"), "upload.ply: file is empty");
}

TEST(BadInput, GeneratedBinaryGarbageIsRefusedByEveryReader) {
  std::mt19937 rng(1234);
  std::string garbage(1 << 16, '\0');
  for (char& c : garbage) c = static_cast<char>(rng());
  const std::pair<MeshFormat, const char*> expected[] = {
      {MeshFormat::obj, "NUL byte in an OBJ file"},
      {MeshFormat::off, "NUL byte in an OFF file"},
      {MeshFormat::ply, "not a PLY file"},
      {MeshFormat::gltf, "invalid glTF"},
      {MeshFormat::glb, "invalid GLB: Invalid magic."}};
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(garbage.data()), garbage.size());
  for (const auto& [format, phrase] : expected) {
    const std::string message = memory_parse_error(bytes, format, "garbage");
    EXPECT_NE(message.find(phrase), std::string::npos) << message;
    expect_one_line(message);
  }
  // Text garbage without NUL bytes.
  std::string text(1 << 16, ' ');
  for (char& c : text) c = static_cast<char>(33 + rng() % 94);
  const std::span<const std::uint8_t> tb(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  EXPECT_NE(memory_parse_error(tb, MeshFormat::obj, "g").find("unknown OBJ statement"), std::string::npos);
  EXPECT_NE(memory_parse_error(tb, MeshFormat::off, "g").find("not an OFF file"), std::string::npos);
}

TEST(BadInput, GeneratedHugeCasesFailFastOrLoad) {
  const auto dir = temp_dir();
  // A 40-byte binary PLY claiming 2^31-1 vertices: refused from the byte count, no allocation.
  const std::string lie = "ply\nformat binary_little_endian 1.0\nelement vertex 2147483647\nproperty float x\n"
                          "property float y\nproperty float z\nend_header\n";
  write_bytes(dir / "lie.ply", lie + std::string(12, '\0'));
  EXPECT_NE(parse_error((dir / "lie.ply").string()).find("only 12 bytes are left"), std::string::npos);
  // A polygon with 100000 corners is legal: 99998 fan triangles.
  std::string big = "OFF\n100000 1 0\n";
  for (int i = 0; i < 100000; ++i) big += std::to_string(i % 317) + " " + std::to_string(i / 317) + " 0\n";
  big += "100000";
  for (int i = 0; i < 100000; ++i) big += " " + std::to_string(i);
  write_bytes(dir / "big.off", big + "\n");
  const TriangleSoup s = read_mesh((dir / "big.off").string());
  EXPECT_EQ(s.triangles.size(), 99998u);
  EXPECT_EQ(s.triangles.back(), (std::array<int, 3>{0, 99998, 99999}));
  // A glTF node chain 5000 deep is refused, not a stack overflow.
  std::string nodes = "[";
  for (int i = 0; i < 5000; ++i) nodes += std::string(i ? "," : "") + "{\"children\":[" + std::to_string(i + 1) + "]}";
  nodes += ",{\"mesh\":0}]";
  const std::string deep = R"({"asset":{"version":"2.0"},"nodes":)" + nodes +
                           R"(,"scenes":[{"nodes":[0]}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
                           R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
                           R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
                           R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" +
                           std::string(48, 'A') + R"("}]})";
  write_bytes(dir / "deep.gltf", deep);
  EXPECT_NE(parse_error((dir / "deep.gltf").string()).find("node hierarchy deeper than 1000"), std::string::npos);
  // A very long OBJ line of out-of-range indices.
  std::string line = "v 0 0 0\nf";
  for (int i = 0; i < 200000; ++i) line += " 2";
  write_bytes(dir / "long.obj", line + "\n");
  EXPECT_NE(parse_error((dir / "long.obj").string()).find(":2: face index 2 is out of range"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// Truncations and byte corruptions of valid files in every format: a reader may succeed (then
// every index is in range) or throw ParseError; any other exception or a crash is a bug.
TEST(BadInput, FuzzedFilesGiveOnlyParseErrorsOrWellFormedMeshes) {
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> seeds;
  for (const char* f : {"genus0_tet.obj", "genus1_bob_small.ply", "genus0_box_khronos.gltf"})
    seeds.emplace_back(f, file_bytes(bcs_test::test_mesh(f).path()));
  const TriangleSoup ico = make_icosphere(80);
  const std::string obj = obj_string(ico);
  seeds.emplace_back("ico.obj", std::vector<std::uint8_t>(obj.begin(), obj.end()));
  seeds.emplace_back("ico.ply", ply_binary_bytes(ico));
  seeds.emplace_back("ico.glb", glb_bytes(ico, {}));
  std::string off = "OFF\n" + std::to_string(ico.positions.size()) + " " + std::to_string(ico.triangles.size()) + " 0\n";
  for (const auto& p : ico.positions) off += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
  for (const auto& t : ico.triangles) off += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  seeds.emplace_back("ico.off", std::vector<std::uint8_t>(off.begin(), off.end()));
  std::string ascii_ply = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(ico.positions.size()) +
                          "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                          std::to_string(ico.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  ascii_ply += off.substr(off.find('\n', 4) + 1);
  seeds.emplace_back("ico_ascii.ply", std::vector<std::uint8_t>(ascii_ply.begin(), ascii_ply.end()));

  std::mt19937 rng(42);
  int runs = 0, parse_errors = 0;
  auto attempt = [&](const std::string& name, const std::vector<std::uint8_t>& bytes) {
    ++runs;
    try {
      const TriangleSoup s = read_mesh_from_memory(bytes, mesh_format_from_path(name), name);
      ASSERT_FALSE(s.triangles.empty());
      for (const auto& t : s.triangles)
        for (int c : t) ASSERT_TRUE(c >= 0 && c < static_cast<int>(s.positions.size())) << name;
    } catch (const ParseError& e) {
      ++parse_errors;
      ASSERT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      FAIL() << name << ": not a ParseError: " << e.what();
    }
  };
  const std::uint8_t nasty[] = {0, 0xff, '\n', ' ', '-', '9', '/', '"', '{', 0x7f};
  for (const auto& [name, bytes] : seeds) {
    SCOPED_TRACE(name);
    const size_t n = bytes.size();
    for (int k = 0; k < 150; ++k) {  // truncations, denser near the start (headers)
      const size_t cut = k < 75 ? std::min<size_t>(n - 1, k * 7) : rng() % n;
      attempt(name, std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + cut));
    }
    for (int k = 0; k < 300; ++k) {  // one to four corrupted bytes
      std::vector<std::uint8_t> b = bytes;
      const int changes = 1 + rng() % 4;
      for (int c = 0; c < changes; ++c) {
        const size_t at = k < 100 ? rng() % std::min<size_t>(n, 400) : rng() % n;
        b[at] = rng() % 2 ? nasty[rng() % sizeof nasty] : static_cast<std::uint8_t>(rng());
      }
      attempt(name, b);
    }
  }
  EXPECT_EQ(runs, 8 * 450);
  EXPECT_GT(parse_errors, runs / 3);  // the corruptions really are caught
}
