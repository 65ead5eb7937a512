#pragma once
// A device's memory budget for a scene's cover and its other heavy stages (issue 12). Phones and tablets fail to grow a
// page's wasm memory, or kill the tab, far below the app's 2 GB cap (Android Chrome around
// 250-300 MB, iOS Safari near 600 MB), so the page gives the scene the budget of the device
// it runs on. Before a cover is built its peak is estimated: the bytes in use now (the mesh
// and field stages, the cover shown, which is kept until the new one replaces it) plus
// kCoverBytesPerTriangle per cover triangle (core/cover/cover_memory.h; in the wasm app the
// heap grew by 150-195 bytes per cover triangle for covers of 0.2-0.6 M triangles, heap
// growth's over-allocation included). Above the budget the edit is refused in one line with
// the estimate and what fits: "4.1 GB needed, 600 MB available here: try N <= 12 or a
// 20k-face surface".
#include <cstdint>
#include <functional>
#include <string>

namespace bcs {

struct MemoryBudget {
  std::int64_t bytes = 0;                 // 0: no budget but the cover memory limit's
  std::function<std::int64_t()> in_use;  // bytes in use now (the app: malloc's); none: 0
};

// "4.1 GB", "600 MB", "12 kB": one decimal below 10 of a unit.
std::string memory_size(std::int64_t bytes);

// The estimated peak while a cover of N x faces triangles is built, with `in_use` bytes in use.
std::int64_t cover_peak_bytes(std::int64_t in_use, int N, int faces);

// The largest N (at most `max_n`) whose cover of `faces` faces fits `budget`; 0 if none does.
int largest_n_within(std::int64_t budget, std::int64_t in_use, int faces, int max_n);
// The largest face count whose N-fold cover fits `budget`, rounded down to two significant
// digits (what a message can offer); 0 if none does.
int largest_faces_within(std::int64_t budget, std::int64_t in_use, int N);

// Throws CoverError ("X needed, Y available here: try N <= n or a F-face surface") when the
// N-fold cover of `faces` faces does not fit the budget; does nothing without a budget.
// `max_n`: the largest N the scene may have (also bounded by its largest cover).
void check_cover_budget(const MemoryBudget& budget, int N, int faces, int max_n);

// The scene's other heavy stages, estimated the same way before they run: the bytes in use
// plus stage_cost(stage): a fixed part and a part per face of the mesh (the field's) or per
// triangle of the colocated cover (a realization's). Measured in wasm
// (bench/timings/memory_figures.cpp: the heap's footprint after the stage less the bytes in
// use before it, an upper bound of the stage's extra peak) over a range of sizes, rounded up
// so every measured figure is below the estimate; the figures are in memory_budget.cpp.
enum class HeavyStage {
  factorisation,  // a new mesh: its Laplacian's factorisation and the prescribed field's solve
  smoothest,      // the smoothest field: the connection Laplacian's factorisation, its iterations
  laplacian,      // the Laplacian layer connection (per cover triangle)
  tubes,          // the tube realization: refined base, cover on it, tubes (per cover triangle)
  deformation,    // the deformation by handles, on top of its realization (per cover triangle)
};
struct StageCost {
  int per_unit = 0;        // bytes per face or cover triangle
  std::int64_t fixed = 0;  // bytes whatever the size (the tubes and stations)
};
StageCost stage_cost(HeavyStage stage);
const char* stage_name(HeavyStage stage);  // "the field's factorisation", for the refusal

// Throws CoverError when `stage` on `units` faces or cover triangles (N x `faces` for a
// realization: N = 1 for a field stage) does not fit the budget: "X needed for the
// <stage name>, Y available here: try N <= n or a F-face surface" (N only for a realization,
// `max_n` as above). Does nothing without a budget.
void check_stage_budget(const MemoryBudget& budget, HeavyStage stage, int N, int faces, int max_n);

}  // namespace bcs
