// The parts of the store one at a time: the runner writes through a CaseSink
// and nothing else, the CaseWriter is the sink of a database, registration
// inserts the rows sweep/study makes, and the registry names its tables.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include "sweep/runner/study_runner.h"
#include "sweep/store/case_sink.h"
#include "sweep/store/case_writer.h"
#include "sweep/store/results_store.h"
#include "sweep/store/study_reader.h"
#include "sweep/store/study_registration.h"
#include "sweep/store/study_registry.h"
#include "sweep/study/case_rows.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"
#include "sweep/study/study_changes.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

Study GridStudy(const std::string& values, const std::string& name = "parts",
                const std::string& design = "grid") {
  const std::string text = R"j({"name": ")j" + name + R"j(", "base": "decks/gtsm-single-stage.deck",
      "mode": "trajectory",
      "variables": [{"name": "rate", "parameter": "trajectory.PSIDT(2)", "values": )j" +
                           values + R"j(}],
      "design": {"type": ")j" +
                           design + R"j("}})j";
  return ReadStudy(text, testing::SourceDir() / "studies" / (name + ".json"));
}

RegisterOptions Engine(const std::string& version = "test") {
  RegisterOptions options;
  options.engine_version = version;
  return options;
}

// An evaluator that never runs the engine: case i converges with metric
// "m" = its PSIDT(2), except where `fail` says.
CaseEvaluator Fake(double fail_above = 1e300) {
  return [fail_above](const model::CaseInput& input, const synthesis::CaseBudget&,
                      synthesis::EvaluationMode) {
    synthesis::CaseResult r;
    const double rate = input.trajectory.Get("PSIDT", {2});
    if (rate > fail_above) {
      r.failure_code = "fake_failure";
      r.message = "above the line";
    }
    r.metrics.push_back({"m", rate});
    return r;
  };
}

// A sink of no database: it keeps what it is given, in batches.
class RecordingSink : public CaseSink {
 public:
  void Write(const CaseOutcome& outcome) override { open_.push_back(outcome); }
  void Commit() override {
    if (fail_commit) throw std::runtime_error("the fake sink is full");
    ++commits;
    if (!open_.empty()) batch_sizes.push_back(static_cast<int>(open_.size()));
    for (CaseOutcome& o : open_) committed.push_back(std::move(o));
    open_.clear();
  }
  void Rollback() noexcept override {
    ++rollbacks;
    open_.clear();
  }
  std::int64_t committed_cases() const override {
    return static_cast<std::int64_t>(committed.size());
  }
  std::int64_t already_stored() const override { return 0; }

  bool fail_commit = false;
  int commits = 0, rollbacks = 0;
  std::vector<int> batch_sizes;
  std::vector<CaseOutcome> committed;

 private:
  std::vector<CaseOutcome> open_;
};

TEST(CaseSink, TheRunnerWritesEveryCaseThroughTheSinkOnceInBatches) {
  const Study study = GridStudy("[0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60]");
  const std::vector<StudyCase> cases = ExpandStudy(study);
  ListCaseFeed feed(cases, study.base);
  RecordingSink sink;
  RunOptions options;
  options.threads = 2;
  options.commit_every = 3;
  options.commit_seconds = 1e9;  // batches by count alone
  options.mode = study.mode;
  options.evaluator = Fake(0.52);
  const RunSummary summary = RunCases(feed, study.base, sink, options);

  EXPECT_TRUE(summary.store_error.empty()) << summary.store_error;
  EXPECT_FALSE(summary.interrupted);
  EXPECT_EQ(summary.to_run, 7);
  EXPECT_EQ(summary.evaluated, 7);
  EXPECT_EQ(summary.converged, 5);
  EXPECT_EQ(summary.failed, 2);
  EXPECT_EQ(summary.failures, (std::map<std::string, std::int64_t>{{"fake_failure", 2}}));
  ASSERT_EQ(sink.committed.size(), 7u);
  std::set<std::int64_t> indexes;
  for (const CaseOutcome& o : sink.committed) {
    indexes.insert(o.case_index);
    const StudyCase& c = cases[static_cast<size_t>(o.case_index)];
    EXPECT_EQ(o.identity, c.identity);
    ASSERT_EQ(o.result.metrics.size(), 1u);
    EXPECT_EQ(o.result.metrics[0].value, c.values[0]);  // bit for bit
    EXPECT_EQ(OutcomeStatus(o), c.values[0] > 0.52 ? CaseStatus::kFailed : CaseStatus::kConverged);
  }
  EXPECT_EQ(indexes.size(), 7u) << "every case once";
  for (int size : sink.batch_sizes) EXPECT_LE(size, 3);
  EXPECT_EQ(sink.rollbacks, 0);
}

