#include "sweep/store/merge.h"

#include <algorithm>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "sweep/store/case_status.h"
#include "sweep/store/case_writer.h"
#include "sweep/store/results_store.h"
#include "sweep/store/schema_migration.h"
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

// The study of a shard's database, which holds one; or the study named
// `name` of a database (which may hold others).
Input Open(const std::filesystem::path& path, const std::string* name = nullptr) {
  if (!std::filesystem::is_regular_file(path))
    throw MergeRefused(path.string() + ": no such database");
  Input in;
  in.path = path;
  in.store = ResultsStore::OpenReadOnly(path);
  const std::vector<std::string> names = in.store->StudyNames();
  if (name == nullptr && names.size() != 1) {
    throw MergeRefused(path.string() + ": holds " + std::to_string(names.size()) +
                       " studies; a shard database holds one");
  }
  if (name != nullptr && std::find(names.begin(), names.end(), *name) == names.end())
    throw MergeRefused(path.string() + ": holds no study " + *name);
  const std::string& study = name != nullptr ? *name : names[0];
  in.info = *in.store->Info(study);
  in.report = *in.store->Report(study);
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

// An optimize study's evaluations (role optimizer, docs/optimize.md) are rows
// the optimizer inserted as it asked for them, not the expansion's: OUT gets
// each finished one once per identity, under the lowest case_index (so the
// lowest start and iteration) that any input or OUT holds it at, which is
// where one unsharded run stores it. Their results follow with CopyFinished.
struct OptimizerRow {
  std::int64_t case_index = 0;
  std::string identity;
  std::optional<std::string> inputs;
  std::int64_t start = 0, iteration = 0;
  std::vector<std::optional<double>> values;  ///< the study's variables
};

// The finished evaluations of `in`, appended to `rows`.
void ReadOptimizerRows(Input& in, std::vector<OptimizerRow>* rows) {
  Connection& db = in.store->connection();
  if (!HasColumn(db, in.info.table, "optimizer_start")) return;  // nothing evaluated yet
  std::string sql = "SELECT case_index, identity, inputs, optimizer_start, optimizer_iteration";
  for (const std::string& v : in.info.variables) sql += ", " + QuotedIdentifier(v);
  sql += " FROM " + QuotedIdentifier(in.info.table) + " WHERE role = ?1 AND status != ?2";
  Statement select(db, sql);
  select.Bind(1, RoleText(CaseRole::kOptimizer)).Bind(2, StatusText(CaseStatus::kPending));
  while (select.Step()) {
    OptimizerRow row;
    row.case_index = select.Int(0);
    row.identity = select.Text(1);
    if (!select.IsNull(2)) row.inputs = select.Text(2);
    row.start = select.Int(3);
    row.iteration = select.Int(4);
    for (size_t k = 0; k < in.info.variables.size(); ++k) {
      const int column = static_cast<int>(5 + k);
      row.values.push_back(select.IsNull(column) ? std::nullopt
                                                 : std::optional<double>(select.Double(column)));
    }
    rows->push_back(std::move(row));
  }
}

// Inserts (pending) each row whose identity OUT lacks, the lowest case_index
// first; moves a row OUT holds at a higher case_index down to the lower one.
void PlaceOptimizerRows(Connection& db, const StudyInfo& info, std::vector<OptimizerRow> rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const OptimizerRow& a, const OptimizerRow& b) {
    return a.case_index < b.case_index;
  });
  std::map<std::string, std::int64_t> held;  // identity -> case_index in OUT
  Statement stored(db, "SELECT identity, case_index FROM " + QuotedIdentifier(info.table));
  while (stored.Step()) held.emplace(stored.Text(0), stored.Int(1));
  Statement insert(db, InsertCaseRowSql(info.table,
                                        {"case_index", "identity", "role", "inputs",
                                         "optimizer_start", "optimizer_iteration"},
                                        info.variables));
  Statement move(db, "UPDATE OR IGNORE " + QuotedIdentifier(info.table) +
                         " SET case_index = ?2, optimizer_start = ?3, optimizer_iteration = ?4"
                         " WHERE identity = ?1");
  Transaction transaction(db);
  for (const OptimizerRow& row : rows) {
    const auto it = held.find(row.identity);
    if (it != held.end()) {
      if (it->second <= row.case_index) continue;
      move.Bind(1, row.identity).Bind(2, row.case_index).Bind(3, row.start);
      move.Bind(4, row.iteration).Run();
      if (db.Changes() > 0) it->second = row.case_index;
      continue;
    }
    insert.Bind(1, row.case_index).Bind(2, row.identity);
    insert.Bind(3, RoleText(CaseRole::kOptimizer));
    if (row.inputs)
      insert.Bind(4, *row.inputs);
    else
      insert.BindNull(4);
    insert.Bind(5, row.start).Bind(6, row.iteration);
    for (size_t k = 0; k < row.values.size(); ++k)
      insert.Bind(static_cast<int>(7 + k), row.values[k]);
    insert.Run();
    if (db.Changes() > 0) held.emplace(row.identity, row.case_index);
  }
  transaction.Commit();
}

