#pragma once
/// Inputs kept from fuzzing (tests/fuzz/): each reader's unit tests replay the inputs that once
/// crashed or hung its fuzz target, so a fix cannot silently regress.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace sar::test {

/// The files of tests/fuzz/<dir> (e.g. "regressions/world"), sorted, as (file name, bytes);
/// none when the directory does not exist.
inline std::vector<std::pair<std::string, std::string>> fuzz_inputs(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> out;
  const fs::path root = fs::path(SAR_SOURCE_DIR) / "tests" / "fuzz" / dir;
  if (!fs::is_directory(root)) return out;
  for (const auto& entry : fs::directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().filename().string().starts_with('.')) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    out.emplace_back(
        entry.path().filename().string(),
        std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace sar::test