TEST(CaseSink, ASinkThatFailsStopsTheRunAndIsRolledBack) {
  const Study study = GridStudy("[0.30, 0.35, 0.40, 0.45]");
  ListCaseFeed feed(ExpandStudy(study), study.base);
  RecordingSink sink;
  sink.fail_commit = true;
  RunOptions options;
  options.threads = 1;
  options.commit_every = 1;
  options.mode = study.mode;
  options.evaluator = Fake();
  const RunSummary summary = RunCases(feed, study.base, sink, options);
  EXPECT_EQ(summary.store_error, "the fake sink is full");
  EXPECT_EQ(summary.evaluated, 0);
  EXPECT_GE(sink.rollbacks, 1);
  EXPECT_TRUE(sink.committed.empty());
}

// The one evaluation both the threaded runner and sssp-mpi's workers use: a
// case whose input cannot be built is a failed case, not a lost one.
TEST(EvaluateContained, AnInputThatCannotBeBuiltIsAFailedCase) {
  RunOptions options;
  options.evaluator = Fake();
  CaseOutcome o;
  EvaluateContained(
      7,
      [](std::optional<model::CaseInput>&) -> const model::CaseInput& {
        throw std::runtime_error("no such input");
      },
      options, nullptr, &o);
  EXPECT_EQ(o.case_index, 7);
  EXPECT_TRUE(o.identity.empty());
  EXPECT_EQ(o.result.failure_code, "internal_error");
  EXPECT_EQ(o.result.message, "no such input");
}

// A registered study and its pending cases, for the writer's tests.
struct Registered {
  std::unique_ptr<ResultsStore> store;
  std::int64_t study_id = 0;
  std::vector<PendingCase> cases;
};

Registered Register(const std::string& file, const Study& study) {
  Registered r;
  r.store = std::make_unique<ResultsStore>(testing::ScratchDir() / file);
  const RegisterResult registered = r.store->RegisterStudy(study, Expansion(study), Engine());
  EXPECT_EQ(registered.outcome, Registration::kNew) << registered.message;
  r.study_id = registered.study_id;
  r.cases = r.store->lease().PendingCases(r.study_id, -1, 100);
  return r;
}

CaseOutcome Outcome(const PendingCase& c, const std::string& metric, double value) {
  CaseOutcome o;
  o.case_index = c.case_index;
  o.identity = c.identity;
  o.result.metrics.push_back({metric, value});
  return o;
}

std::string One(ResultsStore& store, const std::string& sql) {
  Statement select(store.connection(), sql);
  return select.Step() ? select.Text(0) : std::string();
}