// Gives OUT's study the optimizer's columns and a pending row for each
// evaluation of `inputs` it lacks (PlaceOptimizerRows); CopyFinished then
// writes their results.
void PlaceOptimizerEvaluations(ResultsStore& out, const std::string& study,
                               std::vector<Input>& inputs) {
  EnsureOptimizerColumns(out.connection(), out.Info(study)->table);
  std::vector<OptimizerRow> rows;
  for (Input& in : inputs) ReadOptimizerRows(in, &rows);
  PlaceOptimizerRows(out.connection(), *out.Info(study), std::move(rows));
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

// An optimize study is complete only when a run of the merged study has
// stored its optimum: until then it reads as interrupted (rerun to finish).
void RecordMerge(ResultsStore& out, std::int64_t study_id, const std::vector<MergedSource>& sources,
                 bool optimize) {
  Connection& db = out.connection();
  Transaction transaction(db);
  RecordSources(db, study_id, sources);
  const bool complete = !optimize && out.lease().PendingCount(study_id) == 0;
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

// The shard count of the inputs, and the shards of it no input is.
void FindAbsentShards(const std::vector<Input>& inputs, MergeResult* result) {
  std::set<int> present;
  for (const Input& in : inputs) {
    if (in.info.shard.count == 1) continue;
    if (!result->shard_count) result->shard_count = in.info.shard.count;
    if (*result->shard_count == in.info.shard.count) present.insert(in.info.shard.index);
  }
  if (result->shard_count) {
    for (int i = 1; i <= *result->shard_count; ++i) {
      if (!present.count(i)) result->absent_shards.push_back(i);
    }
  }
}

// An optimize study's shards may be merged one at a time: a shard an
// earlier merge into OUT recorded (merged_shards) is not absent.
void ForgetMergedShards(Connection& db, std::int64_t study_id, MergeResult* result) {
  if (!result->shard_count) return;
  Statement merged(db,
                   "SELECT DISTINCT shard_index FROM merged_shards WHERE study_id = ?1 AND"
                   " shard_count = ?2");
  merged.Bind(1, study_id).Bind(2, *result->shard_count);
  std::set<int> present;
  while (merged.Step()) present.insert(static_cast<int>(merged.Int(0)));
  std::erase_if(result->absent_shards, [&](int shard) { return present.count(shard) > 0; });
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

  result.optimize = study.design.type == DesignType::kOptimize;
  if (result.optimize) PlaceOptimizerEvaluations(out, study.name, inputs);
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
  RecordMerge(out, registered.study_id, sources, result.optimize);

  const std::optional<StudyReport> after = out.Report(study.name);
  if (result.optimize) result.total = after->converged + after->failed;
  result.failed = after->failed;
  result.already = after->converged + after->failed - result.copied;
  for (std::int64_t after_index = -1;;) {
    const std::vector<PendingCase> piece =
        out.lease().PendingCases(registered.study_id, after_index, 4096);
    if (piece.empty()) break;
    for (const PendingCase& c : piece) result.missing.push_back(c.case_index);
    after_index = piece.back().case_index;
  }
  FindAbsentShards(inputs, &result);
  if (result.optimize) ForgetMergedShards(out.connection(), registered.study_id, &result);
  return result;
}

std::int64_t MergeOptimizerEvaluations(ResultsStore& out, const std::string& study,
                                       const std::vector<std::filesystem::path>& sources) {
  const std::optional<StudyInfo> info = out.Info(study);
  if (!info) throw MergeRefused(out.connection().path().string() + ": holds no study " + study);
  std::vector<Input> inputs;
  for (const auto& path : sources) inputs.push_back(Open(path, &study));
  PlaceOptimizerEvaluations(out, study, inputs);
  CaseWriter writer(out.connection(), info->study_id);
  std::int64_t copied = 0;
  for (Input& in : inputs) copied += CopyFinished(in, writer);
  return copied;
}

}  // namespace sssp::sweep
