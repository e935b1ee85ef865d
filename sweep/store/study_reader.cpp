#include "sweep/store/study_reader.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "sweep/store/results_store.h"
#include "sweep/store/schema_migration.h"
#include "sweep/store/sqlite.h"
#include "sweep/store/study_registry.h"
#include "sweep/study/study.h"

namespace sssp::sweep {
namespace {

std::string Names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The design type, levels and base values the stored definition gives. A
// definition that no longer reads as a study (an older sssp's) leaves the
// levels and base values empty: the cases themselves are still readable.
void ReadDefinition(const StudyInfo& info, ResultsStore& store, StudyHeader* header) {
  using json = nlohmann::json;
  const json definition = json::parse(info.definition, nullptr, false);
  if (definition.is_object() && definition.contains("design") && definition["design"].is_object() &&
      definition["design"].contains("type") && definition["design"]["type"].is_string()) {
    header->design_type = definition["design"]["type"].get<std::string>();
  }
  std::optional<Study> study;
  try {
    study = ReadStoredStudy(info.name, info.definition, info.base_input, store.connection().path());
  } catch (const std::exception&) {
    return;
  }
  const bool has_levels =
      study->design.type == DesignType::kGrid || study->design.type == DesignType::kZip;
  for (const Variable& v : study->variables) {
    header->base_values[v.name] = v.base_value;
    if (!has_levels || v.source == ValueSource::kNone) continue;
    std::vector<double> levels = v.Levels();
    std::sort(levels.begin(), levels.end());
    levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
    header->levels[v.name] = std::move(levels);
  }
}

StudyHeader HeaderOf(const StudyInfo& info, ResultsStore& store) {
  StudyHeader header;
  header.study_id = info.study_id;
  header.name = info.name;
  header.mode = info.mode;
  header.status = info.status;
  header.variables = info.variables;
  for (const auto& [metric, column] : info.metric_columns) header.metrics.push_back(metric);
  ReadDefinition(info, store, &header);
  return header;
}

// Whether the study has every variable and metric the selection names; else
// *error says which it lacks.
bool SelectionFits(const StudyHeader& header, const StudySelection& selection, std::string* error) {
  for (const std::string& v : selection.variables) {
    if (!header.HasVariable(v)) {
      *error = "study '" + header.name + "' has no variable '" + v +
               "' (variables: " + Names(header.variables) + ")";
      return false;
    }
  }
  for (const std::string& m : selection.metrics) {
    if (!header.HasMetric(m) && !selection.unstored_metrics_missing) {
      *error = "study '" + header.name + "' has no metric '" + m + "'" +
               (header.metrics.empty() ? std::string(" (no case has finished)")
                                       : " (metrics: " + Names(header.metrics) + ")");
      return false;
    }
  }
  return true;
}

// The header's read_variables, read_metrics and read_metric_columns: the
// selection's, in study and engine order, then the selected metrics of no
// column (unstored_metrics_missing), in the selection's order.
void SelectColumns(const StudyInfo& info, const StudySelection& selection, StudyHeader* header) {
  auto wanted = [](const std::vector<std::string>& only, const std::string& n) {
    return only.empty() || Contains(only, n);
  };
  for (const std::string& v : header->variables) {
    if (wanted(selection.variables, v)) header->read_variables.push_back(v);
  }
  for (const auto& [metric, column] : info.metric_columns) {
    if (!wanted(selection.metrics, metric)) continue;
    header->read_metrics.push_back(metric);
    header->read_metric_columns.push_back(column);
  }
  for (const std::string& m : selection.metrics) {
    if (header->HasMetric(m) || Contains(header->read_metrics, m)) continue;
    header->read_metrics.push_back(m);
    header->read_metric_columns.emplace_back();  // ValueColumnsSql reads it as NULL
  }
}

// The optimizer's two columns, or NULL for each the table lacks (a table no
// optimizer has written to).
std::string OptimizerColumnsSql(Connection& db, const std::string& table) {
  std::string sql;
  for (const char* column : {"optimizer_start", "optimizer_iteration"})
    sql += ", " + (HasColumn(db, table, column) ? QuotedIdentifier(column) : std::string("NULL"));
  return sql;
}

// The WHERE clause of the selection's roles and statuses ("" for none), its
// words to bind in order into *words: role words, then status words.
std::string FilterSql(const StudySelection& selection, std::vector<std::string>* words) {
  std::vector<std::string> conditions;
  if (!selection.roles.empty()) {
    std::string in;
    bool none = false;
    for (CaseRole role : selection.roles) {
      if (role == CaseRole::kNone) {
        none = true;
        continue;
      }
      in += in.empty() ? "?" : ", ?";
      words->emplace_back(RoleText(role));
    }
    std::string condition;
    if (!in.empty()) condition = "role IN (" + in + ")";
    if (none) condition += (condition.empty() ? "" : " OR ") + std::string("role IS NULL");
    conditions.push_back("(" + condition + ")");
  }
  if (!selection.statuses.empty()) {
    std::string in;
    for (CaseStatus status : selection.statuses) {
      in += in.empty() ? "?" : ", ?";
      words->emplace_back(StatusText(status));
    }
    conditions.push_back("status IN (" + in + ")");
  }
  std::string sql;
  for (size_t k = 0; k < conditions.size(); ++k)
    sql += (k == 0 ? " WHERE " : " AND ") + conditions[k];
  return sql;
}

// The cursor's statement: the fixed columns Next reads first, the header's
// read columns, the optimizer's and the details when selected, in case_index
// order.
std::string SelectSql(Connection& db, const StudyInfo& info, const StudyHeader& header,
                      const StudySelection& selection, std::vector<std::string>* words) {
  std::string sql =
      "SELECT identity, case_index, COALESCE(role, ''), COALESCE(role_variable, ''), status,"
      " COALESCE(failure_code, '')";
  sql += ValueColumnsSql(info, header.read_variables, header.read_metrics);
  if (selection.optimizer) sql += OptimizerColumnsSql(db, info.table);
  if (selection.details) {
    sql +=
        ", role, role_variable, failure_code, failure_message, notes, iterations,"
        " rhs_evaluations, integration_steps, wall_s";
  }
  return sql + " FROM " + QuotedIdentifier(info.table) + FilterSql(selection, words) +
         " ORDER BY case_index";
}

std::optional<std::int64_t> OptionalInt(Statement& row, int column) {
  return row.IsNull(column) ? std::nullopt : std::optional<std::int64_t>(row.Int(column));
}

// The export's columns of `row`, from `column` on.
void ReadDetails(Statement& row, int column, StoredCase::Details* d) {
  auto text = [&](int k) {
    return row.IsNull(k) ? std::nullopt : std::optional<std::string>(row.Text(k));
  };
  d->role = text(column);
  d->role_variable = text(column + 1);
  d->failure_code = text(column + 2);
  d->failure_message = text(column + 3);
  d->notes = text(column + 4);
  d->iterations = OptionalInt(row, column + 5);
  d->rhs_evaluations = OptionalInt(row, column + 6);
  d->integration_steps = OptionalInt(row, column + 7);
  d->wall_s = row.IsNull(column + 8) ? std::nullopt : std::optional<double>(row.Double(column + 8));
}

}  // namespace

bool StudyHeader::HasVariable(const std::string& name) const { return Contains(variables, name); }
bool StudyHeader::HasMetric(const std::string& name) const { return Contains(metrics, name); }

StudyReader::StudyReader() = default;
StudyReader::StudyReader(StudyReader&&) noexcept = default;
StudyReader& StudyReader::operator=(StudyReader&&) noexcept = default;
StudyReader::~StudyReader() = default;

std::optional<StudyHeader> StudyReader::ReadHeader(ResultsStore& store, const std::string& name,
                                                   std::string* error) {
  const std::optional<StudyInfo> info = store.Info(name);
  if (!info) {
    *error = "no study named '" + name + "'";
    return std::nullopt;
  }
  return HeaderOf(*info, store);
}

std::optional<StudyReader> StudyReader::Open(ResultsStore& store, const std::string& name,
                                             const StudySelection& selection, std::string* error) {
  const std::optional<StudyInfo> info = store.Info(name);
  if (!info) {
    *error = "no study named '" + name + "'";
    return std::nullopt;
  }
  StudyHeader header = HeaderOf(*info, store);
  if (!SelectionFits(header, selection, error)) return std::nullopt;
  SelectColumns(*info, selection, &header);
  std::vector<std::string> words;
  const std::string sql = SelectSql(store.connection(), *info, header, selection, &words);
  StudyReader reader;
  reader.select_ = std::make_unique<Statement>(store.connection(), sql);
  for (size_t k = 0; k < words.size(); ++k)
    reader.select_->Bind(static_cast<int>(k + 1), std::string_view(words[k]));
  reader.header_ = std::move(header);
  reader.named_ = selection.named;
  reader.details_ = selection.details;
  reader.optimizer_ = selection.optimizer;
  return reader;
}

bool StudyReader::Next(StoredCase& out) {
  if (!select_) return false;
  if (!select_->Step()) {
    // SQLite starts a statement stepped past its end over: at the end, the
    // reader lets go of it and stays there.
    select_.reset();
    return false;
  }
  Statement& row = *select_;
  out.identity = row.Text(0);
  out.case_index = row.Int(1);
  const std::string role = row.Text(2);
  // A word this sssp does not know reads as no role: the case is still shown.
  out.role = ParseRole(role).value_or(CaseRole::kNone);
  out.role_variable = row.Text(3);
  const std::string status = row.Text(4);
  if (const std::optional<CaseStatus> parsed = ParseStatus(status)) {
    out.status = *parsed;
  } else {
    throw StoreError("study '" + header_.name + "' case " + std::to_string(out.case_index) +
                     ": unknown status '" + status + "'");
  }
  out.failure_code = row.Text(5);
  int column = 6;
  const size_t nv = header_.read_variables.size(), nm = header_.read_metrics.size();
  out.variable_values.resize(nv);
  out.metric_values.resize(nm);
  // Map nodes are kept across cases where the same keys come again, so a
  // long read allocates once, not once a value.
  for (size_t k = 0; k < nv; ++k, ++column) {
    const std::string& name = header_.read_variables[k];
    if (row.IsNull(column)) {
      out.variable_values[k].reset();
      if (named_) out.variables.erase(name);
    } else {
      const double value = row.Double(column);
      out.variable_values[k] = value;
      if (named_) out.variables[name] = value;
    }
  }
  const bool pending = out.status == CaseStatus::kPending;
  if (pending && named_) out.metrics.clear();
  for (size_t k = 0; k < nm; ++k, ++column) {
    // The vector holds what is stored; the map, as the analyses read it,
    // holds no value of a case that has not run.
    out.metric_values[k] = row.OptionalDouble(column);
    if (named_ && !pending) out.metrics[header_.read_metrics[k]] = out.metric_values[k];
  }
  if (optimizer_) {
    out.optimizer_start = OptionalInt(row, column);
    out.optimizer_iteration = OptionalInt(row, column + 1);
    column += 2;
  }
  if (details_) ReadDetails(row, column, &out.details);
  return true;
}

std::string ResolveStudyName(ResultsStore& store, const std::string& name, std::string* error) {
  const std::vector<std::string> names = store.StudyNames();
  if (!name.empty()) {
    for (const std::string& n : names) {
      if (n == name) return n;
    }
    *error = "no study named '" + name + "'";
  } else if (names.size() == 1) {
    return names.front();
  } else if (names.empty()) {
    *error = "the database holds no study";
  } else {
    *error = "the database holds " + std::to_string(names.size()) + " studies (";
    for (size_t i = 0; i < names.size(); ++i) *error += (i ? ", " : "") + names[i];
    *error += "): name one with --study";
  }
  if (!name.empty() && !names.empty()) {
    *error += " (stored:";
    for (const std::string& n : names) *error += " " + n;
    *error += ")";
  }
  return "";
}

}  // namespace sssp::sweep
