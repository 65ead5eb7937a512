// The scene JSON (core/scene/scene_params.h) on arbitrary text: check_scene_json.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fuzz/scene_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bcs::fuzz::check_scene_json(std::string(bcs::fuzz::text_of(data, size)));
  return 0;
}
