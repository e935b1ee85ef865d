// The decision commands end to end on real studies, each held against the
// same question asked of the database in SQL: `sssp sensitivity` on a
// latin_hypercube study (every converged case counts, as the report's
// reading does), `sssp trade --at` slices of a four-variable grid, `sssp
// best` against ORDER BY ... LIMIT over the feasible converged rows, and
// `sssp pareto` against a brute-force non-dominated filter of the rows.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "sweep/analysis/grid_effects.h"
#include "sweep/analysis/results_reader.h"
#include "sweep/analysis/sampled_sensitivity.h"
#include "sweep/store/results_store.h"
#include "sweep/store/study_reader.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

using json = nlohmann::json;
using testing::CliPath;
using testing::RunCommand;
using testing::SourceDir;

// A cell of an SQL result: nullopt for NULL, else the REAL (or INTEGER) value.
using SqlRow = std::vector<std::optional<double>>;

std::vector<SqlRow> Query(const std::filesystem::path& db, const std::string& sql) {
  sqlite3* handle = nullptr;
  std::vector<SqlRow> rows;
  if (sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    ADD_FAILURE() << "cannot open " << db;
    sqlite3_close(handle);
    return rows;
  }
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(handle, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
    ADD_FAILURE() << sql << ": " << sqlite3_errmsg(handle);
  } else {
    while (sqlite3_step(statement) == SQLITE_ROW) {
      SqlRow row;
      for (int k = 0; k < sqlite3_column_count(statement); ++k) {
        if (sqlite3_column_type(statement, k) == SQLITE_NULL)
          row.emplace_back(std::nullopt);
        else
          row.emplace_back(sqlite3_column_double(statement, k));
      }
      rows.push_back(std::move(row));
    }
  }
  sqlite3_finalize(statement);
  sqlite3_close(handle);
  return rows;
}

double Scalar(const std::filesystem::path& db, const std::string& sql) {
  const std::vector<SqlRow> rows = Query(db, sql);
  return rows.empty() || rows[0].empty() || !rows[0][0] ? NAN : *rows[0][0];
}

// Runs sssp; stdout alone (the JSON) unless `with_stderr`.
testing::CommandResult Sssp(const std::string& args, bool with_stderr = false) {
  const std::string command = CliPath().string() + " " + args;
  return RunCommand(with_stderr ? command : "( " + command + " 2>/dev/null )");
}

std::optional<double> JsonNumber(const json& value) {
  if (value.is_number()) return value.get<double>();
  return std::nullopt;
}

// The four variables of the mission's study on its deck, as a small grid:
// 3 payloads x 5 liftoff T/W x 2 Isp x 3 staging q = 90 cases. The T/W range
// 1.1..1.5 in 5 steps stores 1.2000000000000002, not 1.2; the base deck's
// payload (40,000 lb) and booster T/W (1.3) are levels, its Isp (459 s) and
// staging q are not.
std::filesystem::path WriteGridStudy(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / "grid4.json";
  std::ofstream(path) << R"json({
  "name": "grid4",
  "base": ")json" << (SourceDir() / "studies" / "decks" / "convair-1970-40klb.deck").string()
                      << R"json(",
  "mode": "synthesis",
  "variables": [
    {"name": "payload_lb", "parameter": "orbiter.C(103)", "values": [30000, 40000, 50000]},
    {"name": "liftoff_tw", "parameter": "booster.CTHRST", "range": {"from": 1.1, "to": 1.5, "count": 5}},
    {"alias": "orbiter_isp_vac_s", "values": [440, 460]},
    {"alias": "staging_q_psf", "values": [10, 20, 30]}
  ],
  "design": {"type": "grid"}
})json";
  return path;
}

// The two studies every test reads, run once for the suite (in a scratch
// directory of the suite's own, kept until the program ends): the grid and
// the shipped Latin hypercube. Both have failed cases, so `study run` exits 3
// (kExitNotConverged); each test checks the runs before it reads.
struct Studies {
  std::filesystem::path dir = testing::ScratchDir();
  std::filesystem::path grid = dir / "grid4.sqlite", lhs = dir / "lhs.sqlite";
  testing::CommandResult grid_run =
      Sssp("study run " + WriteGridStudy(dir).string() + " --db " + grid.string() + " --threads 2",
           true);
  testing::CommandResult lhs_run =
      Sssp("study run " + (SourceDir() / "studies" / "baseline-lhs.json").string() + " --db " +
               lhs.string() + " --threads 2",
           true);
};

