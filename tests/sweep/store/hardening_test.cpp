// The results store against what it did not write and what it must not
// mix: another application's SQLite file is refused by every command and
// left byte for byte as it was (no -wal or -shm beside it), while the
// databases of earlier sssp versions still open; a merge of a shard whose
// stored definition is not JSON ends in exit 5 with the output untouched;
// --extend refuses any change but new levels; a lease held by a reused pid
// is taken over; --rerun on the same engine says it does nothing; the
// progress line counts cases an --extend adds while a run goes.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <regex>
#include <sstream>

#include "engine/version/build_info.h"
#include "sweep/runner/progress_line.h"
#include "sweep/runner/study_runner.h"
#include "sweep/store/results_store.h"
#include "sweep/store/schema_migration.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"
#include "tests/support/child_process.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

using testing::CliPath;
using testing::QueryValue;
using testing::RunCommand;
using testing::SourceDir;

std::string Sssp(const std::string& args) { return CliPath().string() + " " + args + " 2>&1"; }

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Runs SQL on a plain connection of the test's own (not the store's).
void Execute(const std::filesystem::path& db, const std::string& sql) {
  sqlite3* handle = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &handle), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(handle, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK)
      << sql << ": " << (error ? error : "");
  sqlite3_free(error);
  sqlite3_close(handle);
}

// A file as the tests compare it: its bytes, its modification time and the
// files beside it that SQLite makes.
struct FileState {
  std::string bytes;
  std::int64_t mtime_ns = 0;
  std::vector<std::string> companions;
  bool operator==(const FileState&) const = default;
};

void PrintTo(const FileState& state, std::ostream* out) {
  *out << state.bytes.size() << " bytes, mtime " << state.mtime_ns << " ns, beside it:";
  for (const std::string& c : state.companions) *out << ' ' << c;
}

FileState StateOf(const std::filesystem::path& path) {
  FileState state;
  std::ifstream in(path, std::ios::binary);
  state.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  struct stat info {};
  if (stat(path.c_str(), &info) == 0)
    state.mtime_ns =
        static_cast<std::int64_t>(info.st_mtim.tv_sec) * 1'000'000'000 + info.st_mtim.tv_nsec;
  for (const char* suffix : {"-wal", "-shm", "-journal"}) {
    if (std::filesystem::exists(path.string() + suffix)) state.companions.push_back(suffix);
  }
  return state;
}

// A trajectory-mode grid study of `values` on the single-stage deck.
std::string StudyText(const std::string& name, const std::string& values,
                      const std::string& parameter = "trajectory.PSIDT(2)",
                      const std::string& extra = "", const std::string& mode = "trajectory") {
  return R"j({"name": ")j" + name + R"j(", "base": ")j" +
         (SourceDir() / "studies" / "decks" / "gtsm-single-stage.deck").string() +
         R"j(", "mode": ")j" + mode + R"j(", )j" + extra + R"j(
      "variables": [{"name": "rate", "parameter": ")j" +
         parameter + R"j(", "values": )j" + values + R"j(}], "design": {"type": "grid"}})j";
}

std::filesystem::path WriteStudyFile(const std::filesystem::path& dir, const std::string& file,
                                     const std::string& text) {
  const auto path = dir / file;
  std::ofstream(path) << text;
  return path;
}

Study ReadText(const std::string& text) {
  return ReadStudy(text, SourceDir() / "studies" / "hardening.json");
}

RegisterOptions Engine(const std::string& version, bool extend = false, bool rerun = false) {
  RegisterOptions options;
  options.engine_version = version;
  options.extend = extend;
  options.rerun = rerun;
  return options;
}

// An evaluator that converges at once with one metric: what the store does
// is under test, not the engine.
synthesis::CaseResult Converged(const model::CaseInput&, const synthesis::CaseBudget&,
                                synthesis::EvaluationMode) {
  synthesis::CaseResult result;
  result.metrics.push_back({"glow_lb", 1.0});
  return result;
}

