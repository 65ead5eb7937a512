#pragma once
// Everything a user chooses, and nothing computed: the mesh (a reference to a built-in or
// shipped sample, or the data of a file the user opened), N, the field design, the cut-graph
// seed, the layer layout. A scene is exactly its parameters: undo/redo snapshots them, and
// the JSON (and the URL form of it) serialises them. Computed stages live in Scene.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/cover/edit_cut_graph.h"
#include "core/field/singularity_edits.h"
#include "core/mesh/triangle_soup.h"
#include "core/realize/layer_transform.h"

namespace bcs {

struct MeshSource {
  std::string kind = "primitive";  // "primitive" | "sample" | "file"
  std::string name = "torus";      // primitive name, sample file name, or the user's file name
  int faces = 1200;                // primitives only
  // The file's bytes: serialised for "file"; for "sample" only kept in memory (for undo), since
  // the app can fetch the sample again by name.
  std::shared_ptr<const std::string> data;
};

struct SceneParams {
  MeshSource mesh;
  int N = 2;
  std::string field_mode = "prescribed";  // "prescribed" | "smoothest"
  SingularitySet singularities;           // prescribed mode (vertex ids of the mesh as read)
  std::vector<std::optional<int>> holonomy;  // per generator; empty entry = smoothest choice
  int seed_face = -1;                     // -1: automatic (farthest from singularities)
  // Cut-graph edits, replayed in order on the grown cut graph; ids of the cover's base (the
  // field's mesh with singular edges split). A change of field or seed makes them stale:
  // Scene::edit drops them then.
  std::vector<CutGraphEdit> cut_edits;
  std::string layers = "colocated";       // "colocated" | "stacked"
  double explode = 0;                     // 0 = colocated .. 1 = fully separated
  std::vector<LayerTransform> layer_transforms;  // per layer (missing = identity)
  std::string view_json;                  // opaque camera/view state of the app, kept verbatim
};

// JSON with "schema": 1 (a user's mesh file goes in mesh.data_base64, binary or not). from_json throws Error (one line: which key is wrong and why); it
// never returns partial parameters.
std::string scene_to_json(const SceneParams& p, bool include_mesh_data = true);
SceneParams scene_from_json(const std::string& json);

}  // namespace bcs
