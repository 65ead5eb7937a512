#include "core/cover/verified_cover.h"

#include <chrono>
#include <string>

#include "core/common/error.h"
#include "core/common/stopwatch.h"

namespace bcs {

void cover_safe_base_step(CoverBuild& b, const SurfaceMesh& base, const RosyField& field, const std::vector<int>& k,
                          std::int64_t memory_limit_mb, std::shared_ptr<const BaseGeometry> geometry) {
  const auto t0 = std::chrono::steady_clock::now();
  VerifiedCover& st = b.result;
  if (geometry && (geometry->corner_angle.size() != static_cast<size_t>(base.num_halfedges()) ||
                   geometry->transport.size() != static_cast<size_t>(base.num_edges())))
    throw InternalError("cover_safe_base_step: the geometry given is not the base's");
  st.safe = split_singular_edges(base, field, k);
  check_cover_memory(field.N, st.safe.mesh.num_faces(), memory_limit_mb);
  // The safe base is the base itself when no edge was split.
  st.safe_geometry = geometry && st.safe.edges_split == 0 ? std::move(geometry) : measure_base_geometry(st.safe.mesh);
  b.matching = principal_matching(st.safe.mesh, st.safe_geometry->transport, st.safe.field);
  st.safe_ms = ms_since(t0);
}

void cover_stitch_step(CoverBuild& b, int seed_face, const std::vector<CutGraphEdit>& cut_edits) {
  const auto t0 = std::chrono::steady_clock::now();
  VerifiedCover& st = b.result;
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
  b.check = std::make_unique<CoverCheck>(b.result.safe.mesh, b.result.safe.field, b.result.cover,
                                         b.result.safe_geometry.get());
  b.check->check_structure();
  b.result.verify_ms = ms_since(t0);
}

void cover_verify_lifted_step(CoverBuild& b) {
  const auto t0 = std::chrono::steady_clock::now();
  b.check->check_lifted();
  b.result.report = b.check->take_report();
  b.check.reset();
  b.result.verify_ms += ms_since(t0);
  throw_unless_verified(b.result.report);
}

VerifiedCover build_verified_cover(const SurfaceMesh& base, const RosyField& field, const std::vector<int>& k, int seed,
                                   std::int64_t memory_limit_mb, const std::vector<CutGraphEdit>& cut_edits,
                                   std::shared_ptr<const BaseGeometry> geometry) {
  CoverBuild b;
  cover_safe_base_step(b, base, field, k, memory_limit_mb, std::move(geometry));
  cover_stitch_step(b, seed, cut_edits);
  cover_verify_structure_step(b);
  cover_verify_lifted_step(b);
  return std::move(b.result);
}

}  // namespace bcs
