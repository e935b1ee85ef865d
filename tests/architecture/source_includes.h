// The quoted includes of the tree's own sources, as the architecture tests
// read them: `#include "engine/..."` and `#include "sweep/..."` lines, each
// with its file and line. System and library includes (<...>) are not read.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sssp::testing {

struct SourceInclude {
  std::string file;      ///< the including file, relative to the source tree
  int line = 0;          ///< 1-based
  std::string included;  ///< what the quotes name
};

/// The quoted includes of `text`, the contents of `file`.
inline std::vector<SourceInclude> QuotedIncludes(const std::string& file, const std::string& text) {
  static const std::regex kInclude(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<SourceInclude> includes;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    std::smatch match;
    if (std::regex_search(line, match, kInclude)) includes.push_back({file, number, match[1]});
  }
  return includes;
}

/// The text of `source_dir`/`relative`; throws naming the path when it cannot be read.
inline std::string ReadSource(const std::filesystem::path& source_dir,
                              const std::string& relative) {
  std::ifstream in(source_dir / relative, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + (source_dir / relative).string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Every C++ source and header under `source_dir`/`folder`, relative to
/// `source_dir` and sorted, so that a failure reads the same on every run.
inline std::vector<std::string> SourceFiles(const std::filesystem::path& source_dir,
                                            const std::string& folder) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(source_dir / folder)) {
    const std::string extension = entry.path().extension().string();
    if (!entry.is_regular_file()) continue;
    if (extension != ".h" && extension != ".cpp" && extension != ".hpp" && extension != ".cc")
      continue;
    files.push_back(entry.path().lexically_relative(source_dir).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace sssp::testing
