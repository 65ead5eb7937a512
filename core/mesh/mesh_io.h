#pragma once
// Reading and writing meshes. Ids are a contract other tools read: vertex ids are 0-based in
// file order (after welding), faces in file order, a polygon fan-triangulated from its first
// vertex into consecutive faces. Readers throw ParseError with one line naming the file, the
// line or byte offset, and what is wrong; they never trust a declared count for allocation.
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
  // Merge vertices closer than weld_tolerance * bounding-box diagonal. glTF input is always
  // welded (it splits vertices at seams); other formats only when asked (--weld).
  bool weld = false;
  double weld_tolerance = 1e-6;
};

TriangleSoup read_mesh(const std::string& path, const LoadOptions& options = {});
// The browser hands bytes, not paths. `name` is used in messages and as the mesh name.
TriangleSoup read_mesh_from_memory(std::span<const std::uint8_t> bytes, MeshFormat format,
                                   const std::string& name, const LoadOptions& options = {});

// Exact topology (vertex and face ids preserved): OBJ text and binary little-endian PLY.
void write_obj(const std::string& path, const TriangleSoup& mesh);
void write_ply_binary(const std::string& path, const TriangleSoup& mesh);
std::string obj_string(const TriangleSoup& mesh);
// For viewers: glTF binary with per-face RGB colours in [0,1] (vertices are split per face,
// so a .glb is not read back as topology). `face_colors` may be empty (plain grey).
void write_glb(const std::string& path, const TriangleSoup& mesh,
               const std::vector<std::array<float, 3>>& face_colors);
std::vector<std::uint8_t> glb_bytes(const TriangleSoup& mesh,
                                    const std::vector<std::array<float, 3>>& face_colors);
// Chooses the writer by extension (.obj, .ply, .glb); throws Error for anything else.
void write_mesh(const std::string& path, const TriangleSoup& mesh,
                const std::vector<std::array<float, 3>>& face_colors = {});

}  // namespace bcs
