// Base64 (core/scene/base64.h) on arbitrary text and bytes. Decoding refuses with a one-line
// Error or gives 3 bytes per 4 characters less the padding, whose encoding decodes to the same
// bytes; any bytes encode to text that decodes to them.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/error.h"
#include "core/scene/base64.h"
#include "tests/fuzz/fuzz_check.h"

using namespace bcs;
using bcs::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::text_of(data, size);
  const std::string encoded = base64_encode(text);
  require(encoded.size() == (size + 2) / 3 * 4, "the encoding has the wrong length");
  require(base64_decode(encoded) == text, "encoded bytes do not decode to themselves");
  std::string decoded;
  try {
    decoded = base64_decode(text);
  } catch (const Error& e) {
    fuzz::require_one_line(e, "base64");
    return 0;
  }
  const std::size_t pad = text.ends_with("==") ? 2 : text.ends_with("=") ? 1 : 0;
  require(decoded.size() == size / 4 * 3 - pad, "the decoding has the wrong length");
  require(base64_decode(base64_encode(decoded)) == decoded, "decoded bytes do not survive encoding");
  return 0;
}
