#pragma once
// Shared by the cover tests: a random N-RoSy field (many singularities of every order), and
// the whole pipeline on it with the files round trip that `bcs verify` relies on.
#include <gtest/gtest.h>

#include <cstdint>
#include <numbers>
#include <numeric>
#include <random>
#include <span>

#include "core/cover/cover_map_file.h"
#include "core/cover/verified_cover.h"
#include "core/cover/verify_cover.h"
#include "core/field/face_frames.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/io/mesh_io.h"

namespace bcs_test {

inline bcs::RosyField random_rosy_field(int num_faces, int N, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-std::numbers::pi, std::numbers::pi);
  bcs::RosyField f{N, std::vector<double>(num_faces)};
  for (auto& a : f.angle) a = u(rng);
  return f;
}

// Safe base, cover, verification, then the cover written as OBJ text + map text, read back
// and checked again from the files alone; Riemann-Hurwitz is checked here too, on the file's
// own V - E + F against N chi(S) - sum (N - gcd(k, N)) from the field's indices. Returns the
// report of the built cover.
inline bcs::CoverReport cover_round_trip(const bcs::SurfaceMesh& mesh, const bcs::RosyField& field) {
  using namespace bcs;
  const EdgeMatching mt = principal_matching(mesh, edge_transport(mesh, face_frames(mesh)), field);
  const std::vector<int> k = vertex_index_k(mesh, mt, angle_defects(mesh));
  const VerifiedCover built = build_verified_cover(mesh, field, k);
  const SafeBase& safe = built.safe;
  const BranchedCover& cover = built.cover;
  const CoverReport& r = built.report;
  const std::string obj = obj_string(cover.mesh.to_soup());
  const auto bytes = std::span(reinterpret_cast<const std::uint8_t*>(obj.data()), obj.size());
  const SurfaceMesh read = SurfaceMesh::from_soup(read_mesh_from_memory(bytes, MeshFormat::obj, "cover.obj"));
  const CoverMap map = parse_cover_map(cover_map_string(cover_map_of(cover, safe.mesh.num_vertices())), "cover.map");
  const CoverReport again = check_cover(safe.mesh, safe.field, read, map.base_face, map.direction, map.base_vertex);
  EXPECT_TRUE(again.ok()) << (again.failures.empty() ? "" : again.failures[0]);
  EXPECT_EQ(again.chi_cover, r.chi_cover);
  EXPECT_EQ(again.components_genus, r.components_genus);
  const int N = field.N;
  long long rhs = static_cast<long long>(N) * (mesh.num_vertices() - mesh.num_edges() + mesh.num_faces());
  for (int kv : k) rhs -= N - std::gcd(kv, N);
  EXPECT_EQ(read.num_vertices() - read.num_edges() + read.num_faces(), rhs) << "Riemann-Hurwitz on the written cover";
  return r;
}

}  // namespace bcs_test
