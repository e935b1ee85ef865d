// Paths the tests need: the source tree (studies, schemas), the reference
// decks in ../shared, the built CLI, and a fresh scratch directory.
#pragma once

#include <filesystem>
#include <string>

namespace sssp::testing {

std::filesystem::path SourceDir();
/// ../shared/reference/<name> beside the checkout; empty when not present.
std::filesystem::path ReferenceFile(const std::string& relative);
std::filesystem::path CliPath();
/// A new empty directory under the system temp dir, unique to this test.
std::filesystem::path ScratchDir();

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};
/// Runs a shell command and captures its output.
CommandResult RunCommand(const std::string& command);

}  // namespace sssp::testing
