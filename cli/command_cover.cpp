// `bcs cover`: the branched covering space of a mesh for an N-RoSy field, verified, written as
// a mesh (+ map, base, field, cut graph) with a JSON report of its topology.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/cover_report_json.h"
#include "cli/field_input.h"
#include "cli/json_report.h"
#include "cli/mesh_input.h"
#include "cli/realize_cover.h"
#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/cover/branched_cover.h"
#include "core/cover/cover_layout.h"
#include "core/cover/cover_map_file.h"
#include "core/cover/cover_memory.h"
#include "core/cover/cut_graph.h"
#include "core/cover/layer_palette.h"
#include "core/cover/safe_base.h"
#include "core/cover/verified_cover.h"
#include "core/cover/verify_cover.h"
#include "core/field/holonomy.h"
#include "core/field/rosy_file.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/io/mesh_io.h"
#include "core/realize/realization.h"

namespace bcs::cli {

namespace {

const char* kHelp =
    "usage: bcs cover MESH --n N (--smoothest | --singularities SPEC [--holonomy H] | --field FIELD.rosy)\n"
    "                 --out COVER.obj|.ply|.glb [--map COVER.map] [--base-out BASE.obj] [--field-out FIELD.rosy]\n"
    "                 [--cut-graph EDGES.txt] [--json] [--report FILE] [--realization colocated|stacked]\n"
    "                 [--realize colocated|stacked|laplacian|tubes]\n"
    "                 [--max-memory MB] [--seed FACE] [--no-refine] [repair options]\n\n"
    "Builds the N-sheeted branched cover of a closed orientable mesh for an N-RoSy field (the\n"
    "surface on which the field lifts to an ordinary vector field), checks it (closed manifold,\n"
    "covering map, Riemann-Hurwitz, preimages, lifted indices) and writes it.\n\n"
    "  --out COVER           .obj/.ply: exact topology; .glb: for viewers, one colour per layer\n"
    "  --map COVER.map       `bcsmap N F_base V_base F_cover V_cover`, then `f BASEFACE LAYER DIRECTION`\n"
    "                        per cover face and `v BASEVERTEX` per cover vertex (ids of the refined base)\n"
    "  --base-out BASE.obj   the base the cover maps onto (the input, or its refinement: original\n"
    "                        vertices first, new ones appended)\n"
    "  --field-out F.rosy    the field on that base\n"
    "  --cut-graph EDGES     one line `u w gap essential(0/1)` per cut-graph edge\n"
    "  --realization MODE    colocated (default: every cover vertex at its base vertex) or stacked\n"
    "                        (layer l lifted by l x spacing); --layers is its older name\n"
    "  --realize MODE        write the cover realized as the app shows it (docs/realization.md):\n"
    "                        colocated, stacked (1.5 radii apart), laplacian (layers joined by\n"
    "                        Laplacian smoothing) or tubes (layers joined by tubes to docking\n"
    "                        stations; the cover is rebuilt on a refined base, which the map,\n"
    "                        --base-out, --field-out and --cut-graph then describe); --json adds\n"
    "                        realization {mode, chi, components, genus, self_intersections}\n"
    "                        measured on the written mesh\n"
    "  --max-memory MB       refuse covers estimated above MB (default 2048)\n"
    "  --seed FACE           seed face of the region growing (default: farthest from singularities)\n"
    "  --json                print the JSON report on stdout; --report FILE writes it to FILE\n";

std::string cut_graph_text(const SurfaceMesh& base, const CutGraph& cut) {
  std::string s;
  for (int e : cut_graph_edges(base, cut)) {
    const int h = base.edge_halfedge(e);
    s += std::to_string(base.tail(h)) + " " + std::to_string(base.head(h)) + " " + std::to_string(cut.layer_gap[e]) +
         (cut.layer_gap[e] != 0 ? " 1\n" : " 0\n");
  }
  return s;
}

void write_text(const std::string& path, const std::string& text, const char* what) {
  std::ofstream f(path, std::ios::binary);
  if (!(f << text)) throw Error(path + ": cannot write the " + what);
}

}  // namespace

int run_cover(const std::vector<std::string>& argv) {
  const std::optional<Args> parsed = parse_field_command(
      argv, {"out", "map", "base-out", "field-out", "cut-graph", "realization", "layers", "realize", "max-memory", "seed"}, {},
      "cover", kHelp);
  if (!parsed) return 0;
  const Args& args = *parsed;
  const auto out = args.value("out");
  if (!out) throw Error("--out COVER.obj|.ply|.glb is required");
  const MeshFormat out_format = mesh_format_from_path(*out);
  if (out_format != MeshFormat::obj && out_format != MeshFormat::ply && out_format != MeshFormat::glb)
    throw Error(*out + ": the cover is written as .obj, .ply or .glb");
  const RealizationMode realization =
      parse_scene_realization_mode(args.value_or("realization", args.value_or("layers", "colocated")), "--realization");
  const std::optional<RealizationMode> realize = realize_option(args);
  const int max_memory = args.int_value("max-memory", static_cast<int>(kDefaultCoverMemoryLimitMB));
  if (max_memory < 1) throw Error("--max-memory must be a positive number of MB");

  const auto t_load = std::chrono::steady_clock::now();
  ClosedMeshInput loaded = load_closed_manifold(args.positional()[0], args);
  const double load_ms = ms_since(t_load);
  // Refuse hopeless sizes before solving anything (the base only grows from here).
  if (args.has("n")) check_cover_memory(args.int_value("n", 1), loaded.mesh.num_faces(), max_memory);
  FieldInput in = field_from_args(std::move(loaded.mesh), args);
  const int N = in.field.N;

  // The field as principal matching reads it; a rotation on the pi/N tie is ambiguous.
  const auto t_safe = std::chrono::steady_clock::now();
  const FaceFrames frames = face_frames(in.mesh);
  const EdgeMatching matching = principal_matching(in.mesh, edge_transport(in.mesh, frames), in.field);
  if (!is_representable(matching))
    throw CoverError("the field turns by " + std::to_string(max_rotation_over_bound(matching)) +
                     " x pi/N across some edge, where principal matching is ambiguous: re-solve or smooth the field");
  const std::vector<int> k0 = vertex_index_k(in.mesh, matching, angle_defects(in.mesh));
  const std::vector<int> holonomy = generator_holonomies(in.mesh, matching, in.generators);
  if (args.has("no-refine")) {
    const auto bad = singular_edges(in.mesh, k0);
    if (!bad.empty()) {
      const int h = in.mesh.edge_halfedge(bad[0]);
      throw CoverError("singular vertices " + std::to_string(in.mesh.tail(h)) + " and " + std::to_string(in.mesh.head(h)) +
                       " share an edge (" + std::to_string(bad.size()) +
                       " such edges), so their lifts would form multi-edges: drop --no-refine to split them");
    }
  }
  const int seed = args.int_value("seed", -1);
  const double check_ms = ms_since(t_safe);
  // Safe base, memory check, cut graph, cover and verification (throws with the numbers).
  const auto built = std::make_shared<const VerifiedCover>(build_verified_cover(in.mesh, in.field, k0, seed, max_memory));
  const auto t_realize = std::chrono::steady_clock::now();
  const auto stage = realize ? realize_cover(*realize, in, built) : nullptr;
  const double realize_ms = ms_since(t_realize);
  // What is written: the cover, or the one the realization placed (tubes: on a refined base).
  const VerifiedCover& written = stage ? *stage->cover : *built;
  const SafeBase& safe = written.safe;
  const CutGraph& cut = written.cut;
  const BranchedCover& cover = written.cover;
  const CoverReport& report = written.report;
  const double safe_ms = check_ms + built->safe_ms, build_ms = built->build_ms, verify_ms = built->verify_ms;

  const auto t_out = std::chrono::steady_clock::now();
  TriangleSoup soup = cover.mesh.to_soup();
  soup.name = "cover";
  if (stage) soup.positions = stage->positions();
  else if (realization == RealizationMode::stacked) soup.positions = stacked_positions(cover, 0.6 * bounding_box_diagonal(safe.mesh.positions()));
  write_mesh(*out, soup, out_format == MeshFormat::glb ? cover_face_colours(cover) : std::vector<Rgb>{});
  if (auto p = args.value("map")) write_cover_map(*p, cover_map_of(cover, safe.mesh.num_vertices()));
  if (auto p = args.value("base-out")) write_mesh(*p, safe.mesh.to_soup());
  if (auto p = args.value("field-out")) write_rosy_file(*p, face_frames(safe.mesh), safe.field);
  if (auto p = args.value("cut-graph")) write_text(*p, cut_graph_text(safe.mesh, cut), "cut graph");
  const double out_ms = ms_since(t_out);

  nlohmann::json j = cover_report_json(report);
  j["source"] = in.source;
  j["base_faces"] = safe.mesh.num_faces();
  j["base_vertices"] = safe.mesh.num_vertices();
  j["generators"] = nlohmann::json::array();
  for (size_t i = 0; i < holonomy.size(); ++i) j["generators"].push_back({{"id", i}, {"holonomy_k", holonomy[i]}});
  j["cut_edges"] = cut_graph_edges(safe.mesh, cut).size();
  j["essential_cut_edges"] = essential_cut_graph_edges(cut).size();
  j["seed_face"] = cut.seeds.empty() ? -1 : cut.seeds[0];
  j["refined_faces_added"] = in.faces_added + safe.faces_added;
  j["singular_edges_split"] = safe.edges_split;
  j["memory_estimate_mb"] = (cover_memory_estimate(N, safe.mesh.num_faces()) + (1 << 20) - 1) >> 20;
  j["repairs"] = loaded.input.report;
  j["timings_ms"] = {{"load", load_ms},          {"field", in.solve_ms}, {"safe_base", safe_ms},
                     {"construction", build_ms}, {"verification", verify_ms}, {"output", out_ms}};
  if (stage) {
    j["realization"] = realization_report_json(*stage);
    j["timings_ms"]["realization"] = realize_ms;
  }
  if (write_json_report(args, j)) return 0;
  for (const auto& line : loaded.input.report) std::printf("repair: %s\n", line.c_str());
  std::printf("%d-fold branched cover of %d faces (chi %d, %d faces added by refinement): %d faces, %d vertices\n", N,
              safe.mesh.num_faces(), report.chi_base, in.faces_added + safe.faces_added, report.faces, report.vertices);
  std::printf("chi %d, %d component%s, genus %s, handles %d%s\n", report.chi_cover, report.components,
              report.components == 1 ? "" : "s", report.genus ? std::to_string(*report.genus).c_str() : "per component",
              report.handles,
              report.handles_formula ? (" (formula N g(S) + (S/2 - 1)(N - 1) = " + std::to_string(*report.handles_formula) + ")").c_str() : "");
  std::printf("Riemann-Hurwitz: %d = %d (%s); %zu ramified or singular base vertices; all checks passed\n",
              report.riemann_hurwitz_lhs, report.riemann_hurwitz_rhs, report.riemann_hurwitz_holds ? "holds" : "FAILS",
              report.ramification.size());
  std::printf("cut graph %zu edges, essential %zu; timings: construction %.1f ms, verification %.1f ms, output %.1f ms\n",
              cut_graph_edges(safe.mesh, cut).size(), essential_cut_graph_edges(cut).size(), build_ms, verify_ms, out_ms);
  if (stage) std::printf("%s\n", realization_report_line(*stage).c_str());
  return 0;
}

}  // namespace bcs::cli
