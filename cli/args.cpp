#include "cli/args.h"

#include <cerrno>
#include <cstdlib>
#include <limits>

#include "core/common/error.h"

namespace bcs::cli {

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& with_value,
           const std::set<std::string>& flags) {
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string name = a.substr(2), val;
      const auto eq = name.find('=');
      const bool inline_value = eq != std::string::npos;
      if (inline_value) {
        val = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (with_value.count(name)) {
        if (!inline_value) {
          if (i + 1 >= argv.size()) throw Error("option --" + name + " needs a value");
          val = argv[++i];
        }
        values_[name] = val;
      } else if (flags.count(name)) {
        if (inline_value) throw Error("option --" + name + " takes no value");
        flags_.insert(name);
      } else {
        throw Error("unknown option --" + name + " (see --help)");
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::value_or(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

int parse_int(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max())
    throw Error(what + " must be a whole number, got '" + text + "'");
  return static_cast<int>(v);
}

int Args::int_value(const std::string& name, int fallback) const {
  auto v = value(name);
  return v ? parse_int(*v, "--" + name) : fallback;
}

double Args::double_value(const std::string& name, double fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  const double d = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0') throw Error("--" + name + " must be a number, got '" + *v + "'");
  return d;
}

}  // namespace bcs::cli
