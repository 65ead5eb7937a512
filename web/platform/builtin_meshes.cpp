#include "web/platform/builtin_meshes.h"

#include "core/common/error.h"
#include "core/common/quoted.h"
#include "core/mesh/primitives.h"

namespace bcs::web {

const std::vector<std::string>& builtin_mesh_names() {
  static const std::vector<std::string> names = {"torus", "icosphere"};
  return names;
}

// Small defaults: SwiftShader (CI, machines without a GPU) draws them fast.
int default_face_count(const std::string& name) { return name == "torus" ? 2048 : 1280; }

TriangleSoup make_builtin_mesh(const std::string& name, int target_faces) {
  if (name == "torus") return make_torus(target_faces);
  if (name == "icosphere") return make_icosphere(target_faces);
  std::string known;
  for (const auto& n : builtin_mesh_names()) known += (known.empty() ? "" : ", ") + n;
  throw Error("there is no built-in mesh called " + quoted(name) + ": choose one of " + known);
}

}  // namespace bcs::web
