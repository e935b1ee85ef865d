// The results schema: the conversion of a schema-1 database (a fixture
// written by sssp 0.1.0), the refusals that keep a database honest (a newer
// schema, another engine version, two names for one table, column names
// that collide, an --extend that changes the variables or the base), a
// stored case rebuilt exactly, a dead writer told apart from a live one and
// a full disk that reports what was committed.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "engine/input/json_case.h"
#include "sweep/runner/study_runner.h"
#include "sweep/store/results_store.h"
#include "sweep/store/schema_migration.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

Study PayloadStudy(const std::string& name, const std::string& values = "[20000, 30000]",
                   const std::string& variable = "payload_lb") {
  const std::string text = R"j({"name": ")j" + name +
                           R"j(", "base": "decks/gtsm-single-stage.deck", "mode": "trajectory",
      "variables": [{"name": ")j" + variable +
                           R"j(", "parameter": "trajectory.PSIDT(2)", "values": )j" + values +
                           R"j(}], "design": {"type": "grid"}})j";
  return ReadStudy(text, testing::SourceDir() / "studies" / (name + ".json"));
}

RegisterOptions Engine(const std::string& version, bool extend = false, bool rerun = false) {
  RegisterOptions options;
  options.engine_version = version;
  options.extend = extend;
  options.rerun = rerun;
  return options;
}

std::string One(ResultsStore& store, const std::string& sql) {
  Statement select(store.connection(), sql);
  if (!select.Step()) return "";
  return select.IsNull(0) ? "NULL" : select.Text(0);
}

std::filesystem::path Fixture() {
  const auto path = testing::SourceDir() / "tests" / "data" / "store" / "schema1.sqlite";
  EXPECT_TRUE(std::filesystem::exists(path)) << "missing fixture " << path;
  return path;
}

TEST(StoreSchema, ASchema1DatabaseIsConvertedInPlaceAfterABackup) {
  const auto dir = testing::ScratchDir();
  const auto db = dir / "old.sqlite";
  std::filesystem::copy_file(Fixture(), db);
  {
    ResultsStore store(db);
    EXPECT_EQ(One(store, "PRAGMA user_version"), std::to_string(kResultsSchemaVersion));
    // The store says what it did for the program to print; it prints nothing.
    EXPECT_EQ(store.open_note(), "note: " + db.string() + ": converted from results schema 1 to " +
                                     std::to_string(kResultsSchemaVersion) +
                                     "; the original is kept as " + db.string() + ".schema1.bak");
  }
  const auto backup = dir / "old.sqlite.schema1.bak";
  ASSERT_TRUE(std::filesystem::exists(backup));
  Connection old(backup, OpenMode::kReadOnly);
  EXPECT_EQ(StoredSchemaVersion(old), 1);
  ResultsStore store(db);
  EXPECT_EQ(store.open_note(), "") << "converted once";
  std::int64_t cases = 0, metrics = 0;
  for (const std::string& name : store.StudyNames()) {
    const std::optional<StudyInfo> info = store.Info(name);
    ASSERT_TRUE(info);
    EXPECT_EQ(info->engine_version, "0.1.0");
    // Every stored metric of every case, value for value.
    for (const auto& [metric, column] : info->metric_columns) {
      Statement pairs(old, "SELECT c.case_index, m.value FROM metrics m JOIN cases c"
                           " USING (study_id, identity) JOIN studies s USING (study_id)"
                           " WHERE s.name = ?1 AND m.name = ?2");
      pairs.Bind(1, name).Bind(2, metric);
      while (pairs.Step()) {
        Statement now(store.connection(), "SELECT " + QuotedIdentifier(column) + " FROM " +
                                              QuotedIdentifier(info->table) +
                                              " WHERE case_index = ?1");
        now.Bind(1, pairs.Int(0));
        ASSERT_TRUE(now.Step());
        EXPECT_EQ(now.OptionalDouble(0), pairs.OptionalDouble(1)) << name << " " << metric;
        ++metrics;
      }
    }
    // Every case's full input, rebuilt from the base and its differences.
    Statement inputs(old, "SELECT c.case_index, c.inputs, c.status FROM cases c JOIN studies s"
                          " USING (study_id) WHERE s.name = ?1");
    inputs.Bind(1, name);
    while (inputs.Step()) {
      const model::CaseInput expected =
          input::ReadJsonCases(inputs.Text(1), "fixture").cases.at(0);
      EXPECT_EQ(store.StoredCaseInput(name, inputs.Int(0)), expected) << name << inputs.Int(0);
      ++cases;
    }
    const auto report = store.Report(name);
    ASSERT_TRUE(report);
    EXPECT_EQ(report->pending, 0);
  }
  EXPECT_EQ(cases, 8);
  EXPECT_GT(metrics, 8 * 20);
  EXPECT_EQ(One(store, "SELECT COUNT(*) FROM study_fixture_budget WHERE failure_code ="
                       " 'budget_exceeded'"),
            "1");
  EXPECT_EQ(One(store, "SELECT COUNT(*) FROM sqlite_master WHERE name IN ('cases', 'metrics')"),
            "0");
}

