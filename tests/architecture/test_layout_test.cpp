// The tests mirror the sources (docs/architecture.md, "Tests"): the tests of
// engine/<folder> live in tests/engine/<folder> and those of sweep/<folder> in
// tests/sweep/<folder>, so the tests of a part are found where the part is.
// A test folder that names no source folder, or a test file left loose in
// tests/engine or tests/sweep, fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"

namespace sssp::testing {
namespace {

std::string Lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

/// What is wrong with tests/`side` against `side`/: loose files, and folders
/// that name no source folder.
std::vector<std::string> MirrorFaults(const std::string& side) {
  std::vector<std::string> faults;
  for (const auto& entry : std::filesystem::directory_iterator(SourceDir() / "tests" / side)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file()) {
      faults.push_back("tests/" + side + "/" + name + " lies in no folder of tests/" + side);
    } else if (entry.is_directory() && !std::filesystem::is_directory(SourceDir() / side / name)) {
      faults.push_back("tests/" + side + "/" + name + " names no folder of " + side + "/");
    }
  }
  return faults;
}

TEST(TestLayout, TheSweepTestsMirrorSweep) {
  const std::vector<std::string> faults = MirrorFaults("sweep");
  EXPECT_TRUE(faults.empty()) << Lines(faults);
}

TEST(TestLayout, TheEngineTestsMirrorTheEngine) {
  const std::vector<std::string> faults = MirrorFaults("engine");
  EXPECT_TRUE(faults.empty()) << Lines(faults);
}

TEST(TestLayout, EverySweepFolderHasItsTests) {
  std::vector<std::string> untested;
  for (const auto& entry : std::filesystem::directory_iterator(SourceDir() / "sweep")) {
    if (!entry.is_directory()) continue;
    const std::string name = entry.path().filename().string();
    if (!std::filesystem::is_directory(SourceDir() / "tests" / "sweep" / name)) {
      untested.push_back("sweep/" + name + " has no tests/sweep/" + name);
    }
  }
  EXPECT_TRUE(untested.empty()) << Lines(untested);
}

}  // namespace
}  // namespace sssp::testing
