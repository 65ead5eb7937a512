// The URL form of a scene on arbitrary text, as the page reads `?scene=VALUE`
// (public/js/scene_bridge.js, fromBase64url): a value outside the base64url alphabet is
// refused before decoding; the rest is mapped to base64 with its padding, decoded (here by the
// core's base64_decode, which must refuse what it cannot decode with a one-line Error) and
// parsed as scene JSON (check_scene_json). A scene that parses also survives its own URL form.
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/error.h"
#include "core/scene/base64.h"
#include "core/scene/scene_params.h"
#include "tests/fuzz/scene_check.h"

using namespace bcs;
using bcs::fuzz::require;

namespace {

bool is_base64url(std::string_view s) {
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) return false;
  return true;
}

// base64url without padding -> base64 with padding (the page's '==='.slice((n + 3) % 4)).
std::string to_base64(std::string_view s) {
  std::string b(s);
  for (char& c : b) c = c == '-' ? '+' : c == '_' ? '/' : c;
  return b + std::string("===").substr((s.size() + 3) % 4);
}

std::string to_base64url(const std::string& text) {
  std::string b = base64_encode(text);
  while (!b.empty() && b.back() == '=') b.pop_back();
  for (char& c : b) c = c == '+' ? '-' : c == '/' ? '_' : c;
  return b;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view value = fuzz::text_of(data, size);
  if (!is_base64url(value)) return 0;
  std::string json;
  try {
    json = base64_decode(to_base64(value));
  } catch (const Error& e) {
    fuzz::require_one_line(e, "base64");
    return 0;
  }
  fuzz::check_scene_json(json);
  try {
    const std::string once = scene_to_json(scene_from_json(json), false);
    require(base64_decode(to_base64(to_base64url(once))) == once, "a scene's URL form does not decode to it");
  } catch (const Error&) {
    // refused: check_scene_json checked the message
  }
  return 0;
}
