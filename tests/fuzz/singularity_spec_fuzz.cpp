// The CLI's SPEC parsers (cli/field_input.h: --singularities VERTEX:K,... and --holonomy
// GENERATOR:K,...) on arbitrary argument text. The first two bytes give the mesh's vertex
// count, the third its generator count, the rest is the argument (an argument has no NUL
// byte, and one typed with a line break may be quoted back with it, so those are skipped). A
// refusal is a one-line bcs::Error naming the option; a list read has every id in range and
// reads back the same from the SPEC it prints as.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli/field_input.h"
#include "core/common/error.h"
#include "tests/fuzz/fuzz_check.h"

using namespace bcs;
using bcs::fuzz::require;

namespace {

std::string spec_of(const std::vector<std::pair<int, int>>& pairs) {
  std::string s;
  for (auto [id, k] : pairs) s += (s.empty() ? "" : ",") + std::to_string(id) + ":" + std::to_string(k);
  return s;
}

void check_singularities(const std::string& spec, int nv) {
  std::vector<Singularity> s;
  try {
    s = cli::parse_singularity_spec(spec, nv);
  } catch (const Error& e) {
    fuzz::require_one_line(e, "--singularities");
    return;
  }
  std::vector<std::pair<int, int>> pairs;
  for (const auto& x : s) {
    require(x.vertex >= 0 && x.vertex < nv, "a singular vertex is out of range");
    pairs.emplace_back(x.vertex, x.k);
  }
  const auto back = cli::parse_singularity_spec(spec_of(pairs), nv);
  require(back.size() == s.size(), "the singularities changed when printed and read back");
  for (std::size_t i = 0; i < s.size(); ++i)
    require(back[i].vertex == s[i].vertex && back[i].k == s[i].k, "a singularity changed when printed and read back");
}

void check_holonomy(const std::string& spec, int ng) {
  std::vector<std::pair<int, int>> h;
  try {
    h = cli::parse_holonomy_spec(spec, ng);
  } catch (const Error& e) {
    fuzz::require_one_line(e, "--holonomy");
    return;
  }
  for (auto [g, k] : h) require(g >= 0 && g < ng, "a generator is out of range");
  require(cli::parse_holonomy_spec(spec_of(h), ng) == h, "the holonomies changed when printed and read back");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const int nv = data[0] | data[1] << 8, ng = data[2];
  const std::string spec(fuzz::text_of(data + 3, size - 3));
  if (spec.find_first_of(std::string("\n\r\0", 3)) != std::string::npos) return 0;
  check_singularities(spec, nv);
  check_holonomy(spec, ng);
  return 0;
}
