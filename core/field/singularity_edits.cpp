#include "core/field/singularity_edits.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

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

std::string index_text(int k, int N) {
  const int g = std::gcd(std::abs(k), N);
  const int num = g ? k / g : 0, den = g ? N / g : 1;
  std::string t = (num > 0 ? "+" : "") + std::to_string(num);
  return den == 1 ? t : t + "/" + std::to_string(den);
}

namespace {

// One step of `step` (+-1) on the singularity whose index error grows least; an entry
// reaching 0 only when no other can take the step. False when none can.
bool step_least_change(std::vector<int>& k, const std::vector<double>& exact, int step) {
  int best = -1;
  bool best_zeroes = true;
  double best_error = 0;
  for (size_t i = 0; i < k.size(); ++i) {
    if (k[i] == 0) continue;  // removed earlier: stays removed
    const int next = k[i] + step;
    const bool zeroes = next == 0;
    const double error = std::abs(next - exact[i]);
    if (best < 0 || (best_zeroes && !zeroes) || (zeroes == best_zeroes && error < best_error - 1e-12)) {
      best = static_cast<int>(i);
      best_zeroes = zeroes;
      best_error = error;
    }
  }
  if (best < 0) return false;
  k[best] += step;
  return true;
}

std::string changes_text(const SingularitySet& design, int design_N, const std::vector<int>& k, int new_N) {
  std::vector<std::string> items;
  for (size_t i = 0; i < design.size(); ++i)
    if (static_cast<long long>(k[i]) * design_N != static_cast<long long>(design[i].k) * new_N)
      items.push_back("vertex " + std::to_string(design[i].vertex) + ": " + index_text(design[i].k, design_N) + " -> " +
                      (k[i] == 0 ? std::string("removed") : index_text(k[i], new_N)));
  if (items.empty()) return "";
  std::string list;
  const size_t shown = std::min<size_t>(items.size(), 3);
  for (size_t i = 0; i < shown; ++i) list += (i ? ", " : "") + items[i];
  if (items.size() > shown) list += ", and " + std::to_string(items.size() - shown) + " more";
  return std::to_string(items.size()) + (items.size() == 1 ? " index" : " indices") + " rounded to the nearest k/" +
         std::to_string(new_N) + " (" + list + ")";
}

}  // namespace

RescaledSingularities rescale_for_n(const SingularitySet& design, int design_N, int new_N, int chi, int fallback_vertex) {
  std::vector<int> k;
  std::vector<double> exact;
  long long sum = 0;
  for (const auto& x : design) {
    exact.push_back(static_cast<double>(x.k) * new_N / design_N);
    int r = static_cast<int>(std::lround(exact.back()));
    if (r == 0) r = x.k > 0 ? 1 : -1;  // a singularity stays one where Poincare-Hopf allows
    k.push_back(r);
    sum += r;
  }
  long long diff = static_cast<long long>(new_N) * chi - sum;
  const int step = diff > 0 ? 1 : -1;
  while (diff != 0 && step_least_change(k, exact, step)) diff -= step;
  SingularitySet t;
  for (size_t i = 0; i < design.size(); ++i) t.push_back({design[i].vertex, k[i]});
  std::string what = changes_text(design, design_N, k, new_N);
  if (diff != 0) {
    t.push_back({fallback_vertex, static_cast<int>(diff)});
    what += std::string(what.empty() ? "" : "; ") + "added " + index_text(static_cast<int>(diff), new_N) + " at vertex " +
            std::to_string(fallback_vertex);
  }
  const bool as_designed = what.empty();
  if (as_designed) what = "every index kept";
  else what += " so that they sum to N chi = " + std::to_string(static_cast<long long>(new_N) * chi);
  return {normalized(t), "N " + std::to_string(design_N) + " -> " + std::to_string(new_N) + ": " + what, as_designed};
}

}  // namespace bcs
