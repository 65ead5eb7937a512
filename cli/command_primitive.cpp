// `bcs primitive NAME`: writes a built-in closed surface.
#include <cstdio>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/common/error.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/primitives.h"
#include "core/mesh/repair/validate.h"

namespace bcs::cli {

namespace {

void print_primitive_help() {
  std::string names;
  for (const auto& n : primitive_names()) names += (names.empty() ? "" : ", ") + n;
  std::printf(
      "usage: bcs primitive NAME [--faces N] --out FILE\n\n"
      "Writes a built-in closed, manifold, outward-oriented surface: %s.\n"
      "genusG is a smooth plate with G holes (Catmull-Clark subdivided).\n\n"
      "options:\n"
      "  --faces N     approximate number of triangles (default 8000; 8 to 2000000; the nearest\n"
      "                resolution the construction allows is taken)\n"
      "  --out FILE    where to write it (.obj or .ply keep ids; .glb for viewers)\n"
      "  --help        this text\n",
      names.c_str());
}

}  // namespace

int run_primitive(const std::vector<std::string>& argv) {
  const Args args(argv, {"faces", "out"}, {"help"});
  if (args.has("help")) {
    print_primitive_help();
    return 0;
  }
  if (args.positional().size() != 1)
    throw Error("primitive needs exactly one name (bcs primitive NAME --out FILE; see bcs primitive --help)");
  const auto out = args.value("out");
  if (!out) throw Error("primitive needs --out FILE (where to write the mesh)");
  const TriangleSoup s = make_primitive(args.positional()[0], args.int_value("faces", 8000));
  write_mesh(*out, s);
  const ValidationReport r = validate(s);
  std::printf("wrote %s: %s, V %d, F %d, genus %d\n", out->c_str(), s.name.c_str(), r.V, r.F, r.genus.value_or(-1));
  return 0;
}

}  // namespace bcs::cli