class DecisionCommands : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { studies_ = new Studies; }
  static void TearDownTestSuite() {
    delete studies_;
    studies_ = nullptr;
  }
  void SetUp() override {
    ASSERT_EQ(studies_->grid_run.exit_code, 3) << studies_->grid_run.output;
    ASSERT_EQ(studies_->lhs_run.exit_code, 3) << studies_->lhs_run.output;
  }
  static std::filesystem::path Grid() { return studies_->grid; }
  static std::filesystem::path Lhs() { return studies_->lhs; }
  static const Studies* studies_;
};
const Studies* DecisionCommands::studies_ = nullptr;

TEST_F(DecisionCommands, TheReaderStreamsTheStoredRowsWithTheGridsLevels) {
  const auto store = ResultsStore::OpenReadOnly(Grid());
  std::string error;
  std::optional<StudyReader> reader = StudyReader::Open(*store, "grid4", {}, &error);
  ASSERT_TRUE(reader) << error;
  const StudyHeader& header = reader->header();
  EXPECT_EQ(header.design_type, "grid");
  EXPECT_EQ(header.variables, (std::vector<std::string>{"payload_lb", "liftoff_tw",
                                                        "orbiter_isp_vac_s", "staging_q_psf"}));
  for (const std::string& v : header.variables) {
    std::vector<double> stored;
    for (const SqlRow& r : Query(Grid(), "SELECT DISTINCT " + v + " FROM study_grid4 ORDER BY 1"))
      stored.push_back(*r[0]);
    EXPECT_EQ(header.levels.at(v), stored) << v;
  }
  EXPECT_EQ(header.base_values.at("payload_lb"), 40000.0);
  EXPECT_EQ(header.base_values.at("liftoff_tw"), 1.3);
  // Every row, in case_index order, with its stored values bit for bit.
  const std::vector<SqlRow> rows =
      Query(Grid(),
            "SELECT case_index, payload_lb, liftoff_tw, orbiter_isp_vac_s, staging_q_psf,"
            " glow_lb, status = 'failed' FROM study_grid4 ORDER BY case_index");
  StoredCase c;
  size_t k = 0;
  const size_t glow = static_cast<size_t>(
      std::find(header.read_metrics.begin(), header.read_metrics.end(), "glow_lb") -
      header.read_metrics.begin());
  ASSERT_LT(glow, header.read_metrics.size());
  while (reader->Next(c)) {
    ASSERT_LT(k, rows.size());
    EXPECT_EQ(static_cast<double>(c.case_index), *rows[k][0]);
    for (size_t v = 0; v < 4; ++v) EXPECT_EQ(c.variable_values[v], rows[k][1 + v]);
    EXPECT_EQ(c.failed(), *rows[k][6] != 0.0);
    if (c.converged()) {
      EXPECT_EQ(c.metric_values[glow], rows[k][5]);
      EXPECT_EQ(c.metrics.at("glow_lb"), rows[k][5]);
    }
    ++k;
  }
  EXPECT_EQ(k, rows.size());
  // A selection of columns and statuses.
  StudySelection failed_only;
  failed_only.variables = {"staging_q_psf"};
  failed_only.metrics = {"glow_lb"};
  failed_only.statuses = {CaseStatus::kFailed};
  reader = StudyReader::Open(*store, "grid4", failed_only, &error);
  ASSERT_TRUE(reader) << error;
  EXPECT_EQ(reader->header().read_variables, std::vector<std::string>{"staging_q_psf"});
  k = 0;
  while (reader->Next(c)) {
    EXPECT_TRUE(c.failed());
    EXPECT_FALSE(c.failure_code.empty());
    EXPECT_EQ(c.variable_values.size(), 1u);
    ++k;
  }
  EXPECT_EQ(static_cast<double>(k),
            Scalar(Grid(), "SELECT COUNT(*) FROM study_grid4 WHERE status = 'failed'"));
  StudySelection roles;
  roles.roles = {CaseRole::kBase};
  reader = StudyReader::Open(*store, "grid4", roles, &error);
  ASSERT_TRUE(reader) << error;
  EXPECT_FALSE(reader->Next(c));  // a grid's cases carry no role
  StudySelection unknown;
  unknown.metrics = {"no_such_lb"};
  EXPECT_FALSE(StudyReader::Open(*store, "grid4", unknown, &error));
  EXPECT_NE(error.find("has no metric 'no_such_lb'"), std::string::npos) << error;
}

