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

#include "core/animate/inflation_params.h"
#include "core/common/enum_names.h"
#include "core/cover/edit_cut_graph.h"
#include "core/field/singularity_edits.h"
#include "core/mesh/repair/repair.h"
#include "core/mesh/triangle_soup.h"
#include "core/realize/deformation.h"
#include "core/realize/laplacian_connection.h"
#include "core/realize/layer_transform.h"
#include "core/realize/realization.h"
#include "core/realize/tube_base.h"
#include "core/realize/tube_layout.h"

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
  bool operator==(const MeshSource&) const = default;  // the same bytes by the same pointer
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

// The tube realization's choices (docs/realization.md, "Tubes and docking stations").
struct TubeParams {
  // Singular vertices per component of the essential cut graph (ids of the input mesh, which
  // the field's refinement keeps); empty: the grouping rearrange_cut_graph chooses. Figure 12
  // groups the same four two ways.
  std::vector<std::vector<int>> groups;
  int routing_rounds = TubeOptions{}.routing_rounds;  // of the default layout's tubes
  // The user's layout (stations moved, tubes re-routed, layers dragged); none: the default
  // one, routed. A change of field, N or groups makes it stale: Scene::edit drops it then.
  std::optional<TubeLayout> layout;
  bool operator==(const TubeParams&) const = default;
};

// A deformation of the realization by handles (deformation.h): cover face ids of the
// realized cover per handle (for tubes, of the cover on the refined base) and one motion per
// handle. Empty: no deformation. Stale (dropped) when the realized cover changes.
struct DeformationParams {
  std::vector<std::vector<int>> handles;
  std::vector<HandleMotion> motions;
  bool operator==(const DeformationParams&) const = default;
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
  // The layer layout: the realization mode, the explode amount and the per-layer transforms
  // (for colocated, stacked and laplacian; the tube realization places its layers in its
  // own layout, tubes.layout).
  RealizationMode realization = RealizationMode::colocated;
  double explode = 0;                     // 0 = colocated .. 1 = fully separated
  std::vector<LayerTransform> layer_transforms;  // per layer (missing = identity)
  // The realization's own parameters (core/scene/realization_stage.h builds it from them).
  double connection_threshold = kDefaultConnectionThreshold;  // laplacian: in bounding radii of the cover base
  TubeParams tubes;
  DeformationParams deformation;
  // The animation of the realization (core/animate/inflation_params.h): kind none, or a
  // ramification point (a cover vertex of the realized cover; -1: the first one) or a handle
  // loop inflated to t. Stale (dropped) when the realized cover changes, as handles are.
  InflationParams animation;
  std::string view_json;                  // opaque camera/view state of the app, kept verbatim
  bool operator==(const SceneParams&) const = default;
};

// The realization's parameters in one value, as the realization stage reads them.
struct RealizationParams {
  RealizationMode mode = RealizationMode::colocated;
  double explode = 0;
  std::vector<LayerTransform> layer_transforms;
  double threshold = kDefaultConnectionThreshold;
  TubeParams tubes;
  DeformationParams deformation;
  InflationParams animation;
  bool operator==(const RealizationParams&) const = default;
};
RealizationParams realization_params(const SceneParams& p);

// JSON with "schema": 1 (a user's mesh file goes in mesh.data_base64, binary or not); the
// realization is written under "realization" (mode, explode, transforms, threshold, and
// "tubes", "deformation" and "animation" when set) and read from it or from the "layers" key of older
// files and links (mode, explode, transforms). A scene may instead name one of the
// realization presets ("preset": "sphere-6", realization_presets.h): it loads as
// preset_scene_params gives it, and a "realization" key beside it changes its realization.
// from_json throws Error (one line: which key is wrong and why); it never returns partial
// parameters.
std::string scene_to_json(const SceneParams& p, bool include_mesh_data = true);
SceneParams scene_from_json(const std::string& json);

}  // namespace bcs
