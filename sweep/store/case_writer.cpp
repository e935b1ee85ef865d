#include "sweep/store/case_writer.h"

#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "sweep/store/schema_migration.h"

namespace sssp::sweep {

struct CaseWriter::Columns {
  std::string table;
  std::set<std::string> taken;                       ///< lower-case column names in use
  std::unordered_map<std::string, int> metric_slot;  ///< metric -> position
  std::vector<std::string> metric_columns;           ///< by position
  std::vector<std::string> metric_names;             ///< the metric, by position
  /// The position of the last result's metric i (the engine gives its metrics
  /// in one order, so a case is placed by one name comparison a metric).
  std::vector<int> last_positions;
  std::unique_ptr<Statement> update;          ///< names every metric column
  std::vector<std::optional<double>> values;  ///< scratch, by position
  std::string notes;  ///< scratch: the row's notes joined by newlines, bound uncopied
};

CaseWriter::CaseWriter(Connection& db, std::int64_t study_id, std::int64_t writer_id)
    : db_(db), registry_(db), lease_(db), study_id_(study_id), writer_id_(writer_id) {}

CaseWriter::~CaseWriter() {
  batch_.reset();
  columns_.reset();
}

CaseWriter::Columns& CaseWriter::StudyColumns() {
  if (columns_) return *columns_;
  const std::optional<StudyInfo> info = registry_.InfoById(study_id_);
  if (!info)
    throw StoreError(db_.path().string() + ": no study with id " + std::to_string(study_id_));
  auto c = std::make_unique<Columns>();
  c->table = info->table;
  for (const std::string& fixed : StudyTableFixedColumns()) c->taken.insert(fixed);
  for (const std::string& v : info->variables) c->taken.insert(LowerAscii(v));
  for (const auto& [metric, column] : info->metric_columns) {
    c->metric_slot.emplace(metric, static_cast<int>(c->metric_columns.size()));
    c->metric_columns.push_back(column);
    c->metric_names.push_back(metric);
    c->taken.insert(LowerAscii(column));
  }
  columns_ = std::move(c);
  return *columns_;
}

void CaseWriter::AddMetricColumn(const std::string& metric) {
  Columns& c = *columns_;
  const std::string column = MetricColumnName(metric, c.taken);
  registry_.AddMetricColumn(c.table, static_cast<std::int64_t>(c.metric_columns.size()), metric,
                            column);
  c.taken.insert(LowerAscii(column));
  c.metric_slot.emplace(metric, static_cast<int>(c.metric_columns.size()));
  c.metric_columns.push_back(column);
  c.metric_names.push_back(metric);
  c.update.reset();  // the statement names every metric column
}

void CaseWriter::PlaceMetrics(const synthesis::CaseResult& r) {
  Columns& c = StudyColumns();
  c.last_positions.resize(r.metrics.size(), -1);
  for (size_t i = 0; i < r.metrics.size(); ++i) {
    const std::string& name = r.metrics[i].name;
    int& position = c.last_positions[i];
    if (position >= 0 && c.metric_names[static_cast<size_t>(position)] == name) continue;
    auto it = c.metric_slot.find(name);
    if (it == c.metric_slot.end()) {
      AddMetricColumn(name);
      it = c.metric_slot.find(name);
    }
    position = it->second;
  }
}

Statement& CaseWriter::Update() {
  Columns& c = *columns_;
  if (!c.update) {
    std::string sql = "UPDATE " + QuotedIdentifier(c.table) +
                      " SET status = ?3, failure_code = ?4, failure_message = ?5,"
                      " iterations = ?6, rhs_evaluations = ?7, integration_steps = ?8,"
                      " wall_s = ?9, notes = ?10, claim = NULL";
    const int first_metric = 12;
    for (size_t i = 0; i < c.metric_columns.size(); ++i)
      sql +=
          ", " + QuotedIdentifier(c.metric_columns[i]) + " = ?" + std::to_string(first_metric + i);
    sql += " WHERE case_index = ?1 AND identity = ?2 AND status = ?11";
    c.update = std::make_unique<Statement>(db_, sql);
  }
  return *c.update;
}

void CaseWriter::Begin() {
  if (batch_) return;
  batch_.emplace(db_);
  in_batch_ = 0;
}

void CaseWriter::Write(const CaseOutcome& outcome) {
  Begin();
  const synthesis::CaseResult& r = outcome.result;
  PlaceMetrics(r);
  Columns& c = *columns_;
  c.values.assign(c.metric_columns.size(), std::nullopt);
  for (size_t i = 0; i < r.metrics.size(); ++i)
    c.values[static_cast<size_t>(c.last_positions[i])] = r.metrics[i].value;
  Statement& u = Update();
  // Every text below is bound uncopied (BindUncopied): `outcome` and its
  // result are the caller's and outlive this function, StatusText's words
  // are static, and the notes are joined into c.notes, which is changed
  // only by the next Write, after it rebinds every parameter; the statement
  // steps only in the u.Run() below.
  u.Bind(1, outcome.case_index).BindUncopied(2, outcome.identity);
  u.BindUncopied(3, StatusText(OutcomeStatus(outcome)));
  if (r.succeeded()) {
    u.BindNull(4).BindNull(5);
  } else {
    u.BindUncopied(4, r.failure_code).BindUncopied(5, r.message);
  }
  u.Bind(6, r.iterations).Bind(7, r.rhs_evaluations).Bind(8, r.integration_steps);
  u.Bind(9, outcome.wall_s);
  if (r.notes.empty()) {
    u.BindNull(10);
  } else {
    c.notes.clear();
    for (const std::string& note : r.notes) {
      if (!c.notes.empty()) c.notes += '\n';
      c.notes += note;
    }
    u.BindUncopied(10, c.notes);
  }
  // A case is written once, while pending.
  u.BindUncopied(11, StatusText(CaseStatus::kPending));
  for (size_t i = 0; i < c.values.size(); ++i) u.Bind(static_cast<int>(12 + i), c.values[i]);
  u.Run();
  if (db_.Changes() > 0)
    ++in_batch_;
  else
    ++already_stored_;  // stored already (by another run): keep the first
}

void CaseWriter::Commit() {
  if (!batch_ && writer_id_ == 0) return;
  Begin();
  try {
    if (writer_id_ > 0) lease_.Heartbeat(writer_id_);
    batch_->Commit();
  } catch (...) {
    Rollback();
    throw;
  }
  batch_.reset();
  committed_cases_ += in_batch_;
  in_batch_ = 0;
}

void CaseWriter::Rollback() noexcept {
  batch_.reset();
  in_batch_ = 0;
  // A metric column the batch added is gone with it: read the columns again.
  columns_.reset();
}

}  // namespace sssp::sweep