TEST_F(DecisionCommands, MainEffectsEqualGroupByInSql) {
  const auto store = ResultsStore::OpenReadOnly(Grid());
  std::string error;
  StudySelection selection;
  selection.metrics = {"glow_lb", "max_q_psf"};
  std::optional<StudyReader> reader = StudyReader::Open(*store, "grid4", selection, &error);
  ASSERT_TRUE(reader) << error;
  const std::optional<GridEffects> effects = ComputeGridEffects(*reader, {}, &error);
  ASSERT_TRUE(effects) << error;
  EXPECT_EQ(effects->off_level, 0);
  EXPECT_EQ(effects->main_effects.size(), 8u);
  EXPECT_EQ(effects->interactions.size(), 12u);
  for (const std::string& v : effects->variables) {
    const MainEffect* e = effects->FindMain(v, "glow_lb");
    ASSERT_NE(e, nullptr);
    const std::vector<SqlRow> sql =
        Query(Grid(), "SELECT " + v +
                          ", AVG(glow_lb), MIN(glow_lb), MAX(glow_lb), COUNT(glow_lb),"
                          " SUM(status = 'failed') FROM study_grid4 GROUP BY " +
                          v + " ORDER BY " + v);
    ASSERT_EQ(sql.size(), e->levels.size()) << v;
    for (size_t k = 0; k < sql.size(); ++k) {
      EXPECT_EQ(e->levels[k].level, *sql[k][0]);
      ASSERT_TRUE(e->levels[k].mean);
      EXPECT_NEAR(*e->levels[k].mean, *sql[k][1], 1e-9 * *sql[k][1]);
      EXPECT_EQ(e->levels[k].min, sql[k][2]);
      EXPECT_EQ(e->levels[k].max, sql[k][3]);
      EXPECT_EQ(static_cast<double>(e->levels[k].converged), *sql[k][4]);
      EXPECT_EQ(static_cast<double>(e->levels[k].failed), *sql[k][5]);
    }
  }
  const Interaction* in = effects->FindInteraction("payload_lb", "staging_q_psf", "glow_lb");
  ASSERT_NE(in, nullptr);
  const std::vector<SqlRow> cells =
      Query(Grid(),
            "SELECT AVG(glow_lb) FROM study_grid4 GROUP BY payload_lb, staging_q_psf"
            " ORDER BY payload_lb, staging_q_psf");
  ASSERT_EQ(cells.size(), 9u);
  for (size_t k = 0; k < cells.size(); ++k) {
    ASSERT_TRUE(in->cells[k / 3][k % 3].mean);
    EXPECT_NEAR(*in->cells[k / 3][k % 3].mean, *cells[k][0], 1e-9 * *cells[k][0]);
  }
  ASSERT_TRUE(in->share);
  EXPECT_GE(*in->share, 0.0);
  EXPECT_LE(*in->share, 1.0);
}

TEST_F(DecisionCommands, SensitivityOfALatinHypercubeCountsEveryConvergedCase) {
  const double converged =
      Scalar(Lhs(), "SELECT COUNT(*) FROM study_baseline_lhs WHERE status = 'converged'");
  ASSERT_GT(converged, 30.0);
  const auto out = Sssp("sensitivity --db " + Lhs().string() + " --format json");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const json doc = json::parse(out.output);
  // The measures the report computes: the whole study through the one reader.
  const auto store = ResultsStore::OpenReadOnly(Lhs());
  std::string error;
  const std::optional<StoredStudy> study = LoadStudy(*store, "baseline_lhs", &error);
  ASSERT_TRUE(study) << error;
  const std::optional<SampledSensitivityTable> expected =
      ComputeSampledSensitivities(*study, {}, &error);
  ASSERT_TRUE(expected) << error;
  const SampledSensitivity* glow = expected->Find("glow_lb", "payload_lb");
  ASSERT_NE(glow, nullptr);
  ASSERT_TRUE(glow->pearson);
  int rows = 0;
  for (const json& m : doc["measures"]) {
    if (m["metric"] != "glow_lb") continue;
    EXPECT_EQ(m["samples"].get<double>(), converged) << m.dump();
    const SampledSensitivity* want = expected->Find("glow_lb", m["variable"]);
    ASSERT_NE(want, nullptr) << m.dump();
    EXPECT_EQ(JsonNumber(m["pearson"]), want->pearson) << m.dump();
    EXPECT_EQ(JsonNumber(m["spearman"]), want->spearman) << m.dump();
    EXPECT_EQ(JsonNumber(m["src"]), want->src) << m.dump();
    EXPECT_EQ(JsonNumber(m["prcc"]), want->prcc) << m.dump();
    ++rows;
  }
  EXPECT_EQ(rows, 4) << out.output;
  // And the stored table holds the same n, not empty rows.
  EXPECT_EQ(Scalar(Lhs(), "SELECT MIN(samples) FROM sample_sensitivities WHERE metric = 'glow_lb'"),
            converged);
}

