#pragma once
// Runs the parts of a set-up in order for about a step's budget, for the classes that spread
// one over frames (a scene job's steps) in parts of known relative cost. At least one part
// runs; another only where it would fit, its time predicted from the last part's time scaled
// by their costs (parts differ by up to 3x, so the last one's time alone overshoots).
#include <chrono>
#include <span>

#include "core/common/stopwatch.h"

namespace bcs {

// Runs run(i) for i = next, next + 1, ... below cost.size() within budget_ms as above;
// returns the first part not run. Whatever run() throws passes through.
template <class Run>
int run_parts_within(int next, std::span<const double> cost, double budget_ms, Run&& run) {
  const auto start = std::chrono::steady_clock::now();
  const int end = static_cast<int>(cost.size());
  while (next < end) {
    const double before = ms_since(start);
    run(next);
    const double now = ms_since(start);
    const int last = next++;
    if (next == end || now + (now - before) * cost[next] / cost[last] >= budget_ms) break;
  }
  return next;
}

}  // namespace bcs
