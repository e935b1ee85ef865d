// `sssp export`'s library half (sweep/analysis/export.h): one record per case
// in the study table's columns, NULL as an empty CSV field or JSON null, and
// an unknown study refused as a value, with nothing written. Also the printed
// table the analyses share (sweep/analysis/printed_table.h).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "sweep/analysis/export.h"
#include "sweep/analysis/printed_table.h"
#include "sweep/store/results_store.h"
#include "tests/support/test_paths.h"
#include "tests/support/synthetic_study.h"

namespace sssp::sweep {
namespace {

// Two cases of one variable x: c0 converged with m_lb = 10.25, c1 failed
// (no metric).
std::filesystem::path ExportDatabase() {
  const auto path = testing::ScratchDir() / "export.sqlite";
  WriteSyntheticStudy(path, "two_cases", "grid", {"x"},
                      {{"c0", "", "", {1.5}, "", {{"m_lb", 10.25}}},
                       {"c1", "", "", {2.5}, "gis_iteration_limit", {}}});
  return path;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(AnalysisExport, AnUnknownStudyIsRefusedAsAValueAndNothingIsWritten) {
  const auto store = ResultsStore::OpenReadOnly(ExportDatabase());
  for (const ExportFormat format : {ExportFormat::kCsv, ExportFormat::kJsonLines}) {
    std::ostringstream out;
    std::string error;
    const std::optional<std::int64_t> records =
        ExportStudy(*store, "no_such_study", format, out, &error);
    EXPECT_FALSE(records);
    EXPECT_NE(error.find("no_such_study"), std::string::npos) << error;
    EXPECT_EQ(out.str(), "");
  }
}

TEST(AnalysisExport, CsvHasEveryColumnAndAnEmptyFieldForNull) {
  const auto store = ResultsStore::OpenReadOnly(ExportDatabase());
  std::ostringstream out;
  std::string error;
  const std::optional<std::int64_t> records =
      ExportStudy(*store, "two_cases", ExportFormat::kCsv, out, &error);
  ASSERT_TRUE(records) << error;
  EXPECT_EQ(*records, 2);
  const std::vector<std::string> lines = Lines(out.str());
  ASSERT_EQ(lines.size(), 3u) << out.str();
  EXPECT_EQ(lines[0],
            "case_index,identity,role,role_variable,x,status,failure_code,failure_message,notes,"
            "iterations,rhs_evaluations,integration_steps,wall_s,m_lb");
  EXPECT_EQ(lines[1].substr(0, lines[1].find(",converged,")), "0,c0,,,1.5");
  EXPECT_EQ(lines[1].substr(lines[1].rfind(',')), ",10.25");
  EXPECT_EQ(lines[2].substr(0, lines[2].find(",failed,gis_iteration_limit,")), "1,c1,,,2.5");
  EXPECT_EQ(lines[2].back(), ',');  // the failed case has no m_lb
}

TEST(AnalysisExport, JsonLinesHasNullForNull) {
  const auto store = ResultsStore::OpenReadOnly(ExportDatabase());
  std::ostringstream out;
  std::string error;
  const std::optional<std::int64_t> records =
      ExportStudy(*store, "two_cases", ExportFormat::kJsonLines, out, &error);
  ASSERT_TRUE(records) << error;
  EXPECT_EQ(*records, 2);
  const std::vector<std::string> lines = Lines(out.str());
  ASSERT_EQ(lines.size(), 2u) << out.str();
  const nlohmann::json converged = nlohmann::json::parse(lines[0]);
  const nlohmann::json failed = nlohmann::json::parse(lines[1]);
  EXPECT_EQ(converged["case_index"], 0);
  EXPECT_EQ(converged["identity"], "c0");
  EXPECT_TRUE(converged["role"].is_null());
  EXPECT_EQ(converged["x"], 1.5);
  EXPECT_EQ(converged["status"], "converged");
  EXPECT_TRUE(converged["failure_code"].is_null());
  EXPECT_EQ(converged["m_lb"], 10.25);
  EXPECT_EQ(failed["status"], "failed");
  EXPECT_EQ(failed["failure_code"], "gis_iteration_limit");
  EXPECT_TRUE(failed["m_lb"].is_null());
}

TEST(PrintedTable, ColumnsAreAsWideAsTheirWidestCellTwoSpacesApart) {
  PrintedTable table({"metric", "value"});
  table.Add({"glow_lb", "1"});
  table.Add({"q", "22.5"});
  EXPECT_EQ(table.rows(), 2u);
  EXPECT_EQ(table.Format(),
            "metric   value\n"
            "-------  -----\n"
            "glow_lb  1\n"
            "q        22.5\n");
}

TEST(PrintedTable, JsonMeasureIsTheValueOrNull) {
  EXPECT_EQ(JsonMeasure(std::optional<double>(2.5)), 2.5);
  EXPECT_TRUE(JsonMeasure(std::optional<double>()).is_null());
  EXPECT_EQ(JsonMeasure(std::optional<std::string>("base")), "base");
  EXPECT_TRUE(JsonMeasure(std::optional<std::int64_t>()).is_null());
}

TEST(PrintedTable, FiniteMeasureDropsNanAndInfinities) {
  EXPECT_EQ(FiniteMeasure(-3.25), -3.25);
  EXPECT_FALSE(FiniteMeasure(std::nan("")));
  EXPECT_FALSE(FiniteMeasure(INFINITY));
  EXPECT_FALSE(FiniteMeasure(-INFINITY));
}

}  // namespace
}  // namespace sssp::sweep
