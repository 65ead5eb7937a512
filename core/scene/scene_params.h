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

#include "core/common/enum_names.h"
#include "core/cover/edit_cut_graph.h"
#include "core/field/singularity_edits.h"
#include "core/mesh/repair/repair.h"
#include "core/mesh/triangle_soup.h"
#include "core/realize/layer_transform.h"
#include "core/realize/realization.h"

namespace bcs {

enum class MeshSourceKind { primitive, sample, file };
inline constexpr EnumName<MeshSourceKind> kMeshSourceKindNames[] = {
    {MeshSourceKind::primitive, "primitive"},
    {MeshSourceKind::sample, "sample"},
    {MeshSourceKind::file, "file"},
};

struct MeshSource {
  MeshSourceKind kind = MeshSourceKind::primitive;
  std::string name = "torus";  // primitive name, sample file name, or the user's file name
  int faces = 1200;            // primitives only
  // The file's bytes, the one way they reach the scene (samples and files alike): serialised
  // for a file; for a sample only kept in memory (for undo), since the app can fetch the
  // sample again by name. Unused for a primitive.
  std::shared_ptr<const std::string> data;
  // Repairs run on the soup as read (a page's "Fill 1 hole and open"; apply_repairs' order).
  RepairOptions repairs;
};

enum class FieldMode {
  prescribed,  // the singularities and holonomies of SceneParams
  smoothest,   // the globally smoothest field (singularities measured, not chosen)
};
inline constexpr EnumName<FieldMode> kFieldModeNames[] = {
    {FieldMode::prescribed, "prescribed"},
    {FieldMode::smoothest, "smoothest"},
};

// The singularities as the user placed them and the N they were placed at. A change of N
// derives SceneParams::singularities from it (rescale_for_n), so the field after any sequence
// of N changes depends only on the design and the last N.
struct FieldDesign {
  int N = 2;
  SingularitySet singularities;
  friend bool operator==(const FieldDesign&, const FieldDesign&) = default;
};

struct SceneParams {
  MeshSource mesh;
  int N = 2;
  FieldMode field_mode = FieldMode::prescribed;
  SingularitySet singularities;           // prescribed mode (vertex ids of the input mesh)
  // Set while N differs from the N the singularities were placed at (Scene::set_n); any other
  // change of the singularities makes them the design again and drops it (Scene::edit).
  std::optional<FieldDesign> design;
  std::vector<std::optional<int>> holonomy;  // per generator; empty entry = smoothest choice
  int seed_face = -1;                     // -1: automatic (farthest from singularities)
  // Cut-graph edits, replayed in order on the grown cut graph; ids of the cover base (the
  // field mesh with singular edges split). A change of field or seed makes them stale:
  // Scene::edit drops them then.
  std::vector<CutGraphEdit> cut_edits;
  // The layer layout: the realization mode (colocated or stacked until the realization stage
  // lands, parse_scene_realization_mode), the explode amount and the per-layer transforms.
  RealizationMode realization = RealizationMode::colocated;
  double explode = 0;                     // 0 = colocated .. 1 = fully separated
  std::vector<LayerTransform> layer_transforms;  // per layer (missing = identity)
  std::string view_json;                  // opaque camera/view state of the app, kept verbatim
};

// JSON with "schema": 1 (a user's mesh file goes in mesh.data_base64, binary or not); the
// layer layout is written under "realization" and read from it or from the "layers" key of
// older files and links (same fields). scene_from_json throws Error (one line: which key is wrong
// and why); it never returns partial parameters.
std::string scene_to_json(const SceneParams& p, bool include_mesh_data = true);
SceneParams scene_from_json(const std::string& json);

}  // namespace bcs
