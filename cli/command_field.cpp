// `bcs field`: make (smoothest or prescribed) or analyse an N-RoSy field on a mesh, write it
// as a .rosy file, and report what the written field really has.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/field_input.h"
#include "cli/json_report.h"
#include "cli/mesh_input.h"
#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/field/field_analysis.h"
#include "core/field/rosy_file.h"
#include "core/mesh/io/mesh_io.h"

namespace bcs::cli {

namespace {

// The text report lists this many singularities (--json lists all).
constexpr size_t kSingularitiesListed = 20;

const char* kHelp =
    "usage: bcs field MESH --n N (--smoothest | --singularities SPEC [--holonomy H] | --field IN.rosy)\n"
    "                 [--out FIELD.rosy] [--mesh-out MESH.obj] [--no-refine] [--json] [--report FILE]\n"
    "                 [repair options]\n\n"
    "Makes or analyses an N-RoSy field (N directions per face) on a closed orientable mesh and\n"
    "reports its singularities (index k/N at vertices), generator holonomies and smoothness, all\n"
    "measured from the field as written.\n\n"
    "  --out FIELD.rosy      write the field (`rosy N F`, then one vector `x y z` per face)\n"
    "  --mesh-out MESH.obj   write the mesh the field lives on (the input, or its refinement:\n"
    "                        original vertices first, in order, new ones appended)\n"
    "  --json                print one JSON object on stdout instead of the text report\n"
    "  --report FILE         write the same JSON object to FILE\n";

}  // namespace

int run_field(const std::vector<std::string>& argv) {
  const std::optional<Args> parsed = parse_field_command(argv, {"out", "mesh-out"}, {}, "field", kHelp);
  if (!parsed) return 0;
  const Args& args = *parsed;
  const auto t_load = std::chrono::steady_clock::now();
  ClosedMeshInput loaded = load_closed_manifold(args.positional()[0], args);
  const double load_ms = ms_since(t_load);
  const int chi = loaded.mesh.euler_characteristic();
  FieldInput in = field_from_args(std::move(loaded.mesh), args);

  // Everything reported is re-measured from the field as it is written.
  const auto t_write = std::chrono::steady_clock::now();
  const FaceFrames frames = face_frames(in.mesh);
  const std::string text = rosy_string(frames, in.field);
  if (auto out = args.value("out")) {
    std::ofstream f(*out, std::ios::binary);
    if (!(f << text)) throw Error(*out + ": cannot write the field file");
  }
  if (auto out = args.value("mesh-out")) write_mesh(*out, in.mesh.to_soup());
  const double write_ms = ms_since(t_write);
  const auto t_analyse = std::chrono::steady_clock::now();
  const RosyField written = rosy_field_on_mesh(parse_rosy(text, "written field"), frames, in.field.N);
  const FieldAnalysis a = analyze_field(in.mesh, written, in.generators);
  const double analyse_ms = ms_since(t_analyse);

  nlohmann::json j;
  j["schema"] = 1;
  j["N"] = a.N;
  j["chi"] = chi;
  j["source"] = in.source;
  j["V"] = in.mesh.num_vertices();
  j["F"] = in.mesh.num_faces();
  j["singularities"] = nlohmann::json::array();
  for (const auto& s : a.singularities)
    j["singularities"].push_back({{"vertex", s.vertex}, {"k", s.k}, {"index", index_string(s.k, a.N)}});
  j["sum_k"] = a.sum_k;
  j["poincare_hopf"] = a.poincare_hopf;
  j["generators"] = nlohmann::json::array();
  for (size_t i = 0; i < a.holonomy.size(); ++i) j["generators"].push_back({{"id", i}, {"holonomy_k", a.holonomy[i]}});
  j["max_rotation_over_bound"] = a.max_rotation_over_bound;
  j["representable"] = a.representable;
  j["refined_faces_added"] = in.faces_added;
  j["refined_vertices_added"] = in.vertices_added;
  j["energy"] = a.energy;
  j["repairs"] = loaded.input.report;
  j["timings_ms"] = {{"load", load_ms}, {"solve", in.solve_ms}, {"write", write_ms}, {"analyse", analyse_ms}};
  if (in.faces_added > 0 && args.has("out") && !args.has("mesh-out"))
    std::fprintf(stderr, "bcs: note: the mesh was refined (%d faces added) and the field refers to the refined mesh: write it with --mesh-out\n",
                 in.faces_added);
  if (write_json_report(args, j)) return 0;
  for (const auto& line : loaded.input.report) std::printf("repair: %s\n", line.c_str());
  std::printf("%d-RoSy field (%s) on %d vertices, %d faces (chi %d)%s\n", a.N, in.source.c_str(), in.mesh.num_vertices(),
              in.mesh.num_faces(), chi,
              in.faces_added ? (", refined: +" + std::to_string(in.faces_added) + " faces").c_str() : "");
  std::printf("singularities: %zu, sum of k = %lld = N chi (Poincare-Hopf %s)\n", a.singularities.size(), a.sum_k,
              a.poincare_hopf ? "holds" : "FAILS");
  size_t shown = 0;
  for (const auto& s : a.singularities) {
    if (++shown > kSingularitiesListed) {
      std::printf("  ... (%zu more; --json lists all)\n", a.singularities.size() - kSingularitiesListed);
      break;
    }
    std::printf("  vertex %d: index %s\n", s.vertex, index_string(s.k, a.N).c_str());
  }
  for (size_t i = 0; i < a.holonomy.size(); ++i) std::printf("generator %zu: holonomy %d x 2pi/N\n", i, a.holonomy[i]);
  std::printf("largest rotation across an edge: %.3f x pi/N (%s), energy %.6g\n", a.max_rotation_over_bound,
              a.representable ? "reads back with principal matching" : "NOT representable", a.energy);
  return 0;
}

}  // namespace bcs::cli
