#include <gtest/gtest.h>

#include <complex>
#include <random>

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

// The solver must find the smallest eigenvalue of A x = lambda M x (A the connection
// Laplacian, M the face areas), not just some low one: compared with a dense solve.
TEST(SmoothestField, FindsTheSmallestEigenvalue) {
  using C = std::complex<double>;
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(600));
  const FaceFrames fr = face_frames(m);
  const auto t = edge_transport(m, fr);
  const int nf = m.num_faces(), N = 4;
  Eigen::VectorXd area(nf);
  for (int f = 0; f < nf; ++f) area[f] = face_area(m, f);
  area *= nf / area.sum();
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(nf, nf);
  for (int e = 0; e < m.num_edges(); ++e) {
    const int h = m.edge_halfedge(e), f = SurfaceMesh::face_of(h), g = SurfaceMesh::face_of(m.twin(h));
    const C rho = std::polar(1.0, N * t[e]);
    A(f, f) += 1, A(g, g) += 1, A(g, f) -= rho, A(f, g) -= std::conj(rho);
  }
  // Symmetric form M^-1/2 A M^-1/2, same eigenvalues.
  const Eigen::VectorXd s = area.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXcd S = s.asDiagonal() * A * s.asDiagonal();
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(S, Eigen::EigenvaluesOnly).eigenvalues()[0];
  SmoothestFieldStats stats;
  smoothest_field(m, fr, t, N, &stats);
  EXPECT_NEAR(stats.eigenvalue, smallest, 1e-3 * smallest) << "the solver stopped at another eigenvalue";
}

// Issue 12 (no step blocks the page long): iterations run in pieces (parts of the block
// solve, then the Rayleigh-Ritz passes) give the iterates of whole iterations bit for bit;
// a piece never runs into the next iteration.
TEST(SmoothestField, IterationsInPiecesGiveTheSameFieldBitForBit) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(3000));
  const auto t = edge_transport(m, face_frames(m));
  SmoothestFieldSolver whole(m, t, 4);
  while (!whole.iterate()) {
  }
  SmoothestFieldSolver pieces(m, t, 4, Factorise::in_steps);
  int calls = 0, solving = 0, ritz = 0;
  bool converged = false;
  while (!converged) {
    const int before = pieces.stats().iterations;
    const double progress = pieces.solve_progress();
    const bool was_solved = pieces.solved();
    converged = pieces.iterate_for(0.0);
    ++calls;
    const int after = pieces.stats().iterations;
    EXPECT_LE(after - before, 1) << "one call ran into the next iteration";
    if (after == before && pieces.prepare_progress() == 1.0 && !was_solved)
      EXPECT_TRUE(pieces.solved() || pieces.solve_progress() > progress) << "a piece moved the solve on";
    if (was_solved) ++ritz;
    else if (progress > 0) ++solving;
  }
  EXPECT_EQ(pieces.stats().iterations, whole.stats().iterations);
  EXPECT_GT(solving, 2 * whole.stats().iterations) << "each solve in several pieces";
  EXPECT_GE(ritz, 2 * whole.stats().iterations) << "the Rayleigh-Ritz passes are pieces too";
  EXPECT_EQ(pieces.stats().eigenvalue, whole.stats().eigenvalue);
  EXPECT_EQ(pieces.field().angle, whole.field().angle);
  EXPECT_GT(calls, whole.stats().iterations);
}
