#include "sweep/store/merge.h"

#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "sweep/store/case_status.h"
#include "sweep/store/case_writer.h"
#include "sweep/store/results_store.h"
#include "sweep/store/sqlite.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"

namespace sssp::sweep {
namespace {

// What identifies a shard's study: two inputs merge only when these agree.
struct ShardStudyIdentity {
  std::string study, digest, engine_version;
  bool operator<(const ShardStudyIdentity& o) const {
    return std::tie(study, digest, engine_version) < std::tie(o.study, o.digest, o.engine_version);
  }
  bool operator==(const ShardStudyIdentity& o) const = default;
  std::string Describe() const {
    return "study " + study + " (digest " + digest + ", engine sssp " + engine_version + ")";
  }
};

struct Input {
  std::filesystem::path path;
  std::unique_ptr<ResultsStore> store;
  StudyInfo info;
  StudyReport report;
  ShardStudyIdentity identity;
};

Input Open(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw MergeRefused(path.string() + ": no such database");
  Input in;
  in.path = path;
  in.store = ResultsStore::OpenReadOnly(path);
  const std::vector<std::string> names = in.store->StudyNames();
  if (names.size() != 1) {
    throw MergeRefused(path.string() + ": holds " + std::to_string(names.size()) +
                       " studies; a shard database holds one");
  }
  in.info = *in.store->Info(names[0]);
  in.report = *in.store->Report(names[0]);
  in.identity = {in.report.name, in.report.digest, in.report.engine_version};
  return in;
}

// Every input must hold the study most of them hold; the others are named.
void CheckSameStudy(const std::vector<Input>& inputs) {
  std::map<ShardStudyIdentity, int> votes;
  for (const Input& in : inputs) ++votes[in.identity];
  if (votes.size() == 1) return;
  const ShardStudyIdentity* common = &inputs.front().identity;
  for (const auto& [identity, n] : votes) {
    if (n > votes.at(*common)) common = &identity;
  }
  std::string odd, holder;
  for (const Input& in : inputs) {
    if (!(in.identity == *common)) {
      odd += (odd.empty() ? "" : "; ") + in.path.string() + " holds " + in.identity.Describe();
    } else if (holder.empty()) {
      holder = in.path.string();
    }
  }
  throw MergeRefused(odd + ", not " + common->Describe() + " as " + holder +
                     (votes.at(*common) > 1 ? " and the others do" : " does") +
                     ": every shard must be the same study evaluated by the same engine version;"
                     " nothing was merged");
}

// The study as its shards stored it: the definition with its base case inline.
Study StoredStudy(const Input& in) {
  return ReadStoredStudy(in.info.name, in.info.definition, in.info.base_input, in.path);
}

// Writes the finished cases of `in` that are pending in `out`; returns how many.
std::int64_t CopyFinished(Input& in, CaseSink& out) {
  std::string sql =
      "SELECT case_index, identity, status, COALESCE(failure_code, ''),"
      " COALESCE(failure_message, ''), iterations, rhs_evaluations, integration_steps, wall_s,"
      " COALESCE(notes, '')";
  for (const auto& [metric, column] : in.info.metric_columns)
    sql += ", " + QuotedIdentifier(column);
  sql += " FROM " + QuotedIdentifier(in.info.table) + " WHERE status != ?1 ORDER BY case_index";
  Statement select(in.store->connection(), sql);
  select.Bind(1, StatusText(CaseStatus::kPending));
  constexpr int kBatch = 1000;
  const std::int64_t before = out.committed_cases();
  int in_batch = 0;
  while (select.Step()) {
    CaseOutcome o;
    o.case_index = select.Int(0);
    o.identity = select.Text(1);
    if (ParseStatus(select.Text(2)) != CaseStatus::kConverged) {
      o.result.failure_code = select.Text(3);
      o.result.message = select.Text(4);
    }
    o.result.iterations = static_cast<int>(select.Int(5));
    o.result.rhs_evaluations = select.Int(6);
    o.result.integration_steps = select.Int(7);
    o.wall_s = select.Double(8);
    // The notes are stored one per line.
    const std::string notes = select.Text(9);
    for (size_t at = 0; at < notes.size();) {
      size_t next = notes.find('\n', at);
      if (next == std::string::npos) next = notes.size();
      o.result.notes.push_back(notes.substr(at, next - at));
      at = next + 1;
    }
    // Every metric column; a NULL (a non-finite number) as NaN, which is
    // stored as NULL again: the merged table has a one-machine run's columns.
    for (size_t k = 0; k < in.info.metric_columns.size(); ++k) {
      const int column = static_cast<int>(10 + k);
      o.result.metrics.push_back({in.info.metric_columns[k].first,
                                  select.IsNull(column) ? std::numeric_limits<double>::quiet_NaN()
                                                        : select.Double(column)});
    }
    out.Write(o);
    if (++in_batch == kBatch) {
      out.Commit();
      in_batch = 0;
    }
  }
  if (in_batch > 0) out.Commit();
  return out.committed_cases() - before;
}

// A merge has written the study: records its sources (merged_shards, one
// row per source, replaced on a later merge), sets the study's provenance
// to the first source's and its status to complete when no case is pending.
struct MergedSource {
  std::string source;
  Shard shard;  ///< {1, 1}: a whole-study database
  std::int64_t cases = 0, copied = 0;
  StudyReport report;  ///< the source's study, for its provenance
};

void RecordSources(Connection& db, std::int64_t study_id,
                   const std::vector<MergedSource>& sources) {
  Statement row(db,
                "INSERT OR REPLACE INTO merged_shards (study_id, source, shard_index,"
                " shard_count, cases, copied, engine_version, sssp_commit, build_type, compiler,"
                " host, threads, ranks, started, finished) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7,"
                " ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15)");
  for (const MergedSource& m : sources) {
    const StudyReport& r = m.report;
    row.Bind(1, study_id).Bind(2, m.source);
    if (m.shard.count > 1)
      row.Bind(3, m.shard.index).Bind(4, m.shard.count);
    else
      row.BindNull(3).BindNull(4);
    row.Bind(5, m.cases)
        .Bind(6, m.copied)
        .Bind(7, r.engine_version)
        .Bind(8, r.sssp_commit)
        .Bind(9, r.build_type)
        .Bind(10, r.compiler)
        .Bind(11, r.host)
        .Bind(12, r.threads)
        .Bind(13, r.ranks)
        .Bind(14, r.started)
        .Bind(15, r.finished)
        .Run();
  }
}

void RecordMerge(ResultsStore& out, std::int64_t study_id,
                 const std::vector<MergedSource>& sources) {
  Connection& db = out.connection();
  Transaction transaction(db);
  RecordSources(db, study_id, sources);
  const bool complete = out.lease().PendingCount(study_id) == 0;
  Statement update(db, std::string("UPDATE studies SET status = ?2, sssp_version = ?3,"
                                   " sssp_commit = ?4, build_type = ?5, compiler = ?6,"
                                   " host = ?7, threads = ?8, ranks = ?9, started = ?10,"
                                   " finished = ?11, updated = ") +
                           kSqlNow + " WHERE study_id = ?1");
  const StudyReport& first = sources.front().report;
  update.Bind(1, study_id)
      .Bind(2, std::string_view(complete ? "complete" : "interrupted"))
      .Bind(3, first.engine_version)
      .Bind(4, first.sssp_commit)
      .Bind(5, first.build_type)
      .Bind(6, first.compiler)
      .Bind(7, first.host)
      .Bind(8, first.threads)
      .Bind(9, first.ranks)
      .Bind(10, first.started)
      .Bind(11, first.finished)
      .Run();
  transaction.Commit();
}

}  // namespace

MergeResult MergeShards(const std::filesystem::path& out_path,
                        const std::vector<std::filesystem::path>& paths) {
  if (paths.empty()) throw MergeRefused("no shard databases to merge");
  std::vector<Input> inputs;
  for (const auto& path : paths) {
    if (std::filesystem::exists(out_path) && std::filesystem::equivalent(path, out_path))
      throw MergeRefused(path.string() + ": is the output database itself");
    inputs.push_back(Open(path));
  }
  CheckSameStudy(inputs);

  MergeResult result;
  result.study = inputs.front().identity.study;
  Study study;
  try {
    study = StoredStudy(inputs.front());
  } catch (const StoreError& e) {
    throw StoreError(std::string(e.what()) + "; nothing was merged");
  }
  const Expansion expansion(study);
  ResultsStore out(out_path);
  RegisterOptions options;
  options.engine_version = inputs.front().identity.engine_version;
  const RegisterResult registered = out.RegisterStudy(study, expansion, options);
  if (registered.outcome == Registration::kRefused)
    throw MergeRefused(out_path.string() + ": " + registered.message);
  const std::optional<StudyReport> before = out.Report(study.name);
  if (before->digest != inputs.front().identity.digest) {
    throw MergeRefused(out_path.string() + ": the study read back from " +
                       inputs.front().path.string() + " has digest " + before->digest +
                       ", not the stored " + inputs.front().identity.digest);
  }
  result.total = before->total;

  std::vector<MergedSource> sources;
  CaseWriter writer(out.connection(), registered.study_id);
  for (Input& in : inputs) {
    MergedSource source;
    source.source = in.path.string();
    source.shard = in.info.shard;
    source.cases = in.report.converged + in.report.failed;
    source.copied = CopyFinished(in, writer);
    source.report = in.report;
    result.copied += source.copied;
    sources.push_back(std::move(source));
  }
  RecordMerge(out, registered.study_id, sources);

  const std::optional<StudyReport> after = out.Report(study.name);
  result.failed = after->failed;
  result.already = after->converged + after->failed - result.copied;
  for (std::int64_t after_index = -1;;) {
    const std::vector<PendingCase> piece =
        out.lease().PendingCases(registered.study_id, after_index, 4096);
    if (piece.empty()) break;
    for (const PendingCase& c : piece) result.missing.push_back(c.case_index);
    after_index = piece.back().case_index;
  }
  std::set<int> present;
  for (const Input& in : inputs) {
    if (in.info.shard.count == 1) continue;
    if (!result.shard_count) result.shard_count = in.info.shard.count;
    if (*result.shard_count == in.info.shard.count) present.insert(in.info.shard.index);
  }
  if (result.shard_count) {
    for (int i = 1; i <= *result.shard_count; ++i) {
      if (!present.count(i)) result.absent_shards.push_back(i);
    }
  }
  return result;
}

}  // namespace sssp::sweep
