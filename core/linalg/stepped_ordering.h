#pragma once
// A fill-reducing ordering of a large sparse symmetric matrix, computed in steps so that no
// step blocks an interactive caller for long (issue 12). Eigen's AMD is one call that cannot
// be paused: at 200k unknowns it takes 40-170 ms natively, several times that in a page.
// So the matrix graph is first cut into pieces by a few levels of dissection (each cut a
// level of a breadth-first level structure from a pseudo-peripheral vertex, thinned so that
// every separator vertex touches both sides), until every piece is at most
// `piece_size` vertices; then each piece, and each separator, is ordered by Eigen's AMD on its
// own submatrix, one per unit. The elimination order is the pieces first and each separator
// after the two sides it separates (nested dissection), so separators are never filled into
// the pieces. The dissection stops early, with big pieces, because AMD orders a surface mesh's
// graph better than small separators do (a full nested dissection gave 12-36 % more fill).
//
// Contract: the order is a function of the pattern and the options only, never of the
// budgets. A graph with several components is split into them first (no separator needed).
// Usage: construct (copies the pattern into an adjacency graph, O(nonzeros)), call
// step(budget_ms) until it returns true, then read order().
#include <vector>

#include <Eigen/Sparse>

namespace bcs {

// How SteppedLDLT orders: a matrix of at most dissect_above unknowns by one call of Eigen's
// AMD (small meshes keep exactly that factor), a larger one by a SteppedOrdering.
struct OrderingOptions {
  int dissect_above = 50000;  // the 40k-face torus (40,050 faces) keeps plain AMD
  int piece_size = 20000;  // the largest piece (vertices) that one AMD call orders
};

class SteppedOrdering {
 public:
  using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

  // The pattern of a square column-major matrix; the graph is that of A + A^T, the diagonal
  // dropped (AMD's own view of it).
  template <class Scalar>
  explicit SteppedOrdering(const Eigen::SparseMatrix<Scalar>& A, OrderingOptions options = {})
      : SteppedOrdering(static_cast<int>(A.rows()), A.outerIndexPtr(), A.innerIndexPtr(), A.innerNonZeroPtr(),
                        options) {}
  SteppedOrdering(int n, const int* outer, const int* inner, const int* inner_nonzeros, OrderingOptions options);

  // Runs units for about budget_ms, at least one. Returns true once the order is complete.
  // The units: the graph is built by the constructor; each cut is a breadth-first search per
  // unit (the components, then up to 8 sweeps for a pseudo-peripheral root, then the cut
  // itself); each piece and each separator is an AMD call; the last unit assembles the order.
  bool step(double budget_ms);
  bool done() const { return done_; }
  double progress() const;  // share of the work done; never decreases
  // Entry k is the vertex eliminated k-th (as Eigen's AMDOrdering gives it). Only once done.
  const Permutation& order() const { return order_; }
  int pieces() const { return pieces_; }          // pieces ordered by AMD (separators not counted)
  int separator_size() const { return separated_; }  // vertices in all separators

 private:
  struct Block {  // a part still to cut, a piece, or a separator
    std::vector<int> vertices;
    std::vector<int> children;  // a cut part: its sides (and components), then its separator
    bool separator = false;
  };
  void unit();
  void start_cut(int b);  // splits block b into its components, or starts a cut of it
  void sweep();           // one search for the cut's root
  void cut();             // the cut: two sides and a separator
  void add_child(int b, std::vector<int> part, bool separator);
  void reset_levels(int b);
  int far_end() const;
  void order_block(int b);       // AMD on block b's submatrix
  int bfs(int root, int label);  // levels from root within `label`; returns how many reached
  int new_block(std::vector<int> vertices, bool separator);
  void emit(int b, std::vector<int>& out) const;

  int n_ = 0;
  OrderingOptions options_;
  std::vector<int> xadj_, adj_;  // the graph, compressed rows
  std::vector<Block> blocks_;
  std::vector<int> label_;       // each vertex's block
  std::vector<int> level_, queue_;
  std::vector<int> to_cut_, to_order_;  // blocks, in the order they are handled
  std::size_t next_cut_ = 0, next_order_ = 0;
  int cutting_ = -1;  // the block being cut, if any: its root so far, the depth from it, the
  int cut_root_ = 0, cut_depth_ = 0, cut_far_ = 0, cut_sweeps_ = 0;  // next root tried, searches (-1: done)
  long long settled_ = 0, ordered_ = 0;  // vertices in pieces or separators; vertices ordered
  int pieces_ = 0, separated_ = 0;
  bool done_ = false;
  Permutation order_;
};

}  // namespace bcs
