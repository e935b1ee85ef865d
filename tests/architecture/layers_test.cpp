// The architecture as a test (docs/architecture.md): every quoted include of
// engine/ and sweep/ is checked against the layer table below. A file may
// include its own layer and the layers below it, never one above: the engine
// knows nothing of the sweep, and no library knows the application (sweep/cli).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tests/architecture/source_includes.h"
#include "tests/support/test_paths.h"

namespace sssp::testing {
namespace {

// Bottom-up. math and model include nothing of the tree; version (what built
// this sssp) sits above the input layers, which are a library of their own
// (sssp_engine_input) without it. The sweep's layers follow the flow of a
// study: identity, definition, store, runner, the MPI runner, then what reads
// a finished study (the optimizer, which runs and reads a study, between the
// analysis it uses and the report that shows it); the applications are on top
// of everything: the CLI and, beside it, the Python module, neither of which
// may include the other.
constexpr std::array<std::string_view, 20> kLayers = {
    "engine/math",    "engine/model",      "engine/input",     "engine/earth",  "engine/atmosphere",
    "engine/weights", "engine/trajectory", "engine/synthesis", "engine/report", "engine/version",
    "sweep/identity", "sweep/study",       "sweep/store",      "sweep/runner",  "sweep/distributed",
    "sweep/analysis", "sweep/optimize",    "sweep/report",     "sweep/cli",     "sweep/python"};
// The first of the applications: the layers from here up stand side by side.
constexpr size_t kFirstApplication = kLayers.size() - 2;
static_assert(kLayers[kFirstApplication] == "sweep/cli");

// The index in kLayers of the layer that holds `path` (a file relative to the
// source tree); none for a path in no layer.
std::optional<size_t> LayerOf(std::string_view path) {
  for (size_t i = 0; i < kLayers.size(); ++i) {
    if (path.size() > kLayers[i].size() && path.starts_with(kLayers[i]) &&
        path[kLayers[i].size()] == '/')
      return i;
  }
  return std::nullopt;
}

// One line per include that breaks the table: the file and line, what it
// includes, and the two layers.
std::vector<std::string> LayerViolations(const std::vector<SourceInclude>& includes) {
  std::vector<std::string> violations;
  for (const SourceInclude& include : includes) {
    const std::string where = include.file + ":" + std::to_string(include.line) + ": includes \"" +
                              include.included + "\": ";
    const std::optional<size_t> from = LayerOf(include.file);
    const std::optional<size_t> to = LayerOf(include.included);
    if (!from) {
      violations.push_back(where + include.file + " is in no layer of the table");
    } else if (!to) {
      violations.push_back(where +
                           "which is in no layer of the table (name it from the "
                           "source tree, e.g. \"engine/model/case_input.h\")");
    } else if (*from >= kFirstApplication && *to >= kFirstApplication && *to != *from) {
      violations.push_back(where + "layer " + std::string(kLayers[*from]) +
                           " may not include layer " + std::string(kLayers[*to]) +
                           ", which is beside it");
    } else if (*to > *from) {
      violations.push_back(where + "layer " + std::string(kLayers[*from]) +
                           " may not include layer " + std::string(kLayers[*to]) +
                           ", which is above it");
    }
  }
  return violations;
}

std::vector<SourceInclude> TreeIncludes() {
  std::vector<SourceInclude> includes;
  for (const char* folder : {"engine", "sweep"}) {
    for (const std::string& file : SourceFiles(SourceDir(), folder)) {
      const std::vector<SourceInclude> found = QuotedIncludes(file, ReadSource(SourceDir(), file));
      includes.insert(includes.end(), found.begin(), found.end());
    }
  }
  return includes;
}

std::string Lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + '\n';
  return text;
}

TEST(Layers, NoFileOfTheTreeIncludesALayerAboveItsOwn) {
  const std::vector<SourceInclude> includes = TreeIncludes();
  // The scan read the tree, not an empty folder: a test that finds nothing to
  // check would pass for ever.
  ASSERT_GT(includes.size(), 300u);
  const std::vector<std::string> violations = LayerViolations(includes);
  EXPECT_TRUE(violations.empty()) << Lines(violations);
}

TEST(Layers, EveryFolderWithSourcesIsALayer) {
  std::vector<std::string> homeless;
  for (const char* folder : {"engine", "sweep"}) {
    for (const std::string& file : SourceFiles(SourceDir(), folder)) {
      if (!LayerOf(file)) homeless.push_back(file + " is in no layer of the table");
    }
  }
  EXPECT_TRUE(homeless.empty()) << Lines(homeless);
}

TEST(Layers, EveryLayerOfTheTableIsAFolderOfTheTree) {
  for (std::string_view layer : kLayers) {
    EXPECT_TRUE(std::filesystem::is_directory(SourceDir() / layer)) << layer;
  }
}

TEST(Layers, AnUpwardIncludeIsReportedWithItsFileLineAndLayers) {
  const std::vector<SourceInclude> includes =
      QuotedIncludes("sweep/distributed/mpi_study.cpp",
                     "#include <mpi.h>\n\n#include \"sweep/runner/study_runner.h\"\n"
                     "  #  include \"sweep/cli/exit_codes.h\"\n");
  ASSERT_EQ(includes.size(), 2u);
  EXPECT_EQ(Lines(LayerViolations(includes)),
            "sweep/distributed/mpi_study.cpp:4: includes \"sweep/cli/exit_codes.h\": layer "
            "sweep/distributed may not include layer sweep/cli, which is above it\n");
}

TEST(Layers, TheTwoApplicationsMayNotIncludeEachOther) {
  const std::vector<SourceInclude> includes = QuotedIncludes(
      "sweep/python/module.cpp",
      "#include \"sweep/cli/exit_codes.h\"\n#include \"sweep/runner/study_runner.h\"\n");
  const std::vector<SourceInclude> back =
      QuotedIncludes("sweep/cli/main.cpp", "#include \"sweep/python/bindings.h\"\n");
  EXPECT_EQ(Lines(LayerViolations(includes)),
            "sweep/python/module.cpp:1: includes \"sweep/cli/exit_codes.h\": layer sweep/python "
            "may not include layer sweep/cli, which is beside it\n");
  EXPECT_EQ(Lines(LayerViolations(back)),
            "sweep/cli/main.cpp:1: includes \"sweep/python/bindings.h\": layer sweep/cli may not "
            "include layer sweep/python, which is beside it\n");
}

TEST(Layers, TheEngineMayNotIncludeTheSweep) {
  const std::vector<std::string> violations = LayerViolations(QuotedIncludes(
      "engine/version/build_info.h", "#include \"sweep/identity/case_identity.h\"\n"));
  ASSERT_EQ(violations.size(), 1u);
  EXPECT_NE(violations[0].find("layer engine/version may not include layer sweep/identity"),
            std::string::npos)
      << violations[0];
}

TEST(Layers, AnIncludeOutsideTheTableIsReported) {
  const std::vector<std::string> violations =
      LayerViolations(QuotedIncludes("engine/model/case_input.cpp", "#include \"case_input.h\"\n"));
  ASSERT_EQ(violations.size(), 1u);
  EXPECT_NE(violations[0].find("engine/model/case_input.cpp:1: includes \"case_input.h\": which is "
                               "in no layer"),
            std::string::npos)
      << violations[0];
}

}  // namespace
}  // namespace sssp::testing
