// The results store at scale (scripts/bench prints its figures): a grid study
// of N cases of the baseline vehicle with a no-op evaluator (every case
// returns the baseline's metrics, GLOW moved by the case's payload), so that
// what is measured is the store, not the engine:
//   registration (expansion, identities, inserts), the runner end to end on
//   two threads, the writer alone (Write and Commit in batches), bytes per
//   case on disk, the queries of docs/sweep.md, and peak RSS.
// Each figure comes with its baseline from the same run: the writer against
// bare SQLite inserting rows of as many REAL columns in the same batches; a
// query against a COUNT(*) over the same table.
// Usage: store_benchmark N DB [threads]; prints one JSON object.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "sweep/runner/study_runner.h"
#include "sweep/store/results_store.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace sssp::sweep;

double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double PeakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

double QuerySeconds(ResultsStore& store, const std::string& sql) {
  const Clock::time_point t = Clock::now();
  Statement select(store.connection(), sql);
  double sink = 0;
  while (select.Step()) sink += select.Double(0);
  if (sink == -1.2345) std::cerr << "";  // keeps the read
  return Since(t);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: store_benchmark N DB [threads]\n";
    return 1;
  }
  const long n = std::stol(argv[1]);
  const std::filesystem::path db = argv[2];
  const int threads = argc > 3 ? std::stoi(argv[3]) : 2;
  const long side = std::max(1L, static_cast<long>(std::ceil(std::sqrt(static_cast<double>(n)))));
  const long second = (n + side - 1) / side;
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db.string() + suffix);

  const std::string text = R"j({"name": "store_bench", "base": "decks/baseline-25klb.deck",
      "mode": "synthesis", "variables": [
      {"name": "payload_lb", "parameter": "orbiter.C(103)",
       "range": {"from": 15000, "to": 45000, "count": )j" +
                           std::to_string(side) + R"j(}},
      {"name": "liftoff_tw", "parameter": "booster.CTHRST",
       "range": {"from": 1.2, "to": 1.4, "count": )j" +
                           std::to_string(second) + R"j(}}],
      "design": {"type": "grid"}})j";
  const Study study =
      ReadStudy(text, std::filesystem::path(SSSP_SOURCE_DIR) / "studies" / "store-bench.json");
  const sssp::synthesis::CaseResult base =
      sssp::synthesis::EvaluateCase(study.base, study.budget, study.mode);

  RunOptions options;
  options.threads = threads;
  options.mode = study.mode;
  options.evaluator = [&base](const sssp::model::CaseInput& input,
                              const sssp::synthesis::CaseBudget&, sssp::synthesis::EvaluationMode) {
    sssp::synthesis::CaseResult r = base;
    const double payload = input.orbiter.Get("C", {103});
    for (auto& m : r.metrics) {
      if (m.name == "glow_lb") m.value += 100.0 * payload + input.booster.Get("CTHRST");
    }
    return r;
  };

  ResultsStore store(db);
  RegisterOptions registration;
  registration.engine_version = "bench";
  Clock::time_point t = Clock::now();
  const RegisterResult registered = store.RegisterStudy(study, Expansion(study), registration);
  const double register_s = Since(t);
  const double rss_registered = PeakRssMb();
  // A copy of the registered database for the writer alone (below).
  store.connection().Exec("PRAGMA wal_checkpoint(TRUNCATE)");
  const std::filesystem::path writer_copy = db.string() + ".writer";
  for (const char* suffix : {"", "-wal", "-shm"})
    std::filesystem::remove(writer_copy.string() + suffix);
  std::filesystem::copy_file(db, writer_copy);

  const std::int64_t writer_id = store.StartRun(registered.study_id, CurrentProvenance(threads, 1));
  StoredCaseFeed feed(db, registered.study_id);
  t = Clock::now();
  RunSummary run;
  {
    CaseWriter sink(store.connection(), registered.study_id, writer_id);
    run = RunCases(feed, study.base, sink, options);
  }
  const double run_s = Since(t);
  store.FinishRun(registered.study_id, writer_id, true);
  const double rss_run = PeakRssMb();

  // Bytes per case: the file after a checkpoint, over the cases.
  store.connection().Exec("PRAGMA wal_checkpoint(TRUNCATE)");
  const double bytes_per_case = static_cast<double>(std::filesystem::file_size(db)) /
                                static_cast<double>(registered.total_cases);

  // Queries (docs/sweep.md), each beside a COUNT(*) over the same table.
  const double count_s = QuerySeconds(store, "SELECT COUNT(*) FROM study_store_bench");
  const double avg_s = QuerySeconds(store, "SELECT avg(glow_lb) FROM study_store_bench");
  const double where_s = QuerySeconds(
      store, "SELECT COUNT(*) FROM study_store_bench WHERE glow_lb > (SELECT avg(glow_lb) FROM"
             " study_store_bench)");
  const double order_s = QuerySeconds(
      store, "SELECT glow_lb FROM study_store_bench ORDER BY glow_lb DESC LIMIT 100");

  // The writer alone, on the copy taken right after registration (so that it
  // writes into pending rows as a first run does): every case once, in
  // transactions of RunOptions::commit_every outcomes, from one thread; beside
  // it bare SQLite inserting rows as wide.
  const std::optional<StudyInfo> info = store.Info("store_bench");
  double writer_s = 0;
  std::vector<std::pair<std::int64_t, std::string>> keys;
  {
    ResultsStore fresh(writer_copy);
    // In case_index order, as the runner writes them (the pending cursor walks
    // the table in that order): SQLite would otherwise read identities from
    // their index, in hash order, and the writes would land on random pages.
    Statement identities(fresh.connection(), "SELECT case_index, identity FROM " +
                                                 QuotedIdentifier(info->table) +
                                                 " ORDER BY case_index");
    while (identities.Step()) keys.emplace_back(identities.Int(0), identities.Text(1));
    CaseOutcome outcome;
    outcome.result = base;
    const std::int64_t fresh_writer = fresh.StartRun(registered.study_id, CurrentProvenance(1, 1));
    const auto batch = static_cast<size_t>(options.commit_every);
    CaseWriter writer(fresh.connection(), registered.study_id, fresh_writer);
    t = Clock::now();
    for (size_t i = 0; i < keys.size(); ++i) {
      outcome.case_index = keys[i].first;
      outcome.identity = keys[i].second;
      writer.Write(outcome);
      if (i % batch == batch - 1 || i + 1 == keys.size()) writer.Commit();
    }
    writer_s = Since(t);
    if (writer.committed_cases() != static_cast<std::int64_t>(keys.size())) {
      std::cerr << "store_benchmark: the writer stored " << writer.committed_cases() << " of "
                << keys.size() << " cases\n";
      return 1;
    }
  }
  for (const char* suffix : {"", "-wal", "-shm"})
    std::filesystem::remove(writer_copy.string() + suffix);

  const int columns = 12 + static_cast<int>(base.metrics.size());
  std::string create = "CREATE TABLE bare (id INTEGER PRIMARY KEY";
  std::string insert = "INSERT INTO bare VALUES (?1";
  for (int c = 1; c < columns; ++c) {
    create += ", c" + std::to_string(c) + " REAL";
    insert += ", ?" + std::to_string(c + 1);
  }
  store.connection().Exec(create + ")");
  t = Clock::now();
  {
    const auto batch = static_cast<size_t>(options.commit_every);
    Statement bare(store.connection(), insert + ")");
    for (size_t i = 0; i < keys.size(); ++i) {
      if (i % batch == 0) store.connection().Exec("BEGIN IMMEDIATE");
      bare.Bind(1, static_cast<std::int64_t>(i));
      for (int c = 1; c < columns; ++c) bare.Bind(c + 1, 1.0 * c + static_cast<double>(i));
      bare.Run();
      if (i % batch == batch - 1 || i + 1 == keys.size()) store.connection().Exec("COMMIT");
    }
  }
  const double bare_s = Since(t);

  const double cases = static_cast<double>(registered.total_cases);
  std::printf(
      "{\"cases\": %.0f, \"register_s\": %.3f, \"register_cases_per_s\": %.1f,"
      " \"run_s\": %.3f, \"run_cases_per_s\": %.1f, \"run_evaluated\": %lld,"
      " \"writer_cases_per_s\": %.1f, \"bare_sqlite_rows_per_s\": %.1f,"
      " \"bytes_per_case\": %.1f, \"count_s\": %.4f, \"avg_s\": %.4f, \"where_s\": %.4f,"
      " \"order_s\": %.4f, \"peak_rss_registered_mb\": %.1f, \"peak_rss_run_mb\": %.1f,"
      " \"metrics\": %zu, \"threads\": %d}\n",
      cases, register_s, cases / register_s, run_s, static_cast<double>(run.evaluated) / run_s,
      static_cast<long long>(run.evaluated), cases / writer_s, cases / bare_s, bytes_per_case,
      count_s, avg_s, where_s, order_s, rss_registered, rss_run, base.metrics.size(), threads);
  return run.evaluated == registered.total_cases ? 0 : 1;
}
