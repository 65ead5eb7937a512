#pragma once
// A small, strict argument parser shared by every `bcs` subcommand: `--name value`,
// `--flag`, and positional arguments. Unknown options are errors (a typo must not be
// silently ignored). Throws bcs::Error with a one-line message.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace bcs::cli {

class Args {
 public:
  // `with_value`: options that take a value; `flags`: options that do not.
  Args(const std::vector<std::string>& argv, const std::set<std::string>& with_value,
       const std::set<std::string>& flags);

  bool has(const std::string& name) const { return values_.count(name) || flags_.count(name); }
  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  int int_value(const std::string& name, int fallback) const;  // throws on a non-integer
  double double_value(const std::string& name, double fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::vector<std::string> positional_;
};

// Parses a whole decimal integer (optional sign) or throws Error naming `what`.
int parse_int(const std::string& text, const std::string& what);

}  // namespace bcs::cli