TEST_F(DecisionCommands, TradeAtEqualsTheSliceSelectedInSql) {
  const auto out = Sssp("trade --db " + Grid().string() +
                        " --x payload_lb --y staging_q_psf --metric glow_lb --format json"
                        " --at orbiter_isp_vac_s=460 --at liftoff_tw=1.2");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const json doc = json::parse(out.output);
  // 1.2 is within 1e-9 of the stored level 1.2000000000000002, and only of it.
  ASSERT_EQ(doc["at"].size(), 2u) << doc.dump();
  const double tw_level = Scalar(Grid(),
                                 "SELECT MIN(liftoff_tw) FROM study_grid4 WHERE"
                                 " liftoff_tw > 1.15");
  ASSERT_NE(tw_level, 1.2);
  ASSERT_NEAR(tw_level, 1.2, 1e-15);
  for (const json& at : doc["at"]) {
    if (at["variable"] == "liftoff_tw") {
      EXPECT_EQ(at["value"].get<double>(), tw_level);
      EXPECT_NE(at["how"].get<std::string>().find("within 1e-9"), std::string::npos) << at;
    } else {
      EXPECT_EQ(at["variable"], "orbiter_isp_vac_s");
      EXPECT_EQ(at["value"].get<double>(), 460.0);
      EXPECT_EQ(at["how"], "exact");
    }
  }
  const std::vector<SqlRow> slice =
      Query(Grid(),
            "SELECT staging_q_psf, payload_lb, glow_lb, status = 'failed' FROM study_grid4"
            " WHERE orbiter_isp_vac_s = 460 AND liftoff_tw = (SELECT MIN(liftoff_tw) FROM"
            " study_grid4 WHERE liftoff_tw > 1.15) ORDER BY staging_q_psf, payload_lb");
  ASSERT_EQ(slice.size(), 9u);
  const json& xs = doc["x"]["values"];
  const json& ys = doc["y"]["values"];
  ASSERT_EQ(xs.size(), 3u);
  ASSERT_EQ(ys.size(), 3u);
  for (size_t k = 0; k < slice.size(); ++k) {
    const size_t j = k / 3, i = k % 3;
    EXPECT_EQ(ys[j].get<double>(), *slice[k][0]);
    EXPECT_EQ(xs[i].get<double>(), *slice[k][1]);
    const json& cell = doc["cells"][j][i];
    if (*slice[k][3] != 0.0)
      EXPECT_EQ(cell["status"], "failed") << cell;
    else
      EXPECT_EQ(JsonNumber(cell), slice[k][2]) << cell;
  }

  // The CSV: one record per case of the slice, the fixed levels beside them.
  const auto csv = Sssp("trade --db " + Grid().string() +
                        " --x payload_lb --y staging_q_psf --metric glow_lb --format csv"
                        " --at orbiter_isp_vac_s=460 --at liftoff_tw=1.2");
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  std::istringstream lines(csv.output);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line,
            "staging_q_psf,payload_lb,liftoff_tw,orbiter_isp_vac_s,glow_lb,status,"
            "failure_code");
  size_t records = 0;
  while (std::getline(lines, line)) {
    ASSERT_LT(records, slice.size());
    std::istringstream fields(line);
    std::string q, payload, tw, isp, glow;
    std::getline(fields, q, ',');
    std::getline(fields, payload, ',');
    std::getline(fields, tw, ',');
    std::getline(fields, isp, ',');
    std::getline(fields, glow, ',');
    EXPECT_EQ(std::stod(q), *slice[records][0]) << line;
    EXPECT_EQ(std::stod(payload), *slice[records][1]) << line;
    EXPECT_EQ(std::stod(tw), tw_level) << line;
    EXPECT_EQ(std::stod(isp), 460.0) << line;
    if (slice[records][2]) {
      EXPECT_EQ(std::stod(glow), *slice[records][2]) << line;
    } else {
      EXPECT_EQ(glow, "") << line;
    }
    ++records;
  }
  EXPECT_EQ(records, slice.size());
}

