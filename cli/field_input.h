#pragma once
// The field options shared by `bcs field` and `bcs cover`: --n N with one of --smoothest,
// --singularities SPEC [--holonomy H], --field IN.rosy; and --no-refine. One parser, one help
// text, so both commands accept exactly the same field requests.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cli/args.h"
#include "core/field/rosy_field.h"
#include "core/field/singularities.h"
#include "core/mesh/homology.h"

namespace bcs::cli {

void add_field_input_options(std::set<std::string>& with_value, std::set<std::string>& flags);
const char* field_input_help();

// The start `bcs field` and `bcs cover` share: `with_value` and `flags` are the command's own
// options; --json, --report FILE, --help and the mesh and field options are added. Prints
// `help` followed by the field and mesh option texts for --help (then nullopt); throws Error
// unless exactly one MESH is given.
std::optional<Args> parse_field_command(const std::vector<std::string>& argv, std::set<std::string> with_value,
                                        std::set<std::string> flags, const char* command, const char* help);

// SPEC = comma-separated VERTEX:K (0-based ids), e.g. "12:1,873:-1"; H = GENERATOR:K.
std::vector<Singularity> parse_singularity_spec(const std::string& spec, int num_vertices);
std::vector<std::pair<int, int>> parse_holonomy_spec(const std::string& spec, int num_generators);

struct FieldInput {
  SurfaceMesh mesh;                 // the field mesh: the input mesh, or its refinement
  std::vector<DualLoop> generators; // on `mesh`, numbered as for the input mesh
  RosyField field;
  std::string source;               // "smoothest", "singularities" or "field"
  int faces_added = 0, vertices_added = 0;
  double solve_ms = 0;
};

// Throws Error/FieldError with one line for a missing or contradictory request.
FieldInput field_from_args(SurfaceMesh input, const Args& args);

}  // namespace bcs::cli
