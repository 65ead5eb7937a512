// Loading a 1M-triangle binary PLY and building its connectivity (issue 3: goal <= 1 s native
// for both together). The file is a fine torus written once with our PLY writer into a temp
// folder; an OBJ of the same mesh shows what text parsing costs.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "core/mesh/io/mesh_io.h"
#include "core/mesh/primitives.h"
#include "core/mesh/surface_mesh.h"

namespace {

// Writes the mesh once per machine (to a temporary name, then renamed, so concurrent runs never
// read a half-written file).
std::string cached_file(const char* ext) {
  const auto dir = std::filesystem::temp_directory_path() / "bcs_mesh_load_bench";
  std::filesystem::create_directories(dir);
  const auto path = dir / (std::string("torus_1m") + ext);
  if (!std::filesystem::exists(path)) {
    const auto tmp = dir / ("tmp_" + std::to_string(getpid()) + ext);
    bcs::write_mesh(tmp.string(), bcs::make_torus(1'000'000));
    std::filesystem::rename(tmp, path);
  }
  return path.string();
}

void report(benchmark::State& state, const bcs::TriangleSoup& soup, const std::string& path) {
  state.counters["V"] = static_cast<double>(soup.positions.size());
  state.counters["F"] = static_cast<double>(soup.triangles.size());
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}

// Reading alone, for one format of the same mesh.
void BM_Read(benchmark::State& state, const char* ext) {
  const std::string path = cached_file(ext);
  bcs::TriangleSoup soup;
  for (auto _ : state) {
    soup = bcs::read_mesh(path);
    benchmark::DoNotOptimize(soup.triangles.data());
  }
  report(state, soup, path);
}

void BM_BuildConnectivity(benchmark::State& state) {
  const bcs::TriangleSoup soup = bcs::read_mesh(cached_file(".ply"));
  for (auto _ : state) {
    const bcs::SurfaceMesh mesh = bcs::SurfaceMesh::from_soup(soup);
    benchmark::DoNotOptimize(mesh.twins().data());
  }
  state.counters["F"] = static_cast<double>(soup.triangles.size());
}

void BM_ReadBinaryPlyAndBuildConnectivity(benchmark::State& state) {
  const std::string path = cached_file(".ply");
  int chi = 0;
  for (auto _ : state) {
    const bcs::SurfaceMesh mesh = bcs::SurfaceMesh::from_soup(bcs::read_mesh(path));
    chi = mesh.euler_characteristic();
    benchmark::DoNotOptimize(mesh.twins().data());
  }
  state.counters["chi"] = chi;  // 0: the torus came back whole
}

}  // namespace

BENCHMARK_CAPTURE(BM_Read, binary_ply, ".ply")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildConnectivity)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadBinaryPlyAndBuildConnectivity)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Read, obj, ".obj")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