TEST(CaseWriter, WritesReachTheTableAtCommitAndACaseIsWrittenOnce) {
  const Study study = GridStudy("[0.30, 0.40]", "writer");
  Registered r = Register("writer.sqlite", study);
  ASSERT_EQ(r.cases.size(), 2u);
  CaseWriter writer(r.store->connection(), r.study_id);
  writer.Write(Outcome(r.cases[0], "glow_lb", 1.5));
  EXPECT_EQ(writer.committed_cases(), 0);
  writer.Commit();
  EXPECT_EQ(writer.committed_cases(), 1);
  EXPECT_EQ(One(*r.store, "SELECT status || ' ' || glow_lb FROM study_writer WHERE case_index = 0"),
            "converged 1.5");
  // Another outcome for the stored case keeps the first.
  writer.Write(Outcome(r.cases[0], "glow_lb", 9.0));
  writer.Commit();
  EXPECT_EQ(writer.committed_cases(), 1);
  EXPECT_EQ(writer.already_stored(), 1);
  EXPECT_EQ(One(*r.store, "SELECT glow_lb FROM study_writer WHERE case_index = 0"), "1.5");
  EXPECT_EQ(r.store->PendingCount(r.study_id), 1);
}

TEST(CaseWriter, AMetricColumnAddedInARolledBackBatchIsAddedAgain) {
  const Study study = GridStudy("[0.30, 0.40]", "rolled");
  Registered r = Register("rolled.sqlite", study);
  CaseWriter writer(r.store->connection(), r.study_id);
  writer.Write(Outcome(r.cases[0], "new_metric", 2.0));  // adds the column, in the batch
  writer.Rollback();                                     // ... which takes it away again
  EXPECT_EQ(One(*r.store, "SELECT COUNT(*) FROM metric_columns"), "0");
  writer.Write(Outcome(r.cases[0], "new_metric", 3.0));
  writer.Commit();
  EXPECT_EQ(writer.committed_cases(), 1);
  EXPECT_EQ(One(*r.store, "SELECT new_metric FROM study_rolled WHERE case_index = 0"), "3.0");
  EXPECT_EQ(One(*r.store, "SELECT column_name FROM metric_columns"), "new_metric");
}

TEST(CaseWriter, ACommitWithoutCasesBeatsTheRunsHeartbeatOnly) {
  const Study study = GridStudy("[0.30]", "beat");
  Registered r = Register("beat.sqlite", study);
  const std::int64_t writer_id = r.store->StartRun(r.study_id, CurrentProvenance(1, 1));
  r.store->connection().Exec("UPDATE writers SET heartbeat_s = 5");
  CaseWriter idle(r.store->connection(), r.study_id);  // no run: nothing to do
  idle.Commit();
  EXPECT_EQ(One(*r.store, "SELECT heartbeat_s FROM writers"), "5.0");
  CaseWriter beating(r.store->connection(), r.study_id, writer_id);
  beating.Commit();
  EXPECT_GT(std::stod(One(*r.store, "SELECT heartbeat_s FROM writers")), 1e9);
  EXPECT_EQ(beating.committed_cases(), 0);
  EXPECT_EQ(r.store->PendingCount(r.study_id), 1);
  EXPECT_FALSE(r.store->connection().InTransaction());
}

TEST(CaseRows, RowsComeInTheDesignsOrderWithTheStudysDigest) {
  // 0.40 twice: a repeated level, a placement of its own that resolves to one identity.
  const Study study = GridStudy("[0.30, 0.40, 0.40, 0.50]", "rows");
  const Expansion expansion(study);
  CaseRows rows(study, expansion);
  EXPECT_EQ(rows.Digest(), StudyDigest(study, expansion));
  std::vector<CaseRow> piece, all;
  while (rows.Next(&piece)) {
    EXPECT_LE(static_cast<std::int64_t>(piece.size()), CaseRows::kPiece);
    all.insert(all.end(), piece.begin(), piece.end());
  }
  EXPECT_TRUE(piece.empty());
  ASSERT_EQ(all.size(), 4u);
  for (size_t i = 0; i < all.size(); ++i) {
    const StudyCase c = expansion.At(static_cast<std::int64_t>(i));
    EXPECT_EQ(all[i].identity, c.identity);
    EXPECT_EQ(all[i].values, c.values);
    const nlohmann::ordered_json delta = InputDelta(c.input, study.base);
    EXPECT_EQ(all[i].inputs, delta.empty() ? "" : delta.dump());
    EXPECT_EQ(all[i].role, CaseRole::kNone);
  }
  EXPECT_EQ(rows.DigestOfRowsTaken(), StudyDigest(study, expansion));
  EXPECT_FALSE(rows.Next(&piece));
}

