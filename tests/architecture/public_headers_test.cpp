// The public API (cmake/SsspInstall.cmake, docs/architecture.md §Public API):
// the installed headers stand on their own. Every header a public header
// includes is public itself, so that a program built against the installed
// package never meets an include it cannot find; the application's headers
// and the named internals are never public.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/architecture/source_includes.h"
#include "tests/support/test_paths.h"

namespace sssp::testing {
namespace {

// The declared list, as the build wrote it (one header a line).
std::vector<std::string> PublicHeaders() {
  std::ifstream lines(SSSP_PUBLIC_HEADER_LIST);
  if (!lines) throw std::runtime_error("cannot read " SSSP_PUBLIC_HEADER_LIST);
  std::vector<std::string> headers;
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) headers.push_back(line);
  }
  return headers;
}

// One line per include of a public header (or of `includer`) that names a
// header off the list.
std::vector<std::string> IncludesOfInternals(const std::vector<std::string>& public_headers,
                                             const std::vector<SourceInclude>& includes,
                                             const std::string& includer = "the public header") {
  const std::set<std::string> listed(public_headers.begin(), public_headers.end());
  std::vector<std::string> found;
  for (const SourceInclude& include : includes) {
    if (!listed.contains(include.included)) {
      found.push_back(include.file + ":" + std::to_string(include.line) + ": " + includer +
                      " includes \"" + include.included +
                      "\", which is not public (list it in cmake/SsspInstall.cmake, or keep it "
                      "out of the public header)");
    }
  }
  return found;
}

std::string Lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + '\n';
  return text;
}

TEST(PublicHeaders, EveryListedHeaderIsAHeaderOfTheTree) {
  const std::vector<std::string> headers = PublicHeaders();
  ASSERT_GT(headers.size(), 20u);
  for (const std::string& header : headers) {
    EXPECT_TRUE(header.ends_with(".h")) << header;
    EXPECT_TRUE(header.starts_with("engine/") || header.starts_with("sweep/")) << header;
    EXPECT_TRUE(std::filesystem::is_regular_file(SourceDir() / header)) << header;
  }
}

TEST(PublicHeaders, IncludeOnlyPublicHeaders) {
  const std::vector<std::string> headers = PublicHeaders();
  std::vector<std::string> found;
  for (const std::string& header : headers) {
    const std::vector<std::string> more =
        IncludesOfInternals(headers, QuotedIncludes(header, ReadSource(SourceDir(), header)));
    found.insert(found.end(), more.begin(), more.end());
  }
  EXPECT_TRUE(found.empty()) << Lines(found);
}

TEST(PublicHeaders, TheApplicationAndTheInternalsAreNotPublic) {
  const std::vector<std::string> headers = PublicHeaders();
  for (const std::string& header : headers) {
    EXPECT_FALSE(header.starts_with("sweep/cli/")) << header << ": the CLI is the application";
  }
  for (const char* internal :
       {"engine/model/compiled_parameters.h", "engine/model/parameter_table_reader.h",
        "engine/model/text_table.h", "engine/input/json_document.h",
        "engine/input/json_positions.h", "sweep/store/schema_migration.h",
        "sweep/runner/outcome_queue.h", "sweep/runner/progress_line.h",
        "sweep/analysis/printed_table.h", "sweep/distributed/outcome_wire.h"}) {
    EXPECT_EQ(std::count(headers.begin(), headers.end(), internal), 0) << internal;
  }
}

// The Python module (sweep/python, docs/python.md) is a program over the
// installed API as anyone else's would be: besides its own headers it
// includes public ones alone.
TEST(PublicHeaders, ThePythonModuleIncludesOnlyPublicHeaders) {
  const std::vector<std::string> headers = PublicHeaders();
  std::vector<SourceInclude> includes;
  for (const std::string& file : SourceFiles(SourceDir(), "sweep/python")) {
    for (const SourceInclude& include : QuotedIncludes(file, ReadSource(SourceDir(), file))) {
      if (!include.included.starts_with("sweep/python/")) includes.push_back(include);
    }
  }
  ASSERT_GT(includes.size(), 10u) << "the module's sources were not read";
  const std::vector<std::string> found =
      IncludesOfInternals(headers, includes, "the Python module");
  EXPECT_TRUE(found.empty()) << Lines(found);
}

TEST(PublicHeaders, AnIncludeOfAnInternalHeaderIsReportedWithItsLine) {
  const std::vector<std::string> found =
      IncludesOfInternals({"sweep/runner/study_runner.h", "sweep/store/results_store.h"},
                          QuotedIncludes("sweep/runner/study_runner.h",
                                         "#include \"sweep/store/results_store.h\"\n"
                                         "#include \"sweep/runner/outcome_queue.h\"\n"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_TRUE(
      found[0].starts_with("sweep/runner/study_runner.h:2: the public header includes "
                           "\"sweep/runner/outcome_queue.h\", which is not public"))
      << found[0];
}

}  // namespace
}  // namespace sssp::testing