TEST_F(DecisionCommands, TradeDefaultsAreTheBaseValueOrTheMiddleLevelAndSaySo) {
  const auto out = Sssp(
      "trade --db " + Grid().string() + " --x orbiter_isp_vac_s --y staging_q_psf --metric glow_lb",
      true);
  ASSERT_EQ(out.exit_code, 0) << out.output;
  // Payload 40,000 and booster T/W 1.3 are the base deck's values and levels.
  EXPECT_NE(out.output.find("at payload_lb = 40000 (base: the base case's value)"),
            std::string::npos)
      << out.output;
  EXPECT_NE(out.output.find("at liftoff_tw = 1.3 (base"), std::string::npos) << out.output;
  const auto middle = Sssp("trade --db " + Grid().string() +
                               " --x payload_lb --y liftoff_tw --metric glow_lb --format json",
                           false);
  ASSERT_EQ(middle.exit_code, 0) << middle.output;
  const json doc = json::parse(middle.output);
  for (const json& at : doc["at"]) {
    // Isp 459 s is no level: the middle (the lower of two) is 440.
    if (at["variable"] == "orbiter_isp_vac_s") {
      EXPECT_EQ(at["source"], "middle") << at;
      EXPECT_EQ(at["value"].get<double>(), 440.0) << at;
    }
  }
}

TEST_F(DecisionCommands, TradeRefusesAValueThatIsNoLevelListingTheLevels) {
  const auto out = Sssp("trade --db " + Grid().string() +
                            " --x payload_lb --y liftoff_tw --metric glow_lb"
                            " --at orbiter_isp_vac_s=450",
                        true);
  EXPECT_EQ(out.exit_code, 2) << out.output;
  EXPECT_NE(out.output.find("450 is not a level (levels: 440, 460)"), std::string::npos)
      << out.output;
  const auto axis =
      Sssp("trade --db " + Grid().string() +
               " --x payload_lb --y liftoff_tw --metric glow_lb --at payload_lb=40000",
           true);
  EXPECT_EQ(axis.exit_code, 2) << axis.output;
  const auto unknown = Sssp(
      "trade --db " + Grid().string() + " --x payload_lb --y liftoff_tw --metric glow_lb --at q=1",
      true);
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("has no variable 'q'"), std::string::npos) << unknown.output;
}

