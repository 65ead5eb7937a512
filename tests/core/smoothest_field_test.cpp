#include <gtest/gtest.h>

#include <complex>
#include <random>
#include <tuple>

#include <Eigen/Dense>

#include "core/field/field_analysis.h"
#include "core/field/matching.h"
#include "core/field/singularities.h"
#include "core/field/smoothest_field.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/primitives.h"

using namespace bcs;


TEST(SmoothestField, PoincareHopfAndFewSingularitiesOnTheSphere) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(1280));
  const FaceFrames fr = face_frames(m);
  const auto t = edge_transport(m, fr);
  const auto K = angle_defects(m);
  for (int N : {1, 2, 4, 6}) {
    const RosyField f = smoothest_field(m, fr, t, N);
    const EdgeMatching mt = principal_matching(m, t, f);
    const auto sing = singularities(vertex_index_k(m, mt, K));
    int total = 0, count = 0;
    for (const auto& s : sing) total += s.k, count += std::abs(s.k);
    EXPECT_EQ(total, 2 * N);
    // The smoothest field has only first-order singularities, 2N of them (no +- pairs).
    EXPECT_EQ(count, 2 * N) << "N=" << N;
  }
}

TEST(SmoothestField, SmootherThanRandomAndThanPerturbed) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(1200));
  const FaceFrames fr = face_frames(m);
  const auto t = edge_transport(m, fr);
  const RosyField f = smoothest_field(m, fr, t, 4);
  const double e0 = analyze_field(m, t, angle_defects(m), f, {}).energy;
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0, 0.05);
  RosyField g = f;
  for (auto& a : g.angle) a += noise(rng);
  EXPECT_LT(e0, analyze_field(m, t, angle_defects(m), g, {}).energy);
  long long sum = 0;
  for (int x : vertex_index_k(m, principal_matching(m, t, f), angle_defects(m))) sum += x;
  EXPECT_EQ(sum, 0);
}

namespace {
using C = std::complex<double>;

// The dense pencil of the solver's problem, A z = lambda M z, in symmetric form
// S = M^-1/2 A M^-1/2 (same eigenvalues), assembled here from the definition.
struct DensePencil {
  Eigen::VectorXd area;
  Eigen::MatrixXcd A, S;
};

DensePencil dense_pencil(const SurfaceMesh& m, const std::vector<double>& t, int N) {
  const int nf = m.num_faces();
  DensePencil p;
  p.area.resize(nf);
  for (int f = 0; f < nf; ++f) p.area[f] = face_area(m, f);
  p.area *= nf / p.area.sum();
  p.A = Eigen::MatrixXcd::Zero(nf, nf);
  for (int e = 0; e < m.num_edges(); ++e) {
    const int h = m.edge_halfedge(e), f = SurfaceMesh::face_of(h), g = SurfaceMesh::face_of(m.twin(h));
    const C rho = std::polar(1.0, N * t[e]);
    p.A(f, f) += 1, p.A(g, g) += 1, p.A(g, f) -= rho, p.A(f, g) -= std::conj(rho);
  }
  const Eigen::VectorXd s = p.area.cwiseSqrt().cwiseInverse();
  p.S = s.asDiagonal() * p.A * s.asDiagonal();
  return p;
}
}  // namespace

// The solver must find the smallest eigenvalue of A x = lambda M x (A the connection
// Laplacian, M the face areas), not just some low one: compared with a dense solve.
TEST(SmoothestField, FindsTheSmallestEigenvalue) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(600));
  const FaceFrames fr = face_frames(m);
  const auto t = edge_transport(m, fr);
  const DensePencil p = dense_pencil(m, t, 4);
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(p.S, Eigen::EigenvaluesOnly).eigenvalues()[0];
  SmoothestFieldStats stats;
  smoothest_field(m, fr, t, 4, &stats);
  EXPECT_NEAR(stats.eigenvalue, smallest, 1e-9 * smallest) << "the solver stopped at another eigenvalue";
}

// What the Lanczos stopping test relies on: at a relative eigen-residual of kTolerance the
// returned vector is the smallest eigenvector itself, its energy (Rayleigh quotient) the
// smallest eigenvalue within 1e-9 relative, even where the second is close: on the torus of
// revolution and the sphere the two lowest eigenvalues lie within a few percent or less, and
// block inverse iteration stopped on a mix of the two.
TEST(SmoothestField, ReturnsTheSmallestEigenvectorWithinTheTolerance) {
  for (const auto& [name, faces, N] : {std::tuple{"torus", 600, 4}, std::tuple{"icosphere", 320, 6}, std::tuple{"genus2", 800, 2}}) {
    const SurfaceMesh m = SurfaceMesh::from_soup(make_primitive(name, faces));
    const FaceFrames fr = face_frames(m);
    const auto t = edge_transport(m, fr);
    const DensePencil p = dense_pencil(m, t, N);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> dense(p.S);
    const double l1 = dense.eigenvalues()[0], l2 = dense.eigenvalues()[1];
    const Eigen::VectorXcd v1 = p.area.cwiseSqrt().cwiseInverse().asDiagonal() * dense.eigenvectors().col(0);  // M-normalised

    SmoothestFieldSolver solver(m, t, N);
    while (!solver.iterate()) {
    }
    const SmoothestFieldStats stats = solver.stats();
    EXPECT_LT(stats.iterations, SmoothestFieldSolver::kMaxIterations) << name << ": it ran out of steps";
    EXPECT_LE(stats.residual, SmoothestFieldSolver::kTolerance) << name;
    const std::vector<C> zv = solver.power_vector();
    const Eigen::VectorXcd z = Eigen::Map<const Eigen::VectorXcd>(zv.data(), static_cast<Eigen::Index>(zv.size()));
    const double mz = z.cwiseAbs2().dot(p.area);
    const double energy = z.dot(p.A * z).real() / mz;
    EXPECT_NEAR(energy, l1, 1e-9 * l1) << name << ": its energy is not the smallest (next eigenvalue " << l2 << ")";
    // |<v1, z>_M| = 1 for the eigenvector itself; a share s of the second costs s (l2 - l1) in
    // energy, so the overlap is asserted where the gap makes it mean something.
    const double overlap = std::abs(v1.dot(p.area.asDiagonal() * z)) / std::sqrt(mz);
    if (l2 - l1 > 1e-3 * l1) EXPECT_GT(overlap, 1 - 1e-6) << name << ": a mix with another eigenvector";
    // The field is the argument of z / N, face by face.
    const RosyField f = solver.field();
    for (int i = 0; i < m.num_faces(); i += 17) EXPECT_NEAR(f.angle[i], std::arg(z[i]) / N, 1e-12);
  }
}
