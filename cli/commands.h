#pragma once
// One function per `bcs` subcommand; each returns the process exit status. They throw
// bcs::Error for bad input; main() prints `bcs: <message>` on stderr and exits 1.
#include <string>
#include <vector>

namespace bcs::cli {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>& args);
};

// The table of subcommands (defined in main.cpp). Each command prints its own --help.
const std::vector<Command>& commands();

int run_info(const std::vector<std::string>& args);       // command_info.cpp
int run_primitive(const std::vector<std::string>& args);  // command_primitive.cpp
int run_field(const std::vector<std::string>& args);      // command_field.cpp
int run_cover(const std::vector<std::string>& args);      // command_cover.cpp
int run_verify(const std::vector<std::string>& args);     // command_verify.cpp


}  // namespace bcs::cli