TEST(StoreSchema, ANewerSchemaIsRefusedNamingItsWriter) {
  const auto db = testing::ScratchDir() / "new.sqlite";
  {
    ResultsStore store(db);
    store.connection().Exec("PRAGMA user_version = 99");
    store.connection().Exec(
        "UPDATE database_info SET value = '9.9.9' WHERE key = 'written_by'");
  }
  try {
    ResultsStore store(db);
    FAIL() << "a schema-99 database was opened";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("sssp 9.9.9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("schema 99"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ResultsStore::OpenReadOnly(db), StoreError);
}

TEST(StoreSchema, AnotherEngineVersionIsRefusedUnlessRerun) {
  const auto db = testing::ScratchDir() / "v.sqlite";
  const Study study = PayloadStudy("versions");
  ResultsStore store(db);
  const Expansion expansion(study);
  ASSERT_EQ(store.RegisterStudy(study, expansion, Engine("1.0.0")).outcome, Registration::kNew);
  RunOptions options;
  options.threads = 1;
  options.mode = study.mode;
  StoredCaseFeed feed(db, 1);
  CaseWriter sink(store.connection(), 1);
  EXPECT_EQ(RunCases(feed, study.base, sink, options).evaluated, 2);
  // The engine "changed": the stored study names 1.0.0, this run 1.1.0.
  const RegisterResult refused = store.RegisterStudy(study, expansion, Engine("1.1.0"));
  EXPECT_EQ(refused.outcome, Registration::kRefused);
  for (const char* word : {"1.0.0", "1.1.0", "--rerun", "new database"})
    EXPECT_NE(refused.message.find(word), std::string::npos) << word << ": " << refused.message;
  EXPECT_EQ(store.PendingCount(1), 0);
  const RegisterResult rerun = store.RegisterStudy(study, expansion, Engine("1.1.0", false, true));
  EXPECT_EQ(rerun.outcome, Registration::kRerun);
  EXPECT_EQ(store.PendingCount(1), 2);
  EXPECT_EQ(One(store, "SELECT COUNT(*) FROM study_versions WHERE final_time_s IS NOT NULL"), "0");
  EXPECT_EQ(store.Info("versions")->engine_version, "1.1.0");
}

TEST(StoreSchema, TwoNamesForOneTableAreRefused) {
  const auto db = testing::ScratchDir() / "n.sqlite";
  ResultsStore store(db);
  const Study first = PayloadStudy("pay-x");
  ASSERT_EQ(store.RegisterStudy(first, Expansion(first), Engine("t")).outcome,
            Registration::kNew);
  for (const char* other : {"pay_x", "PAY_X"}) {
    const Study second = PayloadStudy(other);
    const RegisterResult r = store.RegisterStudy(second, Expansion(second), Engine("t"));
    EXPECT_EQ(r.outcome, Registration::kRefused) << other;
    EXPECT_NE(r.message.find("study_pay_x"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("'pay-x'"), std::string::npos) << r.message;
  }
  EXPECT_EQ(store.StudyNames().size(), 1u);
}

TEST(StoreSchema, VariableNamesAreColumnNames) {
  const auto db = testing::ScratchDir() / "c.sqlite";
  ResultsStore store(db);
  for (const char* bad : {"a\"b", "a\\b", "case_index", "STATUS", "metric_glow_lb", "x y", "9x"}) {
    Study study = PayloadStudy("names");
    study.variables[0].name = bad;
    const RegisterResult r = store.RegisterStudy(study, Expansion(study), Engine("t"));
    EXPECT_EQ(r.outcome, Registration::kRefused) << bad;
    EXPECT_NE(r.message.find(bad), std::string::npos) << r.message;
  }
  std::string why;
  EXPECT_TRUE(IsValidVariableName("trajectory.EC1(1)", &why)) << why;
  EXPECT_TRUE(IsValidVariableName("payload_lb", &why)) << why;
}

TEST(StoreSchema, ExtendRefusesChangedVariablesOrBase) {
  const auto db = testing::ScratchDir() / "e.sqlite";
  ResultsStore store(db);
  const Study study = PayloadStudy("ext");
  ASSERT_EQ(store.RegisterStudy(study, Expansion(study), Engine("t")).outcome,
            Registration::kNew);
  const Study renamed = PayloadStudy("ext", "[20000, 30000, 40000]", "payload");
  RegisterResult r = store.RegisterStudy(renamed, Expansion(renamed), Engine("t", true));
  EXPECT_EQ(r.outcome, Registration::kRefused);
  EXPECT_NE(r.message.find("variables"), std::string::npos) << r.message;
  Study rebased = PayloadStudy("ext", "[20000, 30000, 40000]");
  rebased.base.trajectory.Set("PSIDT", {3}, 0.123);
  r = store.RegisterStudy(rebased, Expansion(rebased), Engine("t", true));
  EXPECT_EQ(r.outcome, Registration::kRefused);
  EXPECT_NE(r.message.find("base case"), std::string::npos) << r.message;
  const Study more = PayloadStudy("ext", "[20000, 30000, 40000]");
  r = store.RegisterStudy(more, Expansion(more), Engine("t", true));
  EXPECT_EQ(r.outcome, Registration::kExtended) << r.message;
  EXPECT_EQ(r.added_cases, 1);
}

TEST(StoreSchema, AStoredCaseRebuildsToTheSameMetrics) {
  const auto db = testing::ScratchDir() / "r.sqlite";
  const Study study = PayloadStudy("rebuild", "[0.3, 0.45, 0.6]");
  ResultsStore store(db);
  RunOptions options;
  options.threads = 2;
  const StudyRunOutcome run = RunStudyInStore(study, store, Engine("t"), options);
  ASSERT_EQ(run.summary.evaluated, 3);
  const std::optional<StudyInfo> info = store.Info("rebuild");
  for (std::int64_t i = 0; i < 3; ++i) {
    const std::optional<model::CaseInput> input = store.StoredCaseInput("rebuild", i);
    ASSERT_TRUE(input);
    // Through its JSON form, as `sssp study case` prints it.
    const model::CaseInput read =
        input::ReadJsonCases(input::CaseToJson(*input).dump(), "case.json").cases.at(0);
    const synthesis::CaseResult again = synthesis::EvaluateCase(read, study.budget, study.mode);
    ASSERT_TRUE(again.succeeded()) << again.message;
    for (const synthesis::Metric& m : again.metrics) {
      std::string column;
      for (const auto& [metric, c] : info->metric_columns) {
        if (metric == m.name) column = c;
      }
      ASSERT_FALSE(column.empty()) << m.name;
      Statement stored(store.connection(), "SELECT " + QuotedIdentifier(column) +
                                               " FROM study_rebuild WHERE case_index = ?1");
      stored.Bind(1, i);
      ASSERT_TRUE(stored.Step());
      if (std::isfinite(m.value)) {
        EXPECT_EQ(stored.Double(0), m.value) << m.name;
      }
    }
  }
  EXPECT_FALSE(store.StoredCaseInput("rebuild", 99));
}

TEST(StoreSchema, ARunningStudyWithoutItsWriterIsInterrupted) {
  const auto db = testing::ScratchDir() / "w.sqlite";
  const Study study = PayloadStudy("dead");
  ResultsStore store(db);
  const RegisterResult r = store.RegisterStudy(study, Expansion(study), Engine("t"));
  const std::int64_t writer = store.StartRun(r.study_id, CurrentProvenance(1, 1));
  EXPECT_EQ(store.Report("dead")->status, "running");  // this process holds it
  EXPECT_TRUE(store.Report("dead")->writer_alive);
  // The writer dies (a pid no process has).
  Statement kill(store.connection(), "UPDATE writers SET pid = ?2 WHERE writer_id = ?1");
  kill.Bind(1, writer).Bind(2, static_cast<std::int64_t>(std::numeric_limits<int>::max())).Run();
  EXPECT_EQ(store.Report("dead")->status, "interrupted");
  EXPECT_EQ(One(store, "SELECT status FROM studies"), "running");
}

// Two runs on one study: whichever finishes last, and however the first
// ended, the study is complete once nothing is pending, and the first to
// finish leaves it running while the other is alive.
TEST(StoreSchema, TheLastOfTwoRunsToFinishCompletesTheStudy) {
  for (const bool first_clean : {true, false}) {
    const auto db = testing::ScratchDir() / (first_clean ? "two-clean.sqlite" : "two-cut.sqlite");
    const Study study = PayloadStudy("two");
    ResultsStore store(db);
    const RegisterResult r = store.RegisterStudy(study, Expansion(study), Engine("t"));
    const std::int64_t a = store.StartRun(r.study_id, CurrentProvenance(1, 1));
    const std::int64_t b = store.StartRun(r.study_id, CurrentProvenance(1, 1));
    const std::vector<PendingCase> cases = store.lease().PendingCases(r.study_id, -1, 10);
    ASSERT_EQ(cases.size(), 2u);
    auto store_case = [&](const PendingCase& c, std::int64_t writer) {
      CaseWriter sink(store.connection(), r.study_id, writer);
      sink.Write(CaseOutcome{c.case_index, c.identity, synthesis::CaseResult{}, 0.0});
      sink.Commit();
    };
    store_case(cases[0], a);
    // A ends with a case still pending: not complete, and B is alive.
    EXPECT_FALSE(store.FinishRun(r.study_id, a, first_clean));
    EXPECT_EQ(One(store, "SELECT status FROM studies"), "running");
    store_case(cases[1], b);
    EXPECT_TRUE(store.FinishRun(r.study_id, b, true));
    EXPECT_EQ(One(store, "SELECT status FROM studies"), "complete");
    EXPECT_EQ(store.Report("two")->status, "complete");
  }
}

TEST(StoreSchema, AFullDiskReportsItsErrorAndWhatWasCommitted) {
  const auto db = testing::ScratchDir() / "full.sqlite";
  const Study study = PayloadStudy("full", "[0.30, 0.31, 0.32, 0.33, 0.34, 0.35, 0.36, 0.37]");
  ResultsStore store(db);
  const RegisterResult r = store.RegisterStudy(study, Expansion(study), Engine("t"));
  ASSERT_EQ(r.outcome, Registration::kNew);
  // The file may not grow: each case's metrics need pages it cannot have.
  const std::string pages = One(store, "PRAGMA page_count");
  store.connection().Exec("PRAGMA max_page_count = " + pages);
  RunOptions options;
  options.threads = 1;
  options.commit_every = 1;
  options.mode = study.mode;
  options.evaluator = [](const model::CaseInput&, const synthesis::CaseBudget&,
                         synthesis::EvaluationMode) {
    synthesis::CaseResult result;
    for (int i = 0; i < 400; ++i) result.metrics.push_back({"m" + std::to_string(i), 1.0 * i});
    return result;
  };
  StoredCaseFeed feed(db, r.study_id);
  CaseWriter sink(store.connection(), r.study_id);
  const RunSummary summary = RunCases(feed, study.base, sink, options);
  EXPECT_NE(summary.store_error.find("full"), std::string::npos) << summary.store_error;
  EXPECT_EQ(summary.store_error.find("no transaction"), std::string::npos) << summary.store_error;
  store.connection().Exec("PRAGMA max_page_count = 1000000");
  EXPECT_EQ(One(store, "SELECT COUNT(*) FROM study_full WHERE status != 'pending'"),
            std::to_string(summary.evaluated));
  // Registration on a full disk names the real error, not a failed rollback.
  store.connection().Exec("PRAGMA max_page_count = " + One(store, "PRAGMA page_count"));
  const Study other = PayloadStudy("other", "[0.3, 0.4, 0.5, 0.6]");
  try {
    store.RegisterStudy(other, Expansion(other), Engine("t"));
    FAIL() << "registered on a full disk";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("full"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("rollback"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(store.Info("other"));
}

TEST(StoreSchema, EveryCommandGivesFiveForAFileThatIsNotADatabase) {
  const auto dir = testing::ScratchDir();
  const auto junk = dir / "junk.sqlite";
  std::ofstream(junk) << std::string(8192, 'x');
  const auto truncated = dir / "truncated.sqlite";
  std::filesystem::copy_file(Fixture(), truncated);
  std::filesystem::resize_file(truncated, 1000);
  const std::string cli = testing::CliPath().string();
  const std::string study = (testing::SourceDir() / "studies" / "payload-sweep.json").string();
  for (const auto& db : {junk, truncated}) {
    for (const std::string& args :
         {"study status --db " + db.string(), "study run " + study + " --db " + db.string(),
          "study case --db " + db.string() + " --study s --case 0",
          "sensitivity --db " + db.string(),
          "trade --db " + db.string() + " --x a --y b --metric glow_lb"}) {
      const auto result = testing::RunCommand(cli + " " + args + " 2>&1");
      EXPECT_EQ(result.exit_code, 5) << args << "\n" << result.output;
    }
  }
}

}  // namespace
}  // namespace sssp::sweep

namespace sssp::sweep {
namespace {

// A schema-2 database of sssp 0.2.0 has no studies.warm_start: it reads as
// cold, read-only or not, and the first writer adds the column (NULL: cold).
TEST(StoreSchema, ASchema2DatabaseWithoutWarmStartReadsAsCold) {
  const auto dir = testing::ScratchDir();
  const auto db = dir / "v020.sqlite";
  const Study study = PayloadStudy("older");
  {
    ResultsStore store(db);
    ASSERT_NE(store.RegisterStudy(study, Expansion(study), Engine("test")).outcome,
              Registration::kRefused);
    // As sssp 0.2.0 wrote it: schema 2, before warm_start (the migration to
    // schema 3 adds it back; tests/sweep/store/migration_test.cpp).
    store.connection().Exec("ALTER TABLE studies DROP COLUMN warm_start");
    store.connection().Exec("PRAGMA user_version = 2");
  }
  {
    const std::unique_ptr<ResultsStore> reader = ResultsStore::OpenReadOnly(db);
    EXPECT_FALSE(HasColumn(reader->connection(), "studies", "warm_start"));
    EXPECT_EQ(reader->Info("older")->warm_start, "off");
  }
  ResultsStore store(db);
  EXPECT_EQ(One(store, "SELECT COALESCE(warm_start, 'cold') FROM studies"), "cold");
  EXPECT_EQ(store.RegisterStudy(study, Expansion(study), Engine("test")).outcome,
            Registration::kSame);
  Study warm = study;
  SetWarmStart(&warm, WarmStartMode::kBase);
  const RegisterResult refused = store.RegisterStudy(warm, Expansion(warm), Engine("test"));
  EXPECT_EQ(refused.outcome, Registration::kRefused);
  EXPECT_NE(refused.message.find("cold"), std::string::npos) << refused.message;
}

}  // namespace
}  // namespace sssp::sweep
