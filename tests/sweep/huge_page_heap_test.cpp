// The CLI's heap on a transparent huge page (sweep/cli/huge_page_heap.h).
// Each test runs in a process of its own (gtest_discover_tests), so each
// finds a heap that nothing placed before it.
#include "sweep/cli/huge_page_heap.h"

#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/test_paths.h"

namespace sssp::cli {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// What the kernel says it offers, read independently of the code under test.
bool KernelOffersHugePages() {
  const std::string enabled = Slurp("/sys/kernel/mm/transparent_hugepage/enabled");
  return !enabled.empty() && enabled.find("[never]") == std::string::npos &&
         !Slurp("/sys/kernel/mm/transparent_hugepage/hpage_pmd_size").empty();
}

// The VmFlags line of the mapping of /proc/self/smaps that holds `address`.
std::string VmFlagsOfMappingAt(std::uintptr_t address) {
  std::istringstream smaps(Slurp("/proc/self/smaps"));
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    unsigned long begin = 0, end = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = begin <= address && address < end;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line;
    }
  }
  return "";
}

TEST(HugePageHeap, SwitchedOffLeavesTheHeapAlone) {
  ASSERT_EQ(setenv("SSSP_SMALL_PAGE_HEAP", "1", 1), 0);
  const void* end_before = sbrk(0);
  const HugePageHeap heap = PlaceHeapOnHugePages();
  EXPECT_EQ(heap.outcome, HugePageHeapOutcome::kSwitchedOff);
  EXPECT_EQ(heap.bytes, 0u);
  EXPECT_EQ(sbrk(0), end_before);
  unsetenv("SSSP_SMALL_PAGE_HEAP");
}

TEST(HugePageHeap, WhatComesFromTheTopAfterwardsLiesOnTheMarkedHugePages) {
  unsetenv("SSSP_SMALL_PAGE_HEAP");
  const HugePageHeap heap = PlaceHeapOnHugePages();
  // Before anything else allocates: a block larger than all the free memory
  // outside the top must come from the top, which now begins at the boundary.
  const struct mallinfo2 info = mallinfo2();
  void* block = std::malloc(info.fordblks - info.keepcost + 4096);
  const auto block_at = reinterpret_cast<std::uintptr_t>(block);
  std::free(block);
  if (kSanitizerAllocator) {
    EXPECT_EQ(heap.outcome, HugePageHeapOutcome::kNotGlibc);
    return;
  }
  if (!KernelOffersHugePages()) {
    EXPECT_EQ(heap.outcome, HugePageHeapOutcome::kNoHugePages);
    return;
  }
  ASSERT_EQ(heap.outcome, HugePageHeapOutcome::kPlaced);
  ASSERT_GE(heap.huge_page_bytes, 4096u);
  EXPECT_EQ(heap.begin % heap.huge_page_bytes, 0u);
  EXPECT_GE(heap.bytes, heap.huge_page_bytes);
  EXPECT_EQ(heap.bytes % heap.huge_page_bytes, 0u);
  // The kernel was asked: the mapping is marked "hg" (MADV_HUGEPAGE).
  EXPECT_NE(VmFlagsOfMappingAt(heap.begin).find(" hg"), std::string::npos)
      << VmFlagsOfMappingAt(heap.begin);
  EXPECT_EQ(block_at, heap.begin);
}

// Where the heap lies changes nothing that a run prints or writes.
TEST(HugePageHeap, ARunPrintsAndWritesTheSameOnEitherHeap) {
  const std::filesystem::path scratch = testing::ScratchDir();
  auto run = [&](const std::string& environment, const std::string& json) {
    return testing::RunCommand(
        environment + testing::CliPath().string() + " run " +
        (testing::SourceDir() / "studies/decks/baseline-25klb.deck").string() + " --json " +
        (scratch / json).string());
  };
  const testing::CommandResult huge = run("", "huge.json");
  const testing::CommandResult small = run("SSSP_SMALL_PAGE_HEAP=1 ", "small.json");
  ASSERT_EQ(huge.exit_code, 0) << huge.output;
  ASSERT_EQ(small.exit_code, 0) << small.output;
  EXPECT_EQ(huge.output, small.output);
  EXPECT_NE(huge.output.find("SPACE SHUTTLE SYNTHESIS SUMMARY"), std::string::npos) << huge.output;
  const std::string json = Slurp((scratch / "huge.json").string());
  EXPECT_EQ(json, Slurp((scratch / "small.json").string()));
  EXPECT_NE(json.find("\"vehicle_gross_lb\""), std::string::npos) << json.substr(0, 400);
}

}  // namespace
}  // namespace sssp::cli