TEST(StudyRegistration, RegistersTheRowsItIsGivenAndAFirstRegistrationKeepsPositions) {
  const Study study = GridStudy("[0.30, 0.40, 0.40, 0.50]", "given");
  const Expansion expansion(study);
  ResultsStore store(testing::ScratchDir() / "given.sqlite");
  CaseRows rows(study, expansion);
  const RegisterResult r = RegisterStudy(store.connection(), rows, Engine());
  ASSERT_EQ(r.outcome, Registration::kNew) << r.message;
  EXPECT_EQ(r.added_cases, 3);
  EXPECT_EQ(r.total_cases, 3);
  // The repeat of 0.40 leaves a gap at its placement, as in the whole study.
  EXPECT_EQ(
      One(store,
          "SELECT group_concat(case_index) FROM (SELECT case_index FROM study_given ORDER BY 1)"),
      "0,1,3");
  EXPECT_EQ(store.Report("given")->digest, StudyDigest(study, expansion));
  // The same study again is the same: nothing added.
  CaseRows again(study, expansion);
  const RegisterResult same = RegisterStudy(store.connection(), again, Engine());
  EXPECT_EQ(same.outcome, Registration::kSame);
  EXPECT_EQ(same.added_cases, 0);
  EXPECT_EQ(same.total_cases, 3);
}

TEST(StudyRegistration, ARefusalChangesNothing) {
  ResultsStore store(testing::ScratchDir() / "refused.sqlite");
  const Study study = GridStudy("[0.30, 0.40]", "refused");
  ASSERT_EQ(store.RegisterStudy(study, Expansion(study), Engine()).outcome, Registration::kNew);
  const Study changed = GridStudy("[0.30, 0.40, 0.50]", "refused");
  const RegisterResult r = store.RegisterStudy(changed, Expansion(changed), Engine());
  EXPECT_EQ(r.outcome, Registration::kRefused);
  EXPECT_NE(r.message.find("--extend"), std::string::npos) << r.message;
  EXPECT_EQ(One(store, "SELECT COUNT(*) FROM study_refused"), "2");
  EXPECT_FALSE(store.connection().InTransaction());
}

TEST(StudyChanges, OnlyTheLevelsMayChange) {
  const Study grid = GridStudy("[0.30, 0.40]");
  EXPECT_EQ(ChangedBeyondLevels(grid, GridStudy("[0.30, 0.40, 0.50]")), "");
  const std::string changed = ChangedBeyondLevels(grid, GridStudy("[0.30, 0.40]", "parts", "zip"));
  EXPECT_NE(changed.find("the design (stored grid, this one zip)"), std::string::npos) << changed;
  Study budget = grid;
  budget.budget.max_integration_steps += 1;
  EXPECT_NE(ChangedBeyondLevels(grid, budget).find("the budget"), std::string::npos);
}

// What sssp-mpi sends a worker of a claimed case: its stored values, bit for
// bit its placement's.
TEST(RunLease, PendingCasesCarryTheirStoredValues) {
  const Study study = GridStudy("[0.30, 0.1234567890123, 0.40]", "valued");
  Registered r = Register("valued.sqlite", study);
  ASSERT_EQ(r.cases.size(), 3u);
  const Expansion expansion(study);
  for (const PendingCase& c : r.cases) {
    const CasePlacement placement = expansion.Place(c.case_index);
    ASSERT_EQ(c.values.size(), 1u);
    ASSERT_TRUE(c.values[0]);
    EXPECT_EQ(*c.values[0], placement.values[0]);
  }
  const std::int64_t writer = r.store->StartRun(r.study_id, CurrentProvenance(1, 1));
  const std::vector<PendingCase> claimed = r.store->lease().ClaimPending(r.study_id, writer, -1, 2);
  ASSERT_EQ(claimed.size(), 2u);
  EXPECT_EQ(claimed[1].values, r.cases[1].values);
}

