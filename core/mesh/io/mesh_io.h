#pragma once
// Reading and writing meshes. Ids are a contract other tools read: vertex ids are 0-based in
// file order (after welding), faces in file order, a polygon fan-triangulated from its first
// vertex into consecutive faces.
//
// Readers: OBJ, OFF, PLY (ASCII and binary, either endianness), glTF 2.0 (.gltf with embedded
// or external buffers, .glb: every triangle primitive of the default scene, node transforms
// applied). They throw ParseError only, with one line `SOURCE:LINE: what is wrong` (or
// `SOURCE: byte N: ...` for binary data, `SOURCE: ...` for the whole file): missing file,
// directory, unknown extension, "file is empty", syntax, truncation, counts that the bytes
// cannot hold (refused before allocating), out-of-range or 0 OBJ indices, faces with fewer
// than 3 vertices, files without faces. They do NOT reject degenerate or repeated-vertex
// faces, non-manifold input, unused vertices, or NaN/Inf coordinates: those are kept as read
// so that validation can report them.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/mesh/triangle_soup.h"

namespace bcs {

enum class MeshFormat { obj, off, ply, gltf, glb };

// By extension, case-insensitive (.obj .off .ply .gltf .glb); throws ParseError otherwise.
MeshFormat mesh_format_from_path(const std::string& path);

struct LoadOptions {
  // Merge vertices closer than weld_tolerance * bounding-box diagonal (see
  // core/mesh/repair/weld.h). glTF input is always welded (it splits vertices at seams) unless
  // keep_gltf_seams; other formats only when `weld` is set (--weld).
  bool weld = false;
  double weld_tolerance = 1e-6;
  bool keep_gltf_seams = false;  // glTF vertices as stored (for inspecting a file)
};

// The mesh is named after the file stem (or `name`'s stem for memory buffers).
TriangleSoup read_mesh(const std::string& path, const LoadOptions& options = {});
// The browser hands bytes, not paths. `name` is used in messages and as the mesh name. A
// .gltf whose buffers are external files cannot be read from memory (ParseError says so).
TriangleSoup read_mesh_from_memory(std::span<const std::uint8_t> bytes, MeshFormat format,
                                   const std::string& name, const LoadOptions& options = {});

// Exact topology (vertex and face ids preserved, positions to the last bit): OBJ text and
// binary little-endian PLY (double coordinates, int indices). Throw Error if the file
// cannot be written.
void write_obj(const std::string& path, const TriangleSoup& mesh);
void write_ply_binary(const std::string& path, const TriangleSoup& mesh);
std::string obj_string(const TriangleSoup& mesh);
std::vector<std::uint8_t> ply_binary_bytes(const TriangleSoup& mesh);
// For viewers: glTF binary with per-face RGB colours in [0,1] (vertices are split per face,
// so a .glb is not read back as topology). `face_colors` may be empty (plain grey), else one
// per face. Throws Error on a size mismatch or non-finite coordinates (glTF cannot hold them).
void write_glb(const std::string& path, const TriangleSoup& mesh,
               const std::vector<std::array<float, 3>>& face_colors);
std::vector<std::uint8_t> glb_bytes(const TriangleSoup& mesh,
                                    const std::vector<std::array<float, 3>>& face_colors);
// Chooses the writer by extension (.obj, .ply, .glb); throws Error for anything else.
// `face_colors` is used by .glb only.
void write_mesh(const std::string& path, const TriangleSoup& mesh,
                const std::vector<std::array<float, 3>>& face_colors = {});

}  // namespace bcs
