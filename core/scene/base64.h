#pragma once
// Base64 (RFC 4648, with padding) for putting a user's mesh file, which may be binary (PLY,
// GLB), into a scene's JSON: JSON strings must be valid UTF-8, raw bytes are not.
#include <string>
#include <string_view>

namespace bcs {

std::string base64_encode(std::string_view bytes);
// Throws Error for characters outside the alphabet or a bad length.
std::string base64_decode(std::string_view text);

}  // namespace bcs