// Other applications' databases, each as such an application leaves it.
std::vector<std::filesystem::path> ForeignDatabases(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  auto make = [&](const std::string& name, const std::string& sql) {
    out.push_back(dir / name);
    Execute(out.back(), sql);
  };
  make("app.db",
       "CREATE TABLE users (id INTEGER PRIMARY KEY, name TEXT);"
       " INSERT INTO users (name) VALUES ('ada'), ('grace')");
  // Its own `studies` table: the create-if-absent schema would skip it.
  make("studies.db",
       "CREATE TABLE studies (id INTEGER PRIMARY KEY, title TEXT);"
       " INSERT INTO studies (title) VALUES ('mine')");
  // WAL mode, closed cleanly: a reader would leave -wal and -shm beside it.
  make("wal.db",
       "PRAGMA journal_mode = WAL; CREATE TABLE notes (body TEXT);"
       " INSERT INTO notes VALUES ('x')");
  make("fossil.db", "PRAGMA application_id = 252006674; CREATE TABLE blob (rid INTEGER)");
  make("v7.db", "PRAGMA user_version = 7; CREATE TABLE things (x)");
  return out;
}

TEST(StoreHardening, AnotherApplicationsDatabaseIsRefusedByEveryCommandAndLeftAsItWas) {
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudyFile(dir, "s.json", StudyText("foreign", "[0.3, 0.4]"));
  // A real shard, for the merge that would write into a foreign file.
  const auto shard = dir / "shard.sqlite";
  const auto shard_run = RunCommand(
      Sssp("study run " + study.string() + " --db " + shard.string() + " --progress-seconds 0"));
  ASSERT_EQ(shard_run.exit_code, 0) << shard_run.output;
  for (const auto& db : ForeignDatabases(dir)) {
    const FileState before = StateOf(db);
    ASSERT_TRUE(before.companions.empty()) << db;
    const std::string d = db.string();
    const auto merged = dir / ("merged-from-" + db.filename().string());
    for (const std::string& args :
         {"study run " + study.string() + " --db " + d, "study status --db " + d,
          "study case --db " + d + " --study foreign --case 0", "export --db " + d,
          "report --db " + d + " -o " + (dir / "r.html").string(), "sensitivity --db " + d,
          "sensitivity --no-store --db " + d, "trade --db " + d + " --x a --y b --metric m",
          "db merge " + merged.string() + " " + d, "db merge " + d + " " + shard.string()}) {
      const auto result = RunCommand(Sssp(args));
      EXPECT_EQ(result.exit_code, 5) << args << "\n" << result.output;
      EXPECT_TRUE(Contains(result.output, d + ": not an sssp results database")) << args << "\n"
                                                                                 << result.output;
      // A foreign user_version is no sssp's, newer or not.
      EXPECT_FALSE(Contains(result.output, "newer")) << args << "\n" << result.output;
      EXPECT_EQ(StateOf(db), before) << args << ": " << d << " was changed";
    }
    EXPECT_FALSE(std::filesystem::exists(merged)) << merged;
  }
}

