#include "core/cover/rearrange_cut_graph.h"

#include <cstdlib>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <string>

#include "core/common/error.h"
#include "core/mesh/geometry.h"

namespace bcs {

namespace {

// Shortest path along edges from any vertex with in_tree set to the nearest vertex with
// wanted set, through vertices that are neither blocked nor (other) targets. Returns the
// halfedges of the path from the tree to the target, empty when unreachable.
std::vector<int> shortest_path(const SurfaceMesh& mesh, const std::vector<double>& length,
                               const std::vector<char>& in_tree, const std::vector<char>& wanted,
                               const std::vector<char>& blocked) {
  const int nv = mesh.num_vertices();
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  std::vector<int> via(nv, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int v = 0; v < nv; ++v)
    if (in_tree[v]) {
      dist[v] = 0;
      queue.push({0.0, v});
    }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    if (wanted[v]) {
      std::vector<int> path;
      for (int w = v; !in_tree[w]; w = mesh.tail(via[w])) path.push_back(via[w]);
      return {path.rbegin(), path.rend()};
    }
    if (!in_tree[v] && blocked[v]) continue;
    for (int h : mesh.outgoing_halfedges(v)) {
      const int w = mesh.head(h);
      const double nd = d + length[mesh.edge(h)];
      if (nd < dist[w] && !(blocked[w] && !wanted[w])) {
        dist[w] = nd;
        via[w] = h;
        queue.push({nd, w});
      }
    }
  }
  return {};
}

// Every singular vertex in exactly one group of two or more whose k sum is a multiple of N.
void check_groups(const std::vector<int>& k, int N, const std::vector<std::vector<int>>& groups) {
  std::vector<int> seen(k.size(), 0);
  for (size_t g = 0; g < groups.size(); ++g) {
    long long sum = 0;
    for (int v : groups[g]) {
      if (v < 0 || v >= static_cast<int>(k.size()) || k[v] == 0)
        throw CoverError("group " + std::to_string(g + 1) + " names vertex " + std::to_string(v) +
                         ", which is not a singularity: list only singular vertices");
      if (seen[v]++)
        throw CoverError("singular vertex " + std::to_string(v) + " is in two groups: put each in one");
      sum += k[v];
    }
    if (groups[g].size() < 2 || sum % N != 0)
      throw CoverError("group " + std::to_string(g + 1) + " has indices summing to " + std::to_string(sum) + "/" +
                       std::to_string(N) + ": a group needs two or more singularities whose indices sum to a whole number");
  }
  for (size_t v = 0; v < k.size(); ++v)
    if (k[v] != 0 && !seen[v])
      throw CoverError("singular vertex " + std::to_string(v) + " is in no group: give every singularity a group");
}

}  // namespace

int essential_components(const SurfaceMesh& mesh, const CutGraph& cut, std::vector<int>& component) {
  std::vector<int> parent(mesh.num_vertices());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  std::vector<char> touched(mesh.num_vertices(), 0);
  for (int e = 0; e < mesh.num_edges(); ++e) {
    if (cut.layer_gap[e] == 0) continue;
    const int h = mesh.edge_halfedge(e);
    touched[mesh.tail(h)] = touched[mesh.head(h)] = 1;
    parent[find(mesh.tail(h))] = find(mesh.head(h));
  }
  component.assign(mesh.num_vertices(), -1);
  std::vector<int> id(mesh.num_vertices(), -1);
  int count = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (!touched[v]) continue;
    int& c = id[find(v)];
    if (c < 0) c = count++;
    component[v] = c;
  }
  return count;
}

CutGraphArrangement rearrange_cut_graph(const SurfaceMesh& mesh, const EdgeMatching& matching,
                                        const std::vector<int>& k, const std::vector<std::vector<int>>* groups) {
  const int N = matching.N, nv = mesh.num_vertices(), chi = mesh.euler_characteristic();
  std::vector<int> positive, negative;
  for (int v = 0; v < nv; ++v) {
    if (k[v] == 0) continue;
    if (std::abs(k[v]) != 1)
      throw CoverError("vertex " + std::to_string(v) + " has index " + std::to_string(k[v]) + "/" + std::to_string(N) +
                       ": rearranging the cut graph needs first-order singularities (index +-1/N)");
    (k[v] > 0 ? positive : negative).push_back(v);
  }
  std::vector<double> length(mesh.num_edges());
  for (int e = 0; e < mesh.num_edges(); ++e) length[e] = halfedge_vector(mesh, mesh.edge_halfedge(e)).norm();

  CutGraphArrangement out;
  std::vector<char> used(nv, 0), blocked(nv, 0), keep(mesh.num_edges(), 0);
  for (int v = 0; v < nv; ++v) blocked[v] = k[v] != 0;
  // Grows a group from `start`, adding `size - 1` members of `pool` one nearest at a time.
  auto grow_group = [&](int start, const std::vector<int>& pool, int size) {
    std::vector<char> in_tree(nv, 0), wanted(nv, 0);
    in_tree[start] = 1;
    used[start] = 1;
    std::vector<int> group = {start};
    for (int i = 1; i < size; ++i) {
      std::fill(wanted.begin(), wanted.end(), 0);
      for (int v : pool)
        if (!used[v]) wanted[v] = 1;
      const std::vector<int> path = shortest_path(mesh, length, in_tree, wanted, blocked);
      if (path.empty())
        throw CoverError("singular vertex " + std::to_string(start) +
                         " cannot be joined to its group without crossing another group's path");
      for (int h : path) {
        keep[mesh.edge(h)] = 1;
        out.path_edges.push_back(mesh.edge(h));
        in_tree[mesh.head(h)] = 1;
      }
      const int reached = mesh.head(path.back());
      used[reached] = 1;
      group.push_back(reached);
    }
    for (int v = 0; v < nv; ++v)
      if (in_tree[v]) blocked[v] = 1;  // later groups go around this one
    out.groups.push_back(std::move(group));
  };
  if (groups) {
    check_groups(k, N, *groups);
    for (const std::vector<int>& g : *groups) grow_group(g[0], g, static_cast<int>(g.size()));
  }
  const std::vector<int>& same = chi > 0 ? positive : negative;
  const std::vector<int>& other = chi > 0 ? negative : positive;
  for (int g = 0; g < std::abs(chi) && N > 1 && !groups; ++g) {
    int start = -1;
    for (int v : same)
      if (!used[v]) {
        start = v;
        break;
      }
    if (start < 0) break;
    grow_group(start, same, N);
  }
  for (int v : same)
    if (!used[v] && !groups) grow_group(v, other, 2);

  out.cut = grow_cut_graph(mesh, matching, k, -1, &keep);
  out.expected_components = N == 1 ? 0 : static_cast<int>(out.groups.size());
  std::vector<int> comp;
  out.components = essential_components(mesh, out.cut, comp);
  std::vector<char> has(out.components, 0);
  for (int v = 0; v < nv; ++v)
    if (k[v] != 0 && comp[v] >= 0) has[comp[v]] = 1;
  for (char c : has) out.components_with_singularities += c;
  out.extra_components = out.components - out.components_with_singularities;
  return out;
}

}  // namespace bcs
