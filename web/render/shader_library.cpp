#include "web/render/shader_library.h"

#include <set>
#include <sstream>

#include "core/common/error.h"

namespace bcs::web {

namespace {
const char* find_shader(std::string_view name) {
  for (const auto& s : embedded_shaders())
    if (name == s.name) return s.text;
  return nullptr;
}

void expand(std::string_view name, std::set<std::string>& seen, std::string& out) {
  const char* text = find_shader(name);
  if (!text) throw InternalError("shader '" + std::string(name) + "' is not in shaders/ (rebuild the app)");
  seen.insert(std::string(name));
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto q1 = line.find('"');
    if (line.rfind("#include", 0) == 0 && q1 != std::string::npos) {
      const auto q2 = line.find('"', q1 + 1);
      const std::string inc = line.substr(q1 + 1, q2 - q1 - 1);
      if (!seen.count(inc)) expand(inc, seen, out);
      continue;
    }
    out += line;
    out += '\n';
  }
}
}  // namespace

std::string shader_source(std::string_view name, const std::vector<std::string>& defines) {
  std::set<std::string> seen;
  std::string text;
  expand(name, seen, text);
  if (defines.empty()) return text;
  const auto eol = text.find('\n');  // #version must stay the first line
  std::string head = text.substr(0, eol + 1);
  for (const auto& d : defines) head += d + "\n";
  return head + text.substr(eol + 1);
}

}  // namespace bcs::web
