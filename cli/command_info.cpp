// `bcs info MESH`: the validation report, for people or as JSON, after optional repairs.
#include <cstdio>
#include <fstream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/json_report.h"
#include "cli/mesh_input.h"
#include "core/common/error.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/repair/validate.h"
#include "core/mesh/repair/validation_report_format.h"

namespace bcs::cli {

namespace {

void print_info_help() {
  std::printf(
      "usage: bcs info MESH [--json] [--report FILE] [repair options] [--out FIXED.obj]\n\n"
      "Reads MESH (.obj .off .ply .gltf .glb) and reports V, E, F, Euler characteristic, components,\n"
      "boundary loops, non-manifold edges and vertices, orientability, degenerate, duplicate and\n"
      "invalid faces, unused vertices, NaN/Inf coordinates and the genus (when it is a closed,\n"
      "connected, orientable manifold). Exit status 0 for any readable mesh, even a broken one;\n"
      "1 with a one-line message on stderr when the file cannot be read.\n\n"
      "options:\n"
      "  --json          print one JSON object (schema 1) on stdout instead of the text report\n"
      "  --report FILE   also write that JSON object to FILE\n"
      "  --out FILE      write the (repaired) mesh to FILE (.obj or .ply keep ids; .glb for viewers)\n"
      "  --help          this text\n\n%s",
      mesh_input_help());
}

}  // namespace

int run_info(const std::vector<std::string>& argv) {
  std::set<std::string> with_value{"report", "out"}, flags{"json", "help"};
  add_mesh_input_options(with_value, flags);
  const Args args(argv, with_value, flags);
  if (args.has("help")) {
    print_info_help();
    return 0;
  }
  if (args.positional().size() != 1)
    throw Error("info needs exactly one mesh file (bcs info MESH [options]; see bcs info --help)");
  const std::string path = args.positional()[0];
  const MeshInput in = load_mesh_with_repairs(path, args);
  const ValidationReport report = validate(in.soup);

  nlohmann::json j = report_json(report);
  j["file"] = path;
  nlohmann::json repairs = nlohmann::json::array();
  for (const auto& r : in.repairs)
    repairs.push_back({{"name", r.name}, {"changed", r.changed}, {"renumbered", r.renumbered}, {"message", r.message}});
  j["repairs"] = repairs;
  j["renumbered"] = in.renumbered;
  if (auto out = args.value("out")) {
    write_mesh(*out, in.soup);
    j["written"] = *out;
  }
  if (write_json_report(args, j)) return 0;
  for (const auto& line : in.report) std::printf("%s\n", line.c_str());
  std::printf("%s", report_text(report).c_str());
  if (auto out = args.value("out"))
    std::printf("wrote %s%s\n", out->c_str(), in.renumbered ? " (vertex ids renumbered: use this file's ids)" : "");
  return 0;
}

}  // namespace bcs::cli