// A piece is claimed by one statement over its case_index range: a case
// inside that range that another live run holds stays that run's, and a
// piece read again after its claims gives nothing to a third reader.
TEST(RunLease, AClaimedPieceLeavesAnotherRunsCaseInsideItsRange) {
  const Study study = GridStudy("[0.30, 0.35, 0.40]", "claims");
  Registered r = Register("claims.sqlite", study);
  ASSERT_EQ(r.cases.size(), 3u);
  RunLease& lease = r.store->lease();
  const std::int64_t first = r.store->StartRun(r.study_id, CurrentProvenance(1, 1));
  const std::int64_t second = r.store->StartRun(r.study_id, CurrentProvenance(1, 1));
  const std::vector<PendingCase> middle = lease.ClaimPending(r.study_id, second, 0, 1);
  ASSERT_EQ(middle.size(), 1u);
  EXPECT_EQ(middle[0].case_index, 1);
  const std::vector<PendingCase> rest = lease.ClaimPending(r.study_id, first, -1, 10);
  ASSERT_EQ(rest.size(), 2u);
  EXPECT_EQ(rest[0].case_index, 0);
  EXPECT_EQ(rest[1].case_index, 2);
  Statement claims(r.store->connection(), "SELECT case_index, claim FROM " +
                                              QuotedIdentifier(StudyRegistry::TableName("claims")) +
                                              " ORDER BY case_index");
  const std::vector<std::int64_t> expected = {first, second, first};
  for (std::int64_t expected_claim : expected) {
    ASSERT_TRUE(claims.Step());
    EXPECT_EQ(claims.Int(1), expected_claim) << "case " << claims.Int(0);
  }
  EXPECT_FALSE(claims.Step());
  // Both runs are alive and hold every case: nothing is free.
  const std::int64_t third = r.store->StartRun(r.study_id, CurrentProvenance(1, 1));
  EXPECT_TRUE(lease.ClaimPending(r.study_id, third, -1, 10).empty());
}

// A reader at its end stays there: SQLite would start a finished statement
// over, and a caller that asks once more must not read the study twice.
TEST(StudyReader, AReaderAtItsEndStaysAtItsEnd) {
  const Study study = GridStudy("[0.30, 0.40]", "ended");
  Registered r = Register("ended.sqlite", study);
  std::string error;
  std::optional<StudyReader> reader = StudyReader::Open(*r.store, "ended", {}, &error);
  ASSERT_TRUE(reader) << error;
  StoredCase c;
  int read = 0;
  while (reader->Next(c)) ++read;
  EXPECT_EQ(read, 2);
  EXPECT_FALSE(reader->Next(c));
  EXPECT_FALSE(reader->Next(c));
}

TEST(StudyRegistry, NamesAndTables) {
  EXPECT_EQ(StudyRegistry::CanonicalName("Pay-X 2"), "pay_x_2");
  EXPECT_EQ(StudyRegistry::TableName("Pay-X"), "study_pay_x");
  EXPECT_EQ(ResultsStore::TableName("Pay-X"), StudyRegistry::TableName("Pay-X"));
  ResultsStore store(testing::ScratchDir() / "names.sqlite");
  const Study study = GridStudy("[0.30]", "Named-One");
  const RegisterResult r = store.RegisterStudy(study, Expansion(study), Engine());
  EXPECT_EQ(store.registry().StudyNames(), std::vector<std::string>{"Named-One"});
  EXPECT_EQ(store.registry().TableOf(r.study_id), "study_named_one");
  EXPECT_EQ(store.registry().InfoById(r.study_id)->name, "Named-One");
  EXPECT_FALSE(store.registry().InfoById(r.study_id + 1));
  EXPECT_THROW(store.registry().TableOf(r.study_id + 1), StoreError);
}

