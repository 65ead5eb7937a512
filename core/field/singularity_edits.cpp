#include "core/field/singularity_edits.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/common/error.h"

namespace bcs {

SingularitySet normalized(SingularitySet s) {
  std::map<int, int> m;
  for (const auto& x : s) m[x.vertex] += x.k;
  SingularitySet out;
  for (auto [v, k] : m)
    if (k != 0) out.push_back({v, k});
  return out;
}

int k_at(const SingularitySet& s, int vertex) {
  int k = 0;
  for (const auto& x : s)
    if (x.vertex == vertex) k += x.k;
  return k;
}

SingularitySet add_pair(const SingularitySet& s, int plus, int minus) {
  if (plus == minus) throw FieldError("a +- pair needs two different vertices");
  SingularitySet t = s;
  t.push_back({plus, 1});
  t.push_back({minus, -1});
  return normalized(t);
}

SingularitySet move_singularity(const SingularitySet& s, int from, int to) {
  const int k = k_at(s, from);
  if (k == 0) throw FieldError("vertex " + std::to_string(from) + " is not a singularity: nothing to move");
  SingularitySet t = s;
  t.push_back({from, -k});
  t.push_back({to, k});
  return normalized(t);
}

SingularitySet remove_pair(const SingularitySet& s, int a, int b) {
  const int ka = k_at(s, a), kb = k_at(s, b);
  if (a == b || ka == 0 || kb == 0 || ka + kb != 0)
    throw FieldError("only two singularities of opposite index (k and -k) can be removed together");
  SingularitySet t = s;
  t.push_back({a, -ka});
  t.push_back({b, -kb});
  return normalized(t);
}

SingularitySet merge_singularities(const SingularitySet& s, int a, int b) {
  if (a == b) throw FieldError("pick two different singularities to merge");
  if (k_at(s, a) == 0) throw FieldError("vertex " + std::to_string(a) + " is not a singularity: nothing to merge");
  return move_singularity(s, a, b);
}

SingularitySet split_singularity(const SingularitySet& s, int v, int part, int to) {
  const int k = k_at(s, v);
  if (v == to) throw FieldError("split a singularity onto another vertex");
  if (part == 0 || k == 0 || (part > 0) != (k > 0) || std::abs(part) >= std::abs(k))
    throw FieldError("vertex " + std::to_string(v) + " has k = " + std::to_string(k) +
                     ": a split moves part of it (same sign, smaller) to another vertex");
  SingularitySet t = s;
  t.push_back({v, -part});
  t.push_back({to, part});
  return normalized(t);
}

RescaledSingularities rescale_for_n(const SingularitySet& s, int N, int new_N, int chi, int fallback_vertex) {
  SingularitySet t;
  long long sum = 0;
  for (const auto& x : s) {
    const int k = static_cast<int>(std::lround(static_cast<double>(x.k) * new_N / N));
    t.push_back({x.vertex, k});
    sum += k;
  }
  long long diff = static_cast<long long>(new_N) * chi - sum;
  std::string note;
  if (diff != 0) {
    // Put the difference on the singularity whose index moves least, i.e. the one of the
    // same sign as the difference with the largest |k| (or the fallback vertex).
    int best = -1;
    for (size_t i = 0; i < t.size(); ++i)
      if ((t[i].k > 0) == (diff > 0) && (best < 0 || std::abs(t[i].k) > std::abs(t[best].k))) best = static_cast<int>(i);
    if (best < 0) {
      t.push_back({fallback_vertex, static_cast<int>(diff)});
      note = "added k = " + std::to_string(diff) + " at vertex " + std::to_string(fallback_vertex);
    } else {
      t[best].k += static_cast<int>(diff);
      note = "changed vertex " + std::to_string(t[best].vertex) + " by " + std::to_string(diff);
    }
  }
  return {normalized(t), "N " + std::to_string(N) + " -> " + std::to_string(new_N) + ": indices rescaled to the nearest k/" +
                            std::to_string(new_N) +
                            (note.empty() ? "" : "; " + note + " so they sum to N chi = " +
                                                     std::to_string(static_cast<long long>(new_N) * chi))};
}

}  // namespace bcs
