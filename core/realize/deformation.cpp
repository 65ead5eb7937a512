#include "core/realize/deformation.h"

#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/cover/cut_graph.h"
#include "core/realize/cotan_laplacian.h"
#include "core/realize/edge_distances.h"
#include "core/realize/layer_placement.h"
#include "core/realize/layer_transform.h"

namespace bcs {

namespace {

constexpr double kWeightPower = 4;

// Sets handle_of per vertex; throws for bad ids and shared vertices.
std::vector<int> handle_vertices(const SurfaceMesh& mesh, const std::vector<std::vector<int>>& handles) {
  if (handles.empty()) throw CoverError("a deformation needs at least one handle: select some triangles");
  std::vector<int> handle_of(mesh.num_vertices(), -1);
  for (size_t h = 0; h < handles.size(); ++h) {
    if (handles[h].empty()) throw CoverError("handle " + std::to_string(h) + " has no triangle: select at least one");
    for (int f : handles[h]) {
      if (f < 0 || f >= mesh.num_faces())
        throw CoverError("handle " + std::to_string(h) + " names triangle " + std::to_string(f) + " but the cover has " +
                         std::to_string(mesh.num_faces()) + ": pick triangles of this cover");
      for (int v : mesh.triangle(f)) {
        if (handle_of[v] >= 0 && handle_of[v] != static_cast<int>(h))
          throw CoverError("handles " + std::to_string(handle_of[v]) + " and " + std::to_string(h) + " share cover vertex " +
                           std::to_string(v) + ": keep handles apart or merge them");
        handle_of[v] = static_cast<int>(h);
      }
    }
  }
  return handle_of;
}

}  // namespace

Deformation::Deformation(const BranchedCover& cover, const SurfaceMesh& base, std::vector<Vec3> rest,
                         std::vector<std::vector<int>> handles, Factorise when, double follow)
    : rest_(std::move(rest)), handles_(std::move(handles)), triangles_(cover.mesh.triangles()) {
  const int nv = cover.mesh.num_vertices();
  if (static_cast<int>(rest_.size()) != nv)
    throw InternalError("Deformation: " + std::to_string(rest_.size()) + " rest positions for " + std::to_string(nv) + " vertices");
  if (!(follow >= 0) || !std::isfinite(follow))
    throw CoverError("handle follow " + std::to_string(follow) + " is not a finite number >= 0");
  handle_of_ = handle_vertices(cover.mesh, handles_);
  centroid_ = centroids(rest_);
  find_weights(cover, base);
  face_terms(cover, base);
  const double radius = bounds_of(base.positions()).radius;
  for (double& m : mass_) m *= follow / (radius * radius);
  Eigen::SparseMatrix<double> A = cover_cotan_laplacian(cover, base);
  for (int v = 0; v < nv; ++v) A.coeffRef(v, v) += mass_[v];
  std::vector<char> held(nv);
  for (int v = 0; v < nv; ++v) held[v] = handle_of_[v] >= 0;
  solver_.emplace(A, held, when);
}

void Deformation::find_weights(const BranchedCover& cover, const SurfaceMesh& base) {
  const int nv = cover.mesh.num_vertices(), nh = num_handles();
  const std::vector<double> lengths = cover_halfedge_lengths(cover, base);
  weight_.setZero(nv, nh);
  std::vector<std::vector<int>> sources(nh);
  for (int v = 0; v < nv; ++v)
    if (handle_of_[v] >= 0) sources[handle_of_[v]].push_back(v);
  for (int h = 0; h < nh; ++h) {
    const std::vector<double> d = edge_distances(cover.mesh, lengths, sources[h]);
    for (int v = 0; v < nv; ++v) weight_(v, h) = d[v] > 0 ? std::pow(d[v], -kWeightPower) : 0;  // rows of handle vertices are set below
  }
  for (int v = 0; v < nv; ++v) {
    if (handle_of_[v] >= 0) {
      weight_.row(v).setZero();
      weight_(v, handle_of_[v]) = 1;
      continue;
    }
    const double total = weight_.row(v).sum();
    if (!(total > 0)) {
      const int h = cover.mesh.vertex_halfedge(v);
      throw CoverError("cover component " + std::to_string(h < 0 ? -1 : cover.component(SurfaceMesh::face_of(h))) +
                       " has no handle: put one on every component (the default handles do)");
    }
    weight_.row(v) /= total;
  }
}

void Deformation::face_terms(const BranchedCover& cover, const SurfaceMesh& base) {
  const int nf = cover.mesh.num_faces();
  mass_.assign(cover.mesh.num_vertices(), 0.0);
  stiffness_.resize(nf);
  for (int cf = 0; cf < nf; ++cf) {
    const auto& bt = base.triangle(cover.base_face(cf));
    const Vec3 b[3] = {base.position(bt[0]), base.position(bt[1]), base.position(bt[2])};
    const Vec3 normal2 = (b[1] - b[0]).cross(b[2] - b[0]);  // twice the area, along the normal
    const double area = 0.5 * normal2.norm();
    const Vec3 n = normal2 / (2 * area);
    // Hat-function gradients in the base face: corner i's points across the opposite edge.
    Vec3 grad[3];
    for (int i = 0; i < 3; ++i) grad[i] = n.cross(b[(i + 2) % 3] - b[(i + 1) % 3]) / (2 * area);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) stiffness_[cf][3 * i + j] = area * grad[j].dot(grad[i]);
      mass_[triangles_[cf][i]] += area / 3;
    }
  }
}

