// OutputFile (sweep/cli/output_file.h) on its own: a target is replaced only
// by a whole file, keeps its permissions and its links, and an output that
// is an input is refused by identity.
#include "sweep/cli/output_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "tests/support/test_paths.h"

namespace sssp::cli {
namespace {

using testing::ScratchDir;

std::string Contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> Names(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OutputFile, WhatIsNotCommittedNeverReachesTheTarget) {
  const auto dir = ScratchDir();
  const auto target = dir / "out.csv";
  std::ofstream(target) << "yesterday\n";
  {
    OutputFile out(target.string());
    std::string error;
    ASSERT_TRUE(out.Open({}, &error)) << error;
    out.stream() << "half of today";
    EXPECT_EQ(Contents(target), "yesterday\n");  // written beside it, not into it
  }                                              // a failure on the way: never committed
  EXPECT_EQ(Contents(target), "yesterday\n");
  EXPECT_EQ(Names(dir), std::vector<std::string>{"out.csv"});
}

TEST(OutputFile, ACommitReplacesTheTargetAndKeepsItsPermissions) {
  const auto dir = ScratchDir();
  const auto target = dir / "out.csv";
  std::ofstream(target) << "yesterday\n";
  ASSERT_EQ(chmod(target.c_str(), 0640), 0);
  OutputFile out(target.string());
  std::string error;
  ASSERT_TRUE(out.Open({}, &error)) << error;
  out.stream() << "today\n";
  ASSERT_TRUE(out.Commit(&error)) << error;
  EXPECT_EQ(Contents(target), "today\n");
  struct stat info {};
  ASSERT_EQ(stat(target.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0640u);
  EXPECT_EQ(Names(dir), std::vector<std::string>{"out.csv"});
}

TEST(OutputFile, ASymbolicLinkStaysALinkToTheNewFile) {
  const auto dir = ScratchDir();
  std::ofstream(dir / "real.txt") << "old\n";
  std::filesystem::create_symlink("real.txt", dir / "link.txt");
  std::string error;
  ASSERT_TRUE(WriteWholeFile((dir / "link.txt").string(), "new\n", {}, &error)) << error;
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.txt"));
  EXPECT_EQ(Contents(dir / "real.txt"), "new\n");
}

TEST(OutputFile, ADeviceIsWrittenInPlaceAndItsFailureReported) {
  std::string error;
  EXPECT_TRUE(WriteWholeFile("/dev/null", "nothing\n", {}, &error)) << error;
  EXPECT_FALSE(WriteWholeFile("/dev/full", std::string(1 << 16, 'x'), {}, &error));
  EXPECT_NE(error.find("/dev/full: error: writing failed"), std::string::npos) << error;
}

TEST(OutputFile, AnInputIsRefusedWhateverPathNamesIt) {
  const auto dir = ScratchDir();
  const auto input = dir / "in.deck";
  std::ofstream(input) << "deck\n";
  std::filesystem::create_hard_link(input, dir / "hard.deck");
  for (const std::filesystem::path& output :
       {input, dir / "." / "in.deck", std::filesystem::path(dir / "hard.deck")}) {
    std::string error;
    EXPECT_FALSE(WriteWholeFile(output.string(), "x", {dir / "other", input}, &error)) << output;
    EXPECT_NE(error.find("the output is the input"), std::string::npos) << error;
  }
  EXPECT_EQ(Contents(input), "deck\n");
  std::string error;
  EXPECT_FALSE(WriteWholeFile(dir.string(), "x", {}, &error));
  EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
}

}  // namespace
}  // namespace sssp::cli
