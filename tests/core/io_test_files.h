#pragma once
// File helpers for the mesh I/O tests: whole-file bytes and a fresh temp folder per test.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace bcs::test {

inline std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// /tmp/bcs_io_test_SEED_TESTNAME, created; the test removes it when done. A parametrised
// test's '/' become '_', so the folder is one level.
inline std::filesystem::path temp_dir() {
  const auto* unit = ::testing::UnitTest::GetInstance();
  std::string name = "bcs_io_test_" + std::to_string(unit->random_seed()) + "_" +
                     unit->current_test_info()->test_suite_name() + "_" + unit->current_test_info()->name();
  for (char& c : name)
    if (c == '/') c = '_';
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace bcs::test
