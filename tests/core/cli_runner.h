#pragma once
// Runs the native `bcs` binary (BCS_CLI_PATH) as a user would and captures its output. Only
// for tests named *_cli_test.cpp (they are not built for wasm). Each test process writes to
// its own scratch folder, so ctest -j runs them safely side by side.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace bcs_test {

struct CliRun {
  int status;
  std::string out, err;
};

inline std::filesystem::path scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("bcs_cli_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline CliRun bcs(const std::string& args) {
  const auto out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
  const std::string cmd = std::string("'") + BCS_CLI_PATH + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

// A quoted path of a file in tests/data.
inline std::string data(const std::string& name) { return "'" + std::string(BCS_TEST_DATA_DIR) + "/" + name + "'"; }

}  // namespace bcs_test