std::vector<Vec3> Deformation::centroids(const std::vector<Vec3>& rest) const {
  std::vector<Vec3> c(handles_.size(), Vec3::Zero());
  std::vector<int> count(handles_.size(), 0);
  for (size_t v = 0; v < rest.size(); ++v)
    if (handle_of_[v] >= 0) {
      c[handle_of_[v]] += rest[v];
      ++count[handle_of_[v]];
    }
  for (size_t h = 0; h < handles_.size(); ++h) c[h] /= count[h];
  return c;
}

std::vector<Vec3> Deformation::deform(const std::vector<HandleMotion>& motions) const { return deform(motions, rest_); }

std::vector<Vec3> Deformation::deform(const std::vector<HandleMotion>& motions, const std::vector<Vec3>& rest) const {
  const int nh = num_handles(), nv = static_cast<int>(rest_.size());
  if (static_cast<int>(motions.size()) != nh)
    throw CoverError(std::to_string(motions.size()) + " handle motions given for " + std::to_string(nh) + " handles");
  if (static_cast<int>(rest.size()) != nv)
    throw InternalError("Deformation::deform: " + std::to_string(rest.size()) + " rest positions for " + std::to_string(nv) + " vertices");
  const std::vector<Vec3> centroid = rest.data() == rest_.data() ? centroid_ : centroids(rest);
  std::vector<Eigen::Matrix3d> R(nh);
  std::vector<Eigen::Quaterniond> q(nh);
  std::vector<Vec3> shift(nh);  // M_h(p) = R_h p + shift_h
  for (int h = 0; h < nh; ++h) {
    R[h] = layer_rotation(LayerTransform{motions[h].translate, motions[h].rotate_deg, 1});
    q[h] = Eigen::Quaterniond(R[h]);
    if (q[h].w() < 0) q[h].coeffs() *= -1;  // one hemisphere, so blends take the short way
    shift[h] = centroid[h] + Vec3(motions[h].translate[0], motions[h].translate[1], motions[h].translate[2]) - R[h] * centroid[h];
  }
  std::vector<Vec3> values(nv), rhs(nv, Vec3::Zero());
  for (int v = 0; v < nv; ++v) {
    Vec3 y = Vec3::Zero();
    for (int h = 0; h < nh; ++h)
      if (weight_(v, h) != 0) y += weight_(v, h) * (R[h] * rest[v] + shift[h]);
    values[v] = handle_of_[v] >= 0 ? R[handle_of_[v]] * rest[v] + shift[handle_of_[v]] : y;
    rhs[v] = mass_[v] * y;
  }
  for (size_t cf = 0; cf < triangles_.size(); ++cf) {
    const auto& t = triangles_[cf];
    Eigen::Vector4d blend = Eigen::Vector4d::Zero();
    for (int h = 0; h < nh; ++h) blend += (weight_(t[0], h) + weight_(t[1], h) + weight_(t[2], h)) * q[h].coeffs();
    const Eigen::Matrix3d Rf = Eigen::Quaterniond(blend.normalized()).toRotationMatrix();
    // A (grad X) grad phi_i = A sum_j X_j (grad phi_j . grad phi_i), turned by the blend.
    const std::array<double, 9>& S = stiffness_[cf];
    for (int i = 0; i < 3; ++i)
      rhs[t[i]] += Rf * (S[3 * i] * rest[t[0]] + S[3 * i + 1] * rest[t[1]] + S[3 * i + 2] * rest[t[2]]);
  }
  return solver_->solve(values, &rhs);
}

std::vector<std::vector<int>> default_deformation_handles(const BranchedCover& cover, const SurfaceMesh& base) {
  std::vector<int> k(base.num_vertices(), 0);
  for (const Ramification& r : cover.ramification) k[r.base_vertex] = r.k;
  const std::vector<int> dist = dual_distance_to_singularities(base, k);
  std::vector<int> seed;  // per base component
  for (int f = 0; f < base.num_faces(); ++f) {
    const int c = cover.base_component[f];
    if (c >= static_cast<int>(seed.size())) seed.resize(c + 1, -1);
    if (seed[c] < 0 || dist[f] > dist[seed[c]]) seed[c] = f;
  }
  std::vector<std::vector<int>> handles;
  for (int l = 0; l < cover.N; ++l)
    for (int f : seed)
      if (f >= 0) handles.push_back({cover.cover_face(l, f)});
  return handles;
}

}  // namespace bcs
