#pragma once
// The surfaces the app can show without a file: names in menu order, built by core.
#include <string>
#include <vector>

#include "core/mesh/triangle_soup.h"

namespace bcs::web {

const std::vector<std::string>& builtin_mesh_names();  // "torus", "icosphere", ...
int default_face_count(const std::string& name);
// Throws bcs::Error for an unknown name (listing the known ones) or a resolution core rejects.
TriangleSoup make_builtin_mesh(const std::string& name, int target_faces);

}  // namespace bcs::web
