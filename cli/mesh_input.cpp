#include "cli/mesh_input.h"

#include "core/common/error.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/repair/require_closed_manifold.h"

namespace bcs::cli {

void add_mesh_input_options(std::set<std::string>& with_value, std::set<std::string>& flags) {
  with_value.insert("weld-tolerance");
  for (const char* f : {"weld", "orient", "fill-holes", "remove-degenerate", "drop-unused", "largest-component",
                        "repair-all"})
    flags.insert(f);
}

const char* mesh_input_help() {
  return "repair options (each reported; none runs unless asked):\n"
         "  --weld                merge coincident vertices (always on for glTF); renumbers vertices\n"
         "  --weld-tolerance T    welding distance relative to the bounding-box diagonal (default 1e-6)\n"
         "  --orient              make face orientation consistent, outward for closed parts\n"
         "  --fill-holes          close every boundary loop (new centre vertices are appended)\n"
         "  --remove-degenerate   fix zero-area faces (collapse needles, flip caps) and drop faces\n"
         "                        that repeat a vertex\n"
         "  --largest-component   keep the component with the most faces; renumbers vertices\n"
         "  --drop-unused         remove vertices no face uses; renumbers vertices\n"
         "  --repair-all          all of the above\n"
         "  Order: weld, remove-degenerate, orient, fill-holes, largest-component, drop-unused.\n"
         "  When ids are renumbered, write the repaired mesh (--out) and use its ids.\n";
}

MeshInput load_mesh_with_repairs(const std::string& path, const Args& args) {
  const bool all = args.has("repair-all");
  LoadOptions load;
  load.weld = all || args.has("weld");
  load.weld_tolerance = args.double_value("weld-tolerance", load.weld_tolerance);
  if (!(load.weld_tolerance >= 0 && load.weld_tolerance < 1))
    throw Error("--weld-tolerance must be in [0, 1) (a fraction of the bounding-box diagonal)");
  MeshInput in;
  in.soup = read_mesh(path, load);
  const size_t vertices_read = in.soup.positions.size();
  RepairOptions o;
  o.orient = all || args.has("orient");
  o.fill_holes = all || args.has("fill-holes");
  o.remove_degenerate = all || args.has("remove-degenerate");
  o.drop_unused = all || args.has("drop-unused");
  o.largest_component = all || args.has("largest-component");
  if (load.weld) {
    in.report.push_back("weld: " + std::to_string(vertices_read) + " vertices after welding (tolerance " +
                        args.value_or("weld-tolerance", "1e-6") + " of the bounding-box diagonal)");
    in.renumbered = true;
  }
  in.repairs = apply_repairs(in.soup, o);
  for (const auto& r : in.repairs) {
    in.report.push_back(r.message);
    in.renumbered = in.renumbered || r.renumbered;
  }
  return in;
}

ClosedMeshInput load_closed_manifold(const std::string& path, const Args& args) {
  MeshInput in = load_mesh_with_repairs(path, args);
  SurfaceMesh mesh = require_closed_manifold(in.soup);
  return {std::move(in), std::move(mesh)};
}

}  // namespace bcs::cli