TEST(StoreHardening, NewDatabasesCarryTheApplicationIdAndOldOnesOpenAndGainIt) {
  const auto dir = testing::ScratchDir();
  const Study study = ReadText(StudyText("older", "[0.3, 0.4]"));
  const auto fresh = dir / "fresh.sqlite";
  {
    ResultsStore store(fresh);
    ASSERT_NE(store.RegisterStudy(study, Expansion(study), Engine("t")).outcome,
              Registration::kRefused);
  }
  EXPECT_EQ(QueryValue(fresh, "PRAGMA application_id"), std::to_string(kResultsApplicationId));
  EXPECT_EQ(ProbeDatabase(fresh).kind, DatabaseIdentity::Kind::kOurs);

  // sssp 0.2.0 set no application_id and had no writers.pid_start: told by
  // its schema, read as it is, and marked on its first write.
  const auto old = dir / "v020.sqlite";
  std::filesystem::copy_file(fresh, old);
  Execute(old,
          "PRAGMA application_id = 0; PRAGMA user_version = 2;"
          " ALTER TABLE writers DROP COLUMN pid_start;"
          " ALTER TABLE studies DROP COLUMN warm_start; DROP TABLE merged_shards");
  const DatabaseIdentity found = ProbeDatabase(old);
  EXPECT_EQ(found.kind, DatabaseIdentity::Kind::kOurs);
  EXPECT_EQ(found.schema_version, 2);
  EXPECT_FALSE(found.has_application_id);
  {
    const std::unique_ptr<ResultsStore> reader = ResultsStore::OpenReadOnly(old);
    EXPECT_TRUE(reader->Report("older"));
    EXPECT_FALSE(reader->Report("older")->writer_alive);
  }
  EXPECT_EQ(QueryValue(old, "PRAGMA application_id"), "0");
  {
    ResultsStore store(old);
    EXPECT_EQ(store.RegisterStudy(study, Expansion(study), Engine("t")).outcome,
              Registration::kSame);
  }
  EXPECT_EQ(QueryValue(old, "PRAGMA application_id"), std::to_string(kResultsApplicationId));
  EXPECT_EQ(QueryValue(old,
                       "SELECT COUNT(*) FROM pragma_table_info('writers')"
                       " WHERE name = 'pid_start'"),
            "1");

  // sssp 0.1.0's schema 1 (the fixture) still converts, and is marked.
  const auto schema1 = dir / "schema1.sqlite";
  std::filesystem::copy_file(testing::DataFile("store/schema1.sqlite"), schema1);
  EXPECT_EQ(ProbeDatabase(schema1).schema_version, 1);
  { ResultsStore store(schema1); }
  EXPECT_EQ(QueryValue(schema1, "PRAGMA application_id"), std::to_string(kResultsApplicationId));
  EXPECT_EQ(QueryValue(schema1, "PRAGMA user_version"), std::to_string(kResultsSchemaVersion));

  // An empty file, and an SQLite file holding nothing, are new.
  const auto empty = dir / "empty.sqlite";
  std::ofstream{empty};
  const auto blank = dir / "blank.sqlite";
  Execute(blank, "CREATE TABLE t (x); DROP TABLE t");
  for (const auto& db : {empty, blank}) {
    EXPECT_EQ(ProbeDatabase(db).kind, DatabaseIdentity::Kind::kNew) << db;
    ResultsStore store(db);
    EXPECT_NE(store.RegisterStudy(study, Expansion(study), Engine("t")).outcome,
              Registration::kRefused)
        << db;
  }
  // Ours with a newer schema is still "newer", naming its writer.
  const auto newer = dir / "newer.sqlite";
  std::filesystem::copy_file(fresh, newer);
  Execute(newer, "PRAGMA user_version = " + std::to_string(kResultsSchemaVersion + 1));
  try {
    ResultsStore store(newer);
    FAIL() << "a database of a newer schema was opened";
  } catch (const StoreError& e) {
    EXPECT_TRUE(Contains(e.what(), "written by sssp")) << e.what();
    EXPECT_TRUE(Contains(e.what(), "use a newer sssp")) << e.what();
  }
}