// An analysis's misspelt metric is refused; an optimizer, which asks for its
// objective before any case has stored it, reads it as missing when it says so.
TEST(StudyReader, AMetricNoCaseHasStoredReadsAsMissingOnlyWhenAsked) {
  const Study study = GridStudy("[0.30, 0.40]", "unstored");
  Registered r = Register("unstored.sqlite", study);
  CaseWriter writer(r.store->connection(), r.study_id);
  writer.Write(Outcome(r.cases[0], "m", 1.5));
  writer.Commit();
  StudySelection selection;
  selection.metrics = {"not_yet", "m", "not_yet"};
  std::string error;
  EXPECT_FALSE(StudyReader::Open(*r.store, "unstored", selection, &error));
  EXPECT_NE(error.find("no metric 'not_yet'"), std::string::npos) << error;

  selection.unstored_metrics_missing = true;
  std::optional<StudyReader> reader = StudyReader::Open(*r.store, "unstored", selection, &error);
  ASSERT_TRUE(reader) << error;
  // The stored metric in the engine's order, then the unstored one, once.
  EXPECT_EQ(reader->header().read_metrics, (std::vector<std::string>{"m", "not_yet"}));
  EXPECT_EQ(reader->header().read_metric_columns, (std::vector<std::string>{"m", ""}));
  StoredCase c;
  ASSERT_TRUE(reader->Next(c));
  EXPECT_EQ(c.metric_values, (std::vector<std::optional<double>>{1.5, std::nullopt}));
  EXPECT_EQ(c.metrics,
            (std::map<std::string, std::optional<double>>{{"m", 1.5}, {"not_yet", std::nullopt}}));
  ASSERT_TRUE(reader->Next(c));
  EXPECT_EQ(c.metric_values, (std::vector<std::optional<double>>{std::nullopt, std::nullopt}));
  EXPECT_FALSE(reader->Next(c));

  // A variable the study lacks is still refused.
  selection.variables = {"no_such_variable"};
  EXPECT_FALSE(StudyReader::Open(*r.store, "unstored", selection, &error));
  EXPECT_NE(error.find("no variable 'no_such_variable'"), std::string::npos) << error;
}

// The optimizer's start and iteration, read when asked: nullopt on a table
// without the optimizer's columns, and where a row holds NULL.
TEST(StudyReader, ReadsTheOptimizersStartAndIterationWhenAsked) {
  const Study study = GridStudy("[0.30, 0.40]", "iterations");
  Registered r = Register("iterations.sqlite", study);
  StudySelection selection;
  selection.optimizer = true;
  using Read = std::vector<std::pair<std::optional<std::int64_t>, std::optional<std::int64_t>>>;
  auto read = [&](const StudySelection& s) {
    std::string error;
    std::optional<StudyReader> reader = StudyReader::Open(*r.store, "iterations", s, &error);
    EXPECT_TRUE(reader) << error;
    Read out;
    StoredCase c;
    while (reader && reader->Next(c)) out.emplace_back(c.optimizer_start, c.optimizer_iteration);
    return out;
  };
  const Read none = {{std::nullopt, std::nullopt}, {std::nullopt, std::nullopt}};
  EXPECT_EQ(read(selection), none) << "a table without the optimizer's columns";

  r.store->connection().Exec("ALTER TABLE study_iterations ADD COLUMN optimizer_start INTEGER");
  r.store->connection().Exec("ALTER TABLE study_iterations ADD COLUMN optimizer_iteration INTEGER");
  r.store->connection().Exec(
      "UPDATE study_iterations SET optimizer_start = 2, optimizer_iteration = 7"
      " WHERE case_index = 1");
  EXPECT_EQ(read(selection), (Read{{std::nullopt, std::nullopt}, {2, 7}}));
  EXPECT_EQ(read(StudySelection{}), none) << "not asked for";
}

}  // namespace
}  // namespace sssp::sweep
