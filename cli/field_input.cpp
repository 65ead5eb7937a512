#include "cli/field_input.h"

#include <chrono>
#include <cstdio>
#include <optional>

#include "cli/mesh_input.h"
#include "core/common/error.h"
#include "core/field/designed_field.h"
#include "core/field/rosy_file.h"
#include "core/field/smoothest_field.h"
#include "core/field/transport.h"

namespace bcs::cli {

void add_field_input_options(std::set<std::string>& with_value, std::set<std::string>& flags) {
  for (const char* v : {"n", "singularities", "holonomy", "field"}) with_value.insert(v);
  for (const char* f : {"smoothest", "no-refine"}) flags.insert(f);
}

const char* field_input_help() {
  return "field (exactly one of --smoothest, --singularities, --field):\n"
         "  --n N                 symmetry order N >= 1 (1: a vector field, 4: a cross field)\n"
         "  --smoothest           the globally smoothest N-RoSy field; singularities fall where they may\n"
         "  --singularities SPEC  prescribed singularities VERTEX:K,... (index K/N, 0-based vertex ids of\n"
         "                        the mesh as read); the K must sum to N chi; \"\" for none (chi = 0)\n"
         "  --holonomy H          generator holonomies GENERATOR:K,... (in multiples of 2 pi/N; default\n"
         "                        the smoothest choice); generators are numbered as --json lists them\n"
         "  --field IN.rosy       an existing field (`rosy N F` + one vector per face); --n optional\n"
         "  --no-refine           refuse instead of refining the mesh when the field would turn by\n"
         "                        pi/N or more across an edge (it would not read back)\n";
}

namespace {

std::vector<std::pair<int, int>> parse_pairs(const std::string& spec, const std::string& what, const std::string& option) {
  std::vector<std::pair<int, int>> out;
  size_t pos = 0;
  if (spec.empty()) throw Error(option + " is empty: give " + what + ":K pairs separated by commas");
  while (pos <= spec.size()) {
    size_t end = spec.find(',', pos);
    if (end == std::string::npos) end = spec.size();
    const std::string item = spec.substr(pos, end - pos);
    const size_t colon = item.find(':');
    if (colon == std::string::npos)
      throw Error(option + " entry '" + item + "' is not " + what + ":K (e.g. 12:1,873:-1)");
    out.emplace_back(parse_int(item.substr(0, colon), option + " " + what + " in '" + item + "'"),
                     parse_int(item.substr(colon + 1), option + " K in '" + item + "'"));
    pos = end + 1;
  }
  return out;
}

}  // namespace

std::vector<Singularity> parse_singularity_spec(const std::string& spec, int nv) {
  std::vector<Singularity> s;
  if (spec.empty()) return s;  // no singularities: valid where chi = 0 (a torus)
  for (auto [v, k] : parse_pairs(spec, "VERTEX", "--singularities")) {
    if (v < 0 || v >= nv)
      throw Error("--singularities: vertex " + std::to_string(v) + " does not exist (the mesh has vertices 0.." +
                  std::to_string(nv - 1) + ")");
    s.push_back({v, k});
  }
  return s;
}

std::vector<std::pair<int, int>> parse_holonomy_spec(const std::string& spec, int ng) {
  auto pairs = parse_pairs(spec, "GENERATOR", "--holonomy");
  for (auto [g, k] : pairs)
    if (g < 0 || g >= ng)
      throw Error("--holonomy: generator " + std::to_string(g) + " does not exist (this surface has " +
                  std::to_string(ng) + " generators" + (ng ? ", 0.." + std::to_string(ng - 1) : "") + ")");
  return pairs;
}

std::optional<Args> parse_field_command(const std::vector<std::string>& argv, std::set<std::string> with_value,
                                        std::set<std::string> flags, const char* command, const char* help) {
  with_value.insert("report");
  flags.insert({"json", "help"});
  add_mesh_input_options(with_value, flags);
  add_field_input_options(with_value, flags);
  Args args(argv, with_value, flags);
  if (args.has("help")) {
    std::printf("%s\n%s\n%s", help, field_input_help(), mesh_input_help());
    return std::nullopt;
  }
  if (args.positional().size() != 1)
    throw Error(std::string("bcs ") + command + " needs exactly one MESH file (see bcs " + command + " --help)");
  return args;
}

FieldInput field_from_args(SurfaceMesh input, const Args& args) {
  const int modes = args.has("smoothest") + args.has("singularities") + args.has("field");
  if (modes != 1) throw Error("give exactly one of --smoothest, --singularities SPEC, --field IN.rosy");
  if (args.has("holonomy") && !args.has("singularities"))
    throw Error("--holonomy goes with --singularities (a given --field has its own holonomies)");
  const int N = args.has("n") ? args.int_value("n", 0) : 0;
  if (!args.has("field") && !args.has("n")) throw Error("--n N is required (the symmetry order, e.g. --n 4)");
  if (args.has("n")) check_rosy_n(N);

  const auto t0 = std::chrono::steady_clock::now();
  FieldInput in;
  in.generators = homology_generators(input).dual_loops;
  if (args.has("field")) {
    in.source = "field";
    const FaceFrames frames = face_frames(input);
    in.field = rosy_field_on_mesh(read_rosy_file(*args.value("field")), frames, N);
    in.mesh = std::move(input);
  } else if (args.has("smoothest")) {
    in.source = "smoothest";
    const FaceFrames frames = face_frames(input);
    in.field = smoothest_field(input, frames, edge_transport(input, frames), N);
    in.mesh = std::move(input);
  } else {
    in.source = "singularities";
    const auto sing = parse_singularity_spec(*args.value("singularities"), input.num_vertices());
    std::vector<std::optional<int>> hol(in.generators.size());
    if (args.has("holonomy"))
      for (auto [g, k] : parse_holonomy_spec(*args.value("holonomy"), static_cast<int>(in.generators.size()))) hol[g] = k;
    PrescribedFieldSolver solver(input, in.generators);
    FieldDesignOptions options;
    options.allow_refine = !args.has("no-refine");
    DesignedField d = design_field(input, in.generators, solver, N, sing, hol, options);
    in.field = std::move(d.field);
    in.generators = std::move(d.generators);
    in.faces_added = d.faces_added;
    in.vertices_added = d.vertices_added;
    in.mesh = std::move(d.mesh);
  }
  in.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return in;
}

}  // namespace bcs::cli