TEST_F(DecisionCommands, BestEqualsOrderByLimitOverTheFeasibleConvergedRows) {
  for (const bool maximize : {false, true}) {
    const auto out = Sssp("best --db " + Grid().string() +
                          " --metric glow_lb --constraint 'max_q_psf<=900' -n 7 --json" +
                          (maximize ? " --max" : ""));
    ASSERT_EQ(out.exit_code, 0) << out.output;
    const json doc = json::parse(out.output);
    const std::vector<SqlRow> want =
        Query(Grid(), std::string("SELECT case_index, glow_lb, 900 - max_q_psf FROM study_grid4"
                                  " WHERE status = 'converged' AND glow_lb IS NOT NULL AND"
                                  " max_q_psf <= 900 ORDER BY glow_lb ") +
                          (maximize ? "DESC" : "ASC") + ", case_index LIMIT 7");
    ASSERT_EQ(want.size(), 7u);
    ASSERT_EQ(doc["designs"].size(), want.size()) << doc.dump();
    for (size_t k = 0; k < want.size(); ++k) {
      const json& d = doc["designs"][k];
      EXPECT_EQ(d["case_index"].get<double>(), *want[k][0]) << d;
      EXPECT_EQ(d["metrics"]["glow_lb"].get<double>(), *want[k][1]) << d;
      EXPECT_EQ(d["margins"]["max_q_psf<=900"].get<double>(), *want[k][2]) << d;
      EXPECT_EQ(d["status"], "converged");
      EXPECT_EQ(d["variables"].size(), 4u);
    }
    const json& counts = doc["counts"];
    EXPECT_EQ(counts["cases"].get<double>(), Scalar(Grid(), "SELECT COUNT(*) FROM study_grid4"));
    EXPECT_EQ(counts["failed"].get<double>(),
              Scalar(Grid(), "SELECT COUNT(*) FROM study_grid4 WHERE status = 'failed'"));
    EXPECT_EQ(counts["converged"].get<double>(),
              Scalar(Grid(), "SELECT COUNT(*) FROM study_grid4 WHERE status = 'converged'"));
    EXPECT_EQ(counts["feasible"].get<double>(),
              Scalar(Grid(),
                     "SELECT COUNT(*) FROM study_grid4 WHERE status = 'converged' AND"
                     " glow_lb IS NOT NULL AND max_q_psf <= 900"));
  }
  const auto table =
      Sssp("best --db " + Grid().string() + " --metric glow_lb --constraint 'max_q_psf<=900' -n 3",
           true);
  ASSERT_EQ(table.exit_code, 0) << table.output;
  EXPECT_NE(table.output.find("failed"), std::string::npos) << table.output;
  EXPECT_NE(table.output.find("margin max_q_psf<=900"), std::string::npos) << table.output;
  const auto bad =
      Sssp("best --db " + Grid().string() + " --metric glow_lb --constraint 'q<650'", true);
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  const auto unknown = Sssp(
      "best --db " + Grid().string() + " --metric glow_lb --constraint 'no_such_psf<=650'", true);
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("no metric 'no_such_psf'"), std::string::npos) << unknown.output;
}

// The non-dominated rows of (a, b), both minimized, by comparing every pair.
std::vector<double> BruteForceFront(const std::vector<SqlRow>& rows) {
  std::vector<double> front;
  for (const SqlRow& p : rows) {
    bool dominated = false;
    for (const SqlRow& q : rows) {
      if (*q[1] <= *p[1] && *q[2] <= *p[2] && (*q[1] < *p[1] || *q[2] < *p[2])) dominated = true;
    }
    if (!dominated) front.push_back(*p[0]);
  }
  std::sort(front.begin(), front.end());
  return front;
}

TEST_F(DecisionCommands, ParetoEqualsABruteForceNonDominatedFilter) {
  for (const std::filesystem::path& db : {Grid(), Lhs()}) {
    const std::string table = db == Grid() ? "study_grid4" : "study_baseline_lhs";
    const auto out = Sssp("pareto --db " + db.string() +
                          " --metrics glow_lb,orbiter_landing_lb --constraint 'max_q_psf<=900'"
                          " --json");
    ASSERT_EQ(out.exit_code, 0) << out.output;
    const json doc = json::parse(out.output);
    std::vector<double> got;
    for (const json& d : doc["designs"]) got.push_back(d["case_index"].get<double>());
    std::sort(got.begin(), got.end());
    const std::vector<SqlRow> rows =
        Query(db, "SELECT case_index, glow_lb, orbiter_landing_lb FROM " + table +
                      " WHERE status = 'converged' AND glow_lb IS NOT NULL AND"
                      " orbiter_landing_lb IS NOT NULL AND max_q_psf <= 900");
    ASSERT_GT(rows.size(), 10u);
    const std::vector<double> want = BruteForceFront(rows);
    EXPECT_FALSE(want.empty());
    EXPECT_EQ(got, want) << db;
    // Maximizing the second flips the front: the brute force on -b.
    const auto flipped = Sssp("pareto --db " + db.string() +
                              " --metrics glow_lb,orbiter_landing_lb --max orbiter_landing_lb"
                              " --constraint 'max_q_psf<=900' --json");
    ASSERT_EQ(flipped.exit_code, 0) << flipped.output;
    std::vector<SqlRow> negated = rows;
    for (SqlRow& r : negated) r[2] = -*r[2];
    got.clear();
    const json flipped_doc = json::parse(flipped.output);
    for (const json& d : flipped_doc["designs"]) got.push_back(d["case_index"].get<double>());
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, BruteForceFront(negated)) << db;
  }
}

}  // namespace
}  // namespace sssp::sweep
