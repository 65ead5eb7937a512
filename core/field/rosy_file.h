#pragma once
// The `.rosy` field file (a contract other tools read). Text: first line `rosy N F`, then F
// lines `x y z`, one 3D vector per face (at least 9 significant digits; we write 17), tangent
// to it: the representative direction; the N directions are its rotations by 2 pi j / N about
// the face normal (right-hand rule with the face's vertex order). Readers project onto the
// face plane and normalise (rosy_from_vectors); a zero vector is an error.
#include <string>
#include <string_view>
#include <vector>

#include "core/field/rosy_field.h"

namespace bcs {

struct RosyFile {
  int N = 0;
  std::vector<Vec3> vectors;
};

// Throws ParseError (`NAME:LINE: what`) for a bad header, a count that does not match the
// lines, non-numbers, or trailing data. Never allocates from the declared count alone.
RosyFile parse_rosy(std::string_view text, const std::string& name);
RosyFile read_rosy_file(const std::string& path);

std::string rosy_string(const FaceFrames& frames, const RosyField& field);
void write_rosy_file(const std::string& path, const FaceFrames& frames, const RosyField& field);

// The field of a file on a given mesh: refuses (FieldError) a file whose F disagrees with the
// mesh or whose N disagrees with `expected_N` (when > 0), then projects and normalises.
RosyField rosy_field_on_mesh(const RosyFile& file, const FaceFrames& frames, int expected_N);

}  // namespace bcs
