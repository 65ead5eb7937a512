#pragma once
// The scene JSON check shared by the scene and scene-URL targets: a scene that parses
// serialises, and that JSON parses back to a scene that serialises to the same JSON; a refusal
// is a one-line bcs::Error (any other exception escapes and is reported as a crash).
#include <string>

#include "core/common/error.h"
#include "core/scene/scene_params.h"
#include "tests/fuzz/fuzz_check.h"

namespace bcs::fuzz {

inline void check_scene_json(const std::string& text) {
  SceneParams p;
  try {
    p = scene_from_json(text);
  } catch (const Error& e) {
    require_one_line(e, "");
    return;
  }
  const std::string once = scene_to_json(p);
  std::string twice;
  try {
    twice = scene_to_json(scene_from_json(once));
  } catch (const Error& e) {
    require(false, "a written scene does not read back:", e.what());
  }
  require(once == twice, "the scene changed when written and read back:", once + " -> " + twice);
}

}  // namespace bcs::fuzz
