#include "core/linalg/stepped_ordering.h"

#include <algorithm>
#include <chrono>

#include <Eigen/OrderingMethods>

#include "core/common/error.h"
#include "core/common/stopwatch.h"

namespace bcs {

namespace {
constexpr int kMaxSweeps = 8;  // pseudo-peripheral search: breadth-first sweeps at most
// A cut's sides each keep at least this share of the part, so the pieces stay few and big.
// (0.3 gave the least fill of 0.2, 0.3, 0.4 and 0.45 on the 200k-face meshes in bench/README.md.)
constexpr double kBalance = 0.3;
}  // namespace

SteppedOrdering::SteppedOrdering(int n, const int* outer, const int* inner, const int* inner_nonzeros,
                                 OrderingOptions options)
    : n_(n), options_(options) {
  if (n < 0 || options.piece_size < 1) throw InternalError("SteppedOrdering: bad size or options");
  // The graph of A + A^T without the diagonal: rows counted with duplicates, filled, then each
  // row's duplicates dropped in place.
  auto end_of = [&](int j) { return inner_nonzeros ? outer[j] + inner_nonzeros[j] : outer[j + 1]; };
  std::vector<int> count(n + 1, 0);
  for (int j = 0; j < n; ++j)
    for (int p = outer[j]; p < end_of(j); ++p)
      if (inner[p] != j) ++count[inner[p] + 1], ++count[j + 1];
  for (int j = 0; j < n; ++j) count[j + 1] += count[j];
  std::vector<int> all(count[n]);
  std::vector<int> at(count.begin(), count.end() - 1);
  for (int j = 0; j < n; ++j)
    for (int p = outer[j]; p < end_of(j); ++p)
      if (const int i = inner[p]; i != j) all[at[i]++] = j, all[at[j]++] = i;
  xadj_.assign(n + 1, 0);
  adj_.reserve(all.size() / 2 + n);
  std::vector<int> seen(n, -1);
  for (int i = 0; i < n; ++i) {
    for (int p = count[i]; p < count[i + 1]; ++p)
      if (seen[all[p]] != i) seen[all[p]] = i, adj_.push_back(all[p]);
    xadj_[i + 1] = static_cast<int>(adj_.size());
  }
  label_.assign(n, 0);
  level_.assign(n, -1);
  queue_.reserve(n);
  std::vector<int> everything(n);
  for (int i = 0; i < n; ++i) everything[i] = i;
  new_block(std::move(everything), false);
  if (n > 0) to_cut_.push_back(0);
}

int SteppedOrdering::new_block(std::vector<int> vertices, bool separator) {
  const int b = static_cast<int>(blocks_.size());
  for (int v : vertices) label_[v] = b;
  blocks_.push_back({std::move(vertices), {}, separator});
  return b;
}

int SteppedOrdering::bfs(int root, int label) {
  // Breadth-first levels within one block; queue_ holds the vertices reached, in order.
  queue_.clear();
  queue_.push_back(root);
  level_[root] = 0;
  for (std::size_t q = 0; q < queue_.size(); ++q) {
    const int v = queue_[q];
    for (int p = xadj_[v]; p < xadj_[v + 1]; ++p) {
      const int w = adj_[p];
      if (label_[w] != label || level_[w] >= 0) continue;
      level_[w] = level_[v] + 1;
      queue_.push_back(w);
    }
  }
  return static_cast<int>(queue_.size());
}

void SteppedOrdering::reset_levels(int b) {
  for (int v : blocks_[b].vertices) level_[v] = -1;
}

int SteppedOrdering::far_end() const {
  // The vertex of least degree on the last level of the breadth-first search just run.
  const int depth = level_[queue_.back()];
  int far = -1;
  for (auto it = queue_.rbegin(); it != queue_.rend() && level_[*it] == depth; ++it)
    if (far < 0 || xadj_[*it + 1] - xadj_[*it] <= xadj_[far + 1] - xadj_[far]) far = *it;
  return far;
}

void SteppedOrdering::add_child(int b, std::vector<int> part, bool separator) {
  if (part.empty()) return;
  const int size = static_cast<int>(part.size());
  const int c = new_block(std::move(part), separator);
  blocks_[b].children.push_back(c);
  if (separator) {
    settled_ += size, separated_ += size;
    to_order_.push_back(c);
  } else if (size > options_.piece_size) {
    to_cut_.push_back(c);
  } else {
    settled_ += size, ++pieces_;
    to_order_.push_back(c);
  }
}

void SteppedOrdering::start_cut(int b) {
  const std::vector<int>& vertices = blocks_[b].vertices;
  const int m = static_cast<int>(vertices.size());
  // Components first: a part that is not connected needs no separator.
  if (bfs(vertices[0], b) < m) {
    std::vector<std::vector<int>> components(1, queue_);
    for (int v : vertices)
      if (level_[v] < 0) {
        bfs(v, b);
        components.push_back(queue_);
      }
    reset_levels(b);
    blocks_[b].vertices.clear();
    for (std::vector<int>& c : components) add_child(b, std::move(c), false);
    return;
  }
  cutting_ = b;
  cut_root_ = vertices[0];
  cut_depth_ = level_[queue_.back()];
  cut_far_ = far_end();
  cut_sweeps_ = 0;
  reset_levels(b);
}

void SteppedOrdering::sweep() {
  // A pseudo-peripheral root (George and Liu): from the far end of each search, while that
  // makes the level structure deeper. One breadth-first search per unit.
  const int b = cutting_;
  bfs(cut_far_, b);
  const int depth = level_[queue_.back()];
  const bool deeper = depth > cut_depth_;
  if (deeper) cut_root_ = cut_far_, cut_depth_ = depth, cut_far_ = far_end();
  reset_levels(b);
  if (!deeper || ++cut_sweeps_ >= kMaxSweeps) cut_sweeps_ = -1;  // the root is found: the cut is next
}

void SteppedOrdering::cut() {
  const int b = cutting_;
  cutting_ = -1;
  const std::vector<int> vertices = std::move(blocks_[b].vertices);
  blocks_[b].vertices.clear();
  const int m = static_cast<int>(vertices.size());
  auto clear_levels = [&] {
    for (int v : vertices) level_[v] = -1;
  };
  const int root = cut_root_, depth = cut_depth_;
  bfs(root, b);
  // The cut: the smallest level leaving each side at least kBalance of the rest.
  std::vector<int> size(depth + 1, 0);
  for (int v : queue_) ++size[level_[v]];
  int cut_level = -1;
  long long before = 0;
  for (int l = 0; l <= depth; ++l) {
    const long long after = m - before - size[l];
    const long long rest = before + after;
    if (std::min(before, after) >= kBalance * rest && (cut_level < 0 || size[l] < size[cut_level])) cut_level = l;
    before += size[l];
  }
  if (cut_level < 0) {  // no balanced level (a star, say): the median one
    before = 0;
    for (cut_level = 0; cut_level < depth && before + size[cut_level] <= m / 2; ++cut_level) before += size[cut_level];
  }
  // Thinning: a separator vertex with no neighbour on one side joins the other (the cut
  // still separates, since it touches that side only through the separator).
  enum Side : int { kA = 0, kSep = 1, kB = 2 };
  std::vector<int>& where = level_;  // the levels become sides
  for (int v : vertices) where[v] = where[v] < cut_level ? kA : where[v] == cut_level ? kSep : kB;
  for (int v : queue_) {
    if (where[v] != kSep) continue;
    bool touches_a = false, touches_b = false;
    for (int p = xadj_[v]; p < xadj_[v + 1]; ++p) {
      const int w = adj_[p];
      if (label_[w] != b) continue;
      touches_a |= where[w] == kA;
      touches_b |= where[w] == kB;
    }
    if (!touches_b) where[v] = kA;
    else if (!touches_a) where[v] = kB;
  }
  std::vector<int> a, s, c;
  for (int v : queue_) (where[v] == kA ? a : where[v] == kSep ? s : c).push_back(v);
  clear_levels();
  if (a.empty() || c.empty()) {  // nothing separated (a clique, say): a piece as it is
    blocks_[b].vertices = vertices;
    settled_ += m, ++pieces_;
    to_order_.push_back(b);
    return;
  }
  // Each block in the graph's own order, as the whole matrix would be given to AMD.
  std::sort(a.begin(), a.end());
  std::sort(c.begin(), c.end());
  std::sort(s.begin(), s.end());
  add_child(b, std::move(a), false);
  add_child(b, std::move(c), false);
  add_child(b, std::move(s), true);
}

void SteppedOrdering::order_block(int b) {
  // The block's submatrix pattern, diagonal included (Eigen's AMD treats a vertex without
  // a diagonal entry as dense), then AMD on it. (Giving AMD the separator vertices next to a
  // piece as well, eliminated or as dense, changed the fill by under 1 %: not kept.)
  const std::vector<int>& vertices = blocks_[b].vertices;
  const int m = static_cast<int>(vertices.size());
  std::vector<int>& local = level_;  // -1 everywhere between units
  for (int i = 0; i < m; ++i) local[vertices[i]] = i;
  Eigen::SparseMatrix<double> M(m, m);
  std::vector<int> rows;
  std::vector<int> start(m + 1, 0);
  for (int j = 0; j < m; ++j) {
    const int v = vertices[j];
    const std::size_t first = rows.size();
    rows.push_back(j);
    for (int p = xadj_[v]; p < xadj_[v + 1]; ++p)
      if (label_[adj_[p]] == b) rows.push_back(local[adj_[p]]);
    std::sort(rows.begin() + static_cast<std::ptrdiff_t>(first), rows.end());
    start[j + 1] = static_cast<int>(rows.size());
  }
  M.resizeNonZeros(static_cast<Eigen::Index>(rows.size()));
  std::copy(start.begin(), start.end(), M.outerIndexPtr());
  std::copy(rows.begin(), rows.end(), M.innerIndexPtr());
  std::fill(M.valuePtr(), M.valuePtr() + rows.size(), 1.0);
  for (int v : vertices) local[v] = -1;
  Permutation perm;
  Eigen::AMDOrdering<int> amd;
  amd(M, perm);
  std::vector<int> ordered(m);
  for (int k = 0; k < m; ++k) ordered[k] = vertices[perm.indices()[k]];
  blocks_[b].vertices = std::move(ordered);
  ordered_ += m;
}

void SteppedOrdering::emit(int b, std::vector<int>& out) const {
  // Children in order (the sides, then the separator), each after its own descendants.
  for (int c : blocks_[b].children) emit(c, out);
  out.insert(out.end(), blocks_[b].vertices.begin(), blocks_[b].vertices.end());
}

void SteppedOrdering::unit() {
  if (cutting_ >= 0) return cut_sweeps_ < 0 ? cut() : sweep();
  if (next_cut_ < to_cut_.size()) return start_cut(to_cut_[next_cut_++]);
  if (next_order_ < to_order_.size()) return order_block(to_order_[next_order_++]);
  std::vector<int> out;
  out.reserve(n_);
  if (n_ > 0) emit(0, out);
  if (static_cast<int>(out.size()) != n_) throw InternalError("SteppedOrdering: the blocks do not cover the graph");
  order_.indices() = Eigen::Map<const Eigen::VectorXi>(out.data(), n_);
  std::vector<Block>().swap(blocks_);
  done_ = true;
}

bool SteppedOrdering::step(double budget_ms) {
  const auto t0 = std::chrono::steady_clock::now();
  do unit();
  while (!done_ && ms_since(t0) < budget_ms);
  return done_;
}

double SteppedOrdering::progress() const {
  if (done_) return 1.0;
  const double n = std::max(n_, 1);
  return 0.3 * static_cast<double>(settled_) / n + 0.7 * static_cast<double>(ordered_) / n;
}

}  // namespace bcs
