// Paths the tests need: the source tree (studies, schemas), the fixtures in
// tests/data, the built CLI, and a fresh scratch directory.
#pragma once

#include <filesystem>
#include <string>

namespace sssp::testing {

std::filesystem::path SourceDir();
/// tests/data/<relative> in the source tree (tests/data/README.md says what
/// each file is). Throws std::runtime_error naming the path when the file is
/// missing, so a test without its fixture fails; it never skips.
std::filesystem::path DataFile(const std::string& relative);
/// The trial deck, tests/data/original/trial-25klb/trial-25klb.deck.
std::filesystem::path TrialDeck();
/// The sssp under test: the build's, or $SSSP_TEST_CLI when set.
std::filesystem::path CliPath();
/// A new empty directory under the system temp dir, unique to this test. It
/// is removed when the test passes; a failed test's stays for inspection
/// (SSSP_KEEP_SCRATCH=1 keeps every one).
std::filesystem::path ScratchDir();

/// Whether a process of this build can run with its address space capped: not
/// under AddressSanitizer, whose shadow memory reserves terabytes of it.
bool AddressSpaceCanBeLimited();
/// "ulimit -v KIB; ", the start of a shell command line that caps its address
/// space at `mib` MiB; "" where it cannot be capped (a sanitizer build runs the
/// same commands for everything else they check; the normal build holds the bound).
std::string AddressSpaceLimit(int mib);

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};
/// Runs a shell command and captures its output.
CommandResult RunCommand(const std::string& command);
/// Runs `sssp ARGS` (CliPath()) in a shell and captures its output.
CommandResult Sssp(const std::string& args);
/// The bytes of a file ("" when it cannot be read).
std::string FileText(const std::filesystem::path& path);

}  // namespace sssp::testing
