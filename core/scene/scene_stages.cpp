#include "core/scene/scene_stages.h"

#include <chrono>
#include <span>

#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/field/designed_field.h"
#include "core/field/face_frames.h"
#include "core/field/transport.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/primitives.h"
#include "core/mesh/repair/require_closed_manifold.h"

namespace bcs {

std::shared_ptr<MeshStage> read_soup_stage(const MeshSource& src, const std::string* sample_bytes) {
  auto st = std::make_shared<MeshStage>();
  if (src.kind == "primitive") {
    st->soup = make_primitive(src.name, src.faces);
  } else {
    const std::string* bytes = src.data ? src.data.get() : sample_bytes;
    if (!bytes) throw Error("the sample mesh \"" + src.name + "\" was not provided to the scene");
    const auto* p = reinterpret_cast<const std::uint8_t*>(bytes->data());
    LoadOptions load;  // glTF is welded by the reader itself
    st->soup = read_mesh_from_memory(std::span<const std::uint8_t>(p, bytes->size()), mesh_format_from_path(src.name),
                                     src.name, load);
  }
  return st;
}

void validate_mesh_stage(MeshStage& m) { m.base = require_closed_manifold(m.soup); }

void generators_mesh_stage(MeshStage& m) { m.generators = homology_generators(m.base).dual_loops; }

bool factorise_mesh_stage(MeshStage& m, double budget_ms) {
  if (!m.solver) m.solver = std::make_unique<PrescribedFieldSolver>(m.base, m.generators, Factorise::in_steps);
  return m.solver->prepare(budget_ms);
}

std::shared_ptr<FieldStage> designed_field_stage(const MeshStage& m, const SceneParams& p) {
  auto st = std::make_shared<FieldStage>();
  std::vector<std::optional<int>> hol = p.holonomy;
  hol.resize(m.generators.size());
  DesignedField d = design_field(m.base, m.generators, *m.solver, p.N, p.singularities, hol);
  st->mesh = std::move(d.mesh);
  st->generators = std::move(d.generators);
  st->field = std::move(d.field);
  st->faces_added = d.faces_added;
  st->analysis = std::move(d.analysis);
  return st;
}

std::shared_ptr<FieldStage> smoothest_field_stage(const MeshStage& m, const RosyField& field) {
  auto st = std::make_shared<FieldStage>();
  st->field = field;
  st->mesh = m.base;
  st->generators = m.generators;
  st->analysis = analyze_field(st->mesh, m.solver->transport(), m.solver->angle_defects(), st->field, st->generators);
  return st;
}

void cover_safe_base_step(CoverBuild& b, const SurfaceMesh& base, const RosyField& field, const std::vector<int>& k,
                          std::int64_t memory_limit_mb) {
  const auto t0 = std::chrono::steady_clock::now();
  CoverStage& st = b.stage;
  st.safe = split_singular_edges(base, field, k);
  check_cover_memory(field.N, st.safe.mesh.num_faces(), memory_limit_mb);
  const FaceFrames fr = face_frames(st.safe.mesh);
  b.matching = principal_matching(st.safe.mesh, edge_transport(st.safe.mesh, fr), st.safe.field);
  st.safe_ms = ms_since(t0);
}

void cover_stitch_step(CoverBuild& b, int seed_face, const std::vector<CutGraphEdit>& cut_edits) {
  const auto t0 = std::chrono::steady_clock::now();
  CoverStage& st = b.stage;
  st.cut = grow_cut_graph(st.safe.mesh, b.matching, st.safe.k, seed_face);
  for (size_t i = 0; i < cut_edits.size(); ++i) {
    try {
      st.cut = apply_cut_graph_edit(st.safe.mesh, st.cut, st.safe.k, cut_edits[i]);
    } catch (const CoverError& e) {
      throw CoverError("cut-graph edit " + std::to_string(i + 1) + " of " + std::to_string(cut_edits.size()) +
                       " does not fit this scene: " + e.what());
    }
  }
  st.cover = build_cover(st.safe.mesh, st.cut, st.safe.k);
  st.build_ms = ms_since(t0);
}

void cover_verify_structure_step(CoverBuild& b) {
  const auto t0 = std::chrono::steady_clock::now();
  b.check = std::make_unique<CoverCheck>(b.stage.safe.mesh, b.stage.safe.field, b.stage.cover);
  b.check->check_structure();
  b.stage.verify_ms = ms_since(t0);
}

void cover_verify_lifted_step(CoverBuild& b) {
  const auto t0 = std::chrono::steady_clock::now();
  b.check->check_lifted();
  b.stage.report = b.check->take_report();
  b.check.reset();
  b.stage.verify_ms += ms_since(t0);
  throw_unless_verified(b.stage.report);
}

CoverStage build_verified_cover(const SurfaceMesh& base, const RosyField& field, const std::vector<int>& k, int seed,
                                std::int64_t memory_limit_mb, const std::vector<CutGraphEdit>& cut_edits) {
  CoverBuild b;
  cover_safe_base_step(b, base, field, k, memory_limit_mb);
  cover_stitch_step(b, seed, cut_edits);
  cover_verify_structure_step(b);
  cover_verify_lifted_step(b);
  return std::move(b.stage);
}

}  // namespace bcs
