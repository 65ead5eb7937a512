// `bcs`: the command-line face of the core, for researchers who want a cover mesh for a
// figure and for scripts. Every subcommand is in its own file (command_*.cpp).
#include <cstdio>
#include <exception>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/mesh_input.h"

namespace bcs::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"info", "validation report of a mesh (topology, defects), optional repairs", run_info},
      {"primitive", "write a built-in surface (icosphere, torus, genus2..genus8)", run_primitive},
      {"field", "make or analyse an N-RoSy field (smoothest, prescribed singularities, or a .rosy file)", run_field},
      {"cover", "build and verify the branched cover of a mesh for an N-RoSy field, write it with its map", run_cover},
      {"verify", "check a base mesh, field, cover mesh and cover map against each other", run_verify},
  };
  return table;
}

namespace {
// glibc hands large freed blocks back to the kernel (each is its own mapping, and the heap is
// trimmed), and touching them again costs a page fault per 4 KiB: on a virtual machine that
// costs more than building a 1M-triangle cover. A bcs run is short and builds one thing, so
// it keeps what it frees for the next step (bench/README.md has the figures).
void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);        // large blocks from the heap too, so that freeing keeps them
  mallopt(M_TRIM_THRESHOLD, -1); // never give the heap's top back
#endif
}

void print_help() {
  std::printf(
      "bcs - branched covering spaces of surfaces\n\n"
      "usage: bcs COMMAND [options]   (bcs COMMAND --help for its options)\n\ncommands:\n");
  for (const auto& c : commands()) std::printf("  %-10s %s\n", c.name, c.summary);
  std::printf("\nEvery command that reads a mesh takes the same %s", mesh_input_help());
}
}  // namespace

}  // namespace bcs::cli

int main(int argc, char** argv) {
  using namespace bcs::cli;
  keep_freed_memory();
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    print_help();
    return argc < 2 ? 1 : 0;
  }
  const std::string name = argv[1];
  std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& c : commands()) {
    if (name != c.name) continue;
    try {
      return c.run(args);
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "bcs: out of memory: the input is too large for this machine\n");
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bcs: %s\n", e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "bcs: unknown command '%s' (run bcs --help)\n", name.c_str());
  return 1;
}
