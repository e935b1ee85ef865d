#include "tests/support/test_paths.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <mutex>
#include <random>
#include <stdexcept>
#include <vector>

namespace sssp::testing {
namespace {

// The scratch directories of the running test, removed when it passes (a
// failed test's stay for inspection, and SSSP_KEEP_SCRATCH=1 keeps every
// one), so that a suite run again and again does not fill the temp dir.
class ScratchCleaner : public ::testing::EmptyTestEventListener {
 public:
  /// A directory made outside any test (a suite's SetUpTestSuite) serves
  /// every test of the suite: it is removed when the program ends.
  void Add(const std::filesystem::path& dir, bool for_one_test) {
    std::lock_guard<std::mutex> lock(mutex_);
    (for_one_test ? dirs_ : program_dirs_).push_back(dir);
  }
  void OnTestEnd(const ::testing::TestInfo& info) override {
    if (!info.result()->Failed()) RemoveAll(dirs_);
    std::lock_guard<std::mutex> lock(mutex_);
    dirs_.clear();
  }
  void OnTestProgramEnd(const ::testing::UnitTest& unit) override {
    if (unit.Passed()) {
      RemoveAll(dirs_);
      RemoveAll(program_dirs_);
    }
  }

 private:
  void RemoveAll(const std::vector<std::filesystem::path>& dirs) {
    const char* keep = std::getenv("SSSP_KEEP_SCRATCH");
    if (keep && *keep && std::string(keep) != "0") return;
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& dir : dirs) {
      std::error_code ignored;  // a directory a test left unreadable stays
      std::filesystem::remove_all(dir, ignored);
    }
  }
  std::mutex mutex_;
  std::vector<std::filesystem::path> dirs_;
  std::vector<std::filesystem::path> program_dirs_;
};

// Registered once, the first time a test asks for a scratch directory; the
// listener list owns it.
ScratchCleaner& Cleaner() {
  static ScratchCleaner* cleaner = [] {
    auto* made = new ScratchCleaner;
    ::testing::UnitTest::GetInstance()->listeners().Append(made);
    return made;
  }();
  return *cleaner;
}

}  // namespace

std::filesystem::path SourceDir() { return SSSP_SOURCE_DIR; }

std::filesystem::path DataFile(const std::string& relative) {
  const std::filesystem::path path = SourceDir() / "tests" / "data" / relative;
  if (!std::filesystem::exists(path))
    throw std::runtime_error("missing test fixture " + path.string());
  return path;
}

std::filesystem::path TrialDeck() { return DataFile("original/trial-25klb/trial-25klb.deck"); }

std::filesystem::path CliPath() {
  // SSSP_TEST_CLI runs the CLI tests against another build of sssp (an older
  // one, to see a test fail before its fix).
  if (const char* other = std::getenv("SSSP_TEST_CLI"); other != nullptr && *other != '\0')
    return other;
  return SSSP_CLI_PATH;
}

std::filesystem::path ScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  std::random_device seed;
  auto dir =
      std::filesystem::temp_directory_path() / ("sssp-" + name + "-" + std::to_string(seed()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  Cleaner().Add(dir, info != nullptr);
  return dir;
}

bool AddressSpaceCanBeLimited() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
  return false;
#else
  return true;
#endif
#else
  return true;
#endif
}

std::string AddressSpaceLimit(int mib) {
  if (!AddressSpaceCanBeLimited()) return "";
  return "ulimit -v " + std::to_string(static_cast<long long>(mib) * 1024) + "; ";
}

CommandResult RunCommand(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

CommandResult Sssp(const std::string& args) { return RunCommand(CliPath().string() + " " + args); }

std::string FileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace sssp::testing