TEST(StoreHardening, AMergeOfAShardWhoseDefinitionIsNotJsonEndsInFiveAndLeavesTheOutputAlone) {
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudyFile(dir, "s.json", StudyText("mergejson", "[0.3, 0.4, 0.5]"));
  std::vector<std::filesystem::path> shards;
  for (int i = 1; i <= 2; ++i) {
    shards.push_back(dir / ("shard-" + std::to_string(i) + ".sqlite"));
    const auto run =
        RunCommand(Sssp("study run " + study.string() + " --shard " + std::to_string(i) +
                        "/2 --db " + shards.back().string() + " --progress-seconds 0"));
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  const auto out = dir / "merged.sqlite";
  const auto first = RunCommand(Sssp("db merge " + out.string() + " " + shards[1].string()));
  ASSERT_EQ(first.exit_code, 4) << first.output;  // shard 1's cases are missing
  const FileState out_before = StateOf(out);
  const auto fresh_out = dir / "fresh.sqlite";
  for (const std::string definition :
       {"{\"name\": \"mergejson\", not json", "[1, 2]", "{\"name\": \"mergejson\"}"}) {
    Execute(shards[0], "UPDATE studies SET definition = '" + definition + "'");
    for (const auto& target : {out, fresh_out}) {
      const auto merged = RunCommand(Sssp("db merge " + target.string() + " " + shards[0].string() +
                                          " " + shards[1].string()));
      EXPECT_EQ(merged.exit_code, 5) << definition << "\n" << merged.output;
      EXPECT_TRUE(Contains(merged.output, shards[0].string() + ": study 'mergejson'"))
          << merged.output;
      EXPECT_TRUE(Contains(merged.output, "nothing was merged")) << merged.output;
    }
    EXPECT_EQ(StateOf(out), out_before) << definition;
    EXPECT_FALSE(std::filesystem::exists(fresh_out)) << definition;
  }
}

TEST(StoreHardening, ExtendRefusesAnyChangeButNewLevels) {
  const auto db = testing::ScratchDir() / "x.sqlite";
  ResultsStore store(db);
  // This sssp's version, so that the command line below may extend it too.
  const std::string engine(GetBuildInfo().version);
  const Study stored = ReadText(StudyText("ext", "[0.3, 0.4]"));
  ASSERT_EQ(store.RegisterStudy(stored, Expansion(stored), Engine(engine)).outcome,
            Registration::kNew);
  const std::string more = "[0.3, 0.4, 0.5]";
  struct Change {
    std::string text, named;
  };
  for (const Change& change :
       std::vector<Change>{{StudyText("ext", more, "trajectory.PSIDT(2)", "", "synthesis"),
                            "the mode (stored trajectory, this one synthesis)"},
                           {StudyText("ext", more, "trajectory.PSIDT(3)"),
                            "what variable 'rate' sets (stored trajectory.PSIDT(2), this one "
                            "trajectory.PSIDT(3))"},
                           {StudyText("ext", more, "trajectory.PSIDT(2)",
                                      R"j("budget": {"max_integration_steps": 5000},)j"),
                            "the budget (stored max_integration_steps 2000000"}}) {
    const Study changed = ReadText(change.text);
    const RegisterResult r = store.RegisterStudy(changed, Expansion(changed), Engine(engine, true));
    EXPECT_EQ(r.outcome, Registration::kRefused) << change.named;
    EXPECT_TRUE(Contains(r.message, "--extend adds new levels only")) << r.message;
    EXPECT_TRUE(Contains(r.message, change.named)) << r.message;
  }
  EXPECT_EQ(store.Report("ext")->total, 2);
  EXPECT_EQ(QueryValue(db, "SELECT mode FROM studies"), "trajectory");
  const Study levels = ReadText(StudyText("ext", more));
  const RegisterResult extended =
      store.RegisterStudy(levels, Expansion(levels), Engine(engine, true));
  EXPECT_EQ(extended.outcome, Registration::kExtended) << extended.message;
  EXPECT_EQ(extended.added_cases, 1);

  // From the command line: exit 2, as the other --extend refusals.
  const auto dir = db.parent_path();
  const auto budget = WriteStudyFile(dir, "b.json",
                                     StudyText("ext", "[0.3, 0.4, 0.5, 0.6]", "trajectory.PSIDT(2)",
                                               R"j("budget": {"max_rhs_evaluations": 99},)j"));
  const auto refused =
      RunCommand(Sssp("study run " + budget.string() + " --db " + db.string() + " --extend"));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_TRUE(Contains(refused.output, "the budget")) << refused.output;
}

// A writer row as a kill -9 leaves it once its pid belongs to another
// process: the cases it claimed are taken over by the next run.
TEST(StoreHardening, ALeaseHeldByAReusedPidIsTakenOver) {
  const std::optional<std::int64_t> own_start = []() -> std::optional<std::int64_t> {
    std::ifstream stat("/proc/self/stat");
    std::string text;
    std::getline(stat, text);
    std::istringstream fields(text.substr(text.rfind(')') + 1));
    std::string field;
    for (int number = 3; fields >> field; ++number) {
      if (number == 22) return std::stoll(field);
    }
    return std::nullopt;
  }();
  ASSERT_TRUE(own_start) << "no /proc/self/stat";
  struct Planted {
    const char* what;
    std::string pid_start;  ///< SQL
    double heartbeat_age_s;
    bool alive;
  };
  for (const Planted& planted : std::vector<Planted>{
           {"a live pid, no start time, no heartbeat for an hour", "NULL", 3600.0, false},
           {"a live pid that started at another time", std::to_string(*own_start + 4321), 0.0,
            false},
           {"this very writer, beating", std::to_string(*own_start), 0.0, true}}) {
    SCOPED_TRACE(planted.what);
    const auto db = testing::ScratchDir() / "lease.sqlite";
    const Study study = ReadText(StudyText("lease", "[0.3, 0.4, 0.5]"));
    ResultsStore store(db);
    const RegisterResult r = store.RegisterStudy(study, Expansion(study), Engine("t"));
    const std::int64_t dead = store.StartRun(r.study_id, CurrentProvenance(1, 1));
    ASSERT_EQ(store.lease().ClaimPending(r.study_id, dead, -1, 100).size(), 3u);
    // The test's own pid: alive for as long as the test runs, and no sssp writer.
    const double heartbeat =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count() -
        planted.heartbeat_age_s;
    store.connection().Exec("UPDATE writers SET pid = " + std::to_string(getpid()) +
                            ", pid_start = " + planted.pid_start +
                            ", heartbeat_s = " + std::to_string(heartbeat) +
                            " WHERE writer_id = " + std::to_string(dead));
    EXPECT_EQ(store.lease().OtherWriterAlive(r.study_id, dead + 1), planted.alive);
    EXPECT_EQ(store.Report("lease")->status, planted.alive ? "running" : "interrupted");
    if (planted.alive) continue;
    RunOptions options;
    options.threads = 1;
    options.evaluator = Converged;
    const StudyRunOutcome run = RunStudyInStore(study, store, Engine("t"), options);
    EXPECT_EQ(run.summary.evaluated, 3);
    EXPECT_TRUE(run.complete);
    EXPECT_EQ(store.Report("lease")->status, "complete");
    EXPECT_EQ(store.Report("lease")->pending, 0);
  }
}

TEST(StoreHardening, RerunOnTheSameEngineSaysItEvaluatesNothingAgain) {
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudyFile(dir, "s.json", StudyText("rerun", "[0.3, 0.4]"));
  const auto db = dir / "r.sqlite";
  const std::string run =
      "study run " + study.string() + " --db " + db.string() + " --progress-seconds 0";
  ASSERT_EQ(RunCommand(Sssp(run)).exit_code, 0);
  const auto again = RunCommand(Sssp(run + " --rerun"));
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(Contains(again.output,
                       "note: --rerun: every stored case of study 'rerun' was "
                       "evaluated by this engine already"))
      << again.output;
  EXPECT_TRUE(Contains(again.output, "2 already stored, 0 to run")) << again.output;
}

// "done/total" of every progress line.
std::vector<std::pair<std::int64_t, std::int64_t>> ProgressCounts(const std::string& text) {
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  const std::regex line(R"(progress: (\d+)/(\d+) cases)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line); it != std::sregex_iterator();
       ++it)
    out.emplace_back(std::stoll((*it)[1]), std::stoll((*it)[2]));
  return out;
}

TEST(StoreHardening, TheProgressCountsCasesAnExtendAddsWhileARunGoes) {
  const auto db = testing::ScratchDir() / "p.sqlite";
  const Study study = ReadText(StudyText("progress", "[0.30, 0.31, 0.32, 0.33]"));
  const Study extended =
      ReadText(StudyText("progress", "[0.30, 0.31, 0.32, 0.33, 0.34, 0.35, 0.36, 0.37]"));
  std::ostringstream progress;
  RunOptions options;
  options.threads = 1;
  options.progress = &progress;
  options.progress_seconds = 1e-9;  // a line after every batch the writer takes
  std::once_flag extend_once;
  RegisterResult extension;
  options.evaluator = [&](const model::CaseInput& input, const synthesis::CaseBudget& budget,
                          synthesis::EvaluationMode mode) {
    // Another process extends the study while this run evaluates its first case.
    std::call_once(extend_once, [&] {
      ResultsStore other(db);
      extension = other.RegisterStudy(extended, Expansion(extended), Engine("t", true));
    });
    return Converged(input, budget, mode);
  };
  ResultsStore store(db);
  const StudyRunOutcome run = RunStudyInStore(study, store, Engine("t"), options);
  ASSERT_EQ(extension.outcome, Registration::kExtended) << extension.message;
  EXPECT_EQ(run.to_run, 4);
  EXPECT_EQ(run.summary.evaluated, 8);  // the run took the new cases too
  const auto counts = ProgressCounts(progress.str());
  ASSERT_FALSE(counts.empty()) << progress.str();
  for (const auto& [done, total] : counts) {
    EXPECT_LE(done, total) << progress.str();
    EXPECT_TRUE(total == 4 || total == 8) << progress.str();
  }
  EXPECT_EQ(counts.back(), std::make_pair(std::int64_t{8}, std::int64_t{8})) << progress.str();

  // The total is asked for only when a line is printed, and grows the line's denominator.
  std::ostringstream line;
  RunOptions shown;
  shown.progress = &line;
  std::int64_t now = 4;
  ProgressLine progress_line(shown, 4, [&] { return now; });
  now = 10;
  progress_line.Update(6, 1, true);
  EXPECT_TRUE(Contains(line.str(), "progress: 6/10 cases, 1 failed")) << line.str();
}

}  // namespace
}  // namespace sssp::sweep
