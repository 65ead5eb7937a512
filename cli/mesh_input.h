#pragma once
// Reading a mesh for any `bcs` command, with the repair options they all share
// (--weld, --weld-tolerance, --orient, --fill-holes, --remove-degenerate, --drop-unused,
// --largest-component, --repair-all). One parser, one help text, one order of repairs
// (core/mesh/repair/repair.h), so `info`, `field` and `cover` behave alike.
#include <set>
#include <string>
#include <vector>

#include "cli/args.h"
#include "core/mesh/repair/repair.h"
#include "core/mesh/surface_mesh.h"
#include "core/mesh/triangle_soup.h"

namespace bcs::cli {

// Adds the repair options to a command's option sets (before constructing its Args).
void add_mesh_input_options(std::set<std::string>& with_value, std::set<std::string>& flags);
// The lines of --help describing them.
const char* mesh_input_help();

struct MeshInput {
  TriangleSoup soup;                  // as read, then repaired
  std::vector<RepairReport> repairs;  // what each requested repair did
  std::vector<std::string> report;    // one line per repair, for people
  bool renumbered = false;            // some repair (or welding) changed vertex ids
};

// Reads `path` (throws ParseError for an unreadable file) and applies the requested repairs.
MeshInput load_mesh_with_repairs(const std::string& path, const Args& args);

// The same, then the closed-manifold gate of fields and covers (MeshError: one line with the
// fix, e.g. "...; add --fill-holes").
struct ClosedMeshInput {
  MeshInput input;
  SurfaceMesh mesh;
};
ClosedMeshInput load_closed_manifold(const std::string& path, const Args& args);

}  // namespace bcs::cli
