#include "sweep/store/results_store.h"

#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <thread>
#include <unordered_map>

#include "engine/input/json_case.h"
#include "engine/version/build_info.h"
#include "sweep/identity/case_identity.h"
#include "sweep/store/schema_migration.h"

namespace sssp::sweep::embedded {
std::string_view results();  // schemas/results.sql, embedded at build time
}  // namespace sssp::sweep::embedded

namespace sssp::sweep {
namespace {

using json = nlohmann::ordered_json;

std::vector<std::string> JsonStrings(const std::string& text) {
  std::vector<std::string> out;
  const json j = json::parse(text, nullptr, false);
  if (j.is_array()) {
    for (const json& v : j) {
      if (v.is_string()) out.push_back(v.get<std::string>());
    }
  }
  return out;
}

model::CaseInput ParseStoredCase(const std::string& text, const std::string& where) {
  input::JsonCases read = input::ReadJsonCases(text, where);
  if (read.cases.size() != 1) {
    throw StoreError(where + ": the stored base case is not one JSON case");
  }
  return std::move(read.cases.front());
}

// WAL is a property of the file, set once. Converting takes an exclusive
// lock and SQLite does not run the busy handler for it, so two processes
// opening a new database at once would see "database is locked" at once:
// read the mode first, and retry the switch for up to 10 s.
void SwitchToWal(Connection& db) {
  auto mode = [&] {
    Statement read(db, "PRAGMA journal_mode");
    return read.Step() ? read.Text(0) : std::string();
  };
  auto pause = std::chrono::milliseconds(1);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (mode() != "wal") {
    try {
      Statement set(db, "PRAGMA journal_mode = WAL");
      if (set.Step() && set.Text(0) == "wal") return;
    } catch (const StoreError&) {
      if (std::chrono::steady_clock::now() > deadline) throw;
    }
    if (std::chrono::steady_clock::now() > deadline)
      throw StoreError(db.path().string() + ": cannot switch the database to WAL mode");
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::milliseconds(50));
  }
}

}  // namespace

std::string_view ResultsSchemaSql() { return embedded::results(); }

Study ReadStoredStudy(const std::string& name, const std::string& definition,
                      const std::string& base_input, const std::filesystem::path& db) {
  const std::string where = db.string() + ": study '" + name + "'";
  json doc = json::parse(definition, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    throw StoreError(where + ": the stored definition (studies.definition) is not a JSON object");
  json base = json::parse(base_input, nullptr, false);
  if (base.is_discarded())
    throw StoreError(where + ": the stored base case (studies.base_input) is not JSON");
  doc["base"] = std::move(base);
  doc.erase("base_case");  // it picks a case of a base file; the base is inline now
  // Whatever the stored study had, it passed --max-cases when it was run.
  StudyLimits limits;
  limits.max_cases = std::numeric_limits<std::uint64_t>::max();
  try {
    return ReadStudy(doc.dump(), db, limits);
  } catch (const input::InputError& e) {
    const std::string why = e.errors().empty() ? e.what() : e.errors().front().Format();
    throw StoreError(where + ": the stored definition is not a study: " + why);
  }
}

bool IsValidVariableName(const std::string& name, std::string* why) {
  auto ident = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '(' ||
           c == ')' || c == ',';
  };
  if (name.empty() || name.size() > 64 ||
      !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') ||
      !std::all_of(name.begin(), name.end(), ident)) {
    *why = "a variable name must match [A-Za-z_][A-Za-z0-9_.(),]* (at most 64 characters): it "
           "names a database column";
    return false;
  }
  const std::string lower = LowerAscii(name);
  for (const std::string& fixed : StudyTableFixedColumns()) {
    if (lower == fixed) {
      *why = "'" + name + "' is one of the fixed columns of a study table; name the variable "
             "otherwise";
      return false;
    }
  }
  if (lower.rfind("metric_", 0) == 0) {
    *why = "a variable name may not start with 'metric_' (kept for metrics named like a variable)";
    return false;
  }
  return true;
}

struct ResultsStore::StudyWriter {
  std::string table;
  std::set<std::string> taken;  ///< lower-case column names in use
  std::unordered_map<std::string, int> metric_slot;  ///< metric -> position
  std::vector<std::string> metric_columns;           ///< by position
  std::vector<std::string> metric_names;             ///< the metric, by position
  /// The position of the last result's metric i (the engine gives its metrics
  /// in one order, so a case is placed by one name comparison a metric).
  std::vector<int> last_positions;
  std::unique_ptr<Statement> update;
  std::vector<std::optional<double>> values;  ///< scratch, by position
};

ResultsStore::ResultsStore(std::unique_ptr<Connection> db, bool writable) : db_(std::move(db)) {
  Open(writable);
}

namespace {

// Another application's database is refused before a connection that could
// change it is opened: a read-write open and the reads of Open() would leave
// -wal and -shm files beside it (and roll back a hot journal).
std::unique_ptr<Connection> OpenOurs(const std::filesystem::path& path, OpenMode mode,
                                     int busy_timeout_ms) {
  RefuseForeign(ProbeDatabase(path), path);
  return std::make_unique<Connection>(path, mode, busy_timeout_ms);
}

}  // namespace

ResultsStore::ResultsStore(const std::filesystem::path& path, int busy_timeout_ms)
    : db_(OpenOurs(path, OpenMode::kReadWrite, busy_timeout_ms)) {
  Open(true);
}

std::unique_ptr<ResultsStore> ResultsStore::OpenReadOnly(const std::filesystem::path& path) {
  {
    // A schema-1 database is converted once by the first sssp that opens it.
    const DatabaseIdentity found = ProbeDatabase(path);
    RefuseForeign(found, path);
    const int version = found.kind == DatabaseIdentity::Kind::kOurs ? found.schema_version : 0;
    if (version == 1) {
      if (access(path.c_str(), W_OK) != 0) {
        throw StoreError(path.string() +
                         ": a results database of schema 1 (sssp 0.1.0) in a place this sssp "
                         "cannot write: copy it somewhere writable, where it is converted");
      }
    }
    if (version == 1) {
      ResultsStore convert(path);
    }
  }
  return std::unique_ptr<ResultsStore>(
      new ResultsStore(std::make_unique<Connection>(path, OpenMode::kReadOnly), false));
}

ResultsStore::~ResultsStore() {
  batch_.reset();
  writers_.clear();
}

void ResultsStore::Open(bool writable) {
  // Again on this connection: the file may have changed since the probe.
  const DatabaseIdentity found = IdentifyDatabase(*db_);
  RefuseForeign(found, db_->path());
  const int version = found.schema_version;
  if (version > kResultsSchemaVersion) {
    throw StoreError(db_->path().string() + ": written by " + StoredWriterVersion(*db_) +
                     " with results schema " + std::to_string(version) + "; this sssp (" +
                     std::string(GetBuildInfo().version) + ") reads schemas up to " +
                     std::to_string(kResultsSchemaVersion) + ": use a newer sssp");
  }
  if (!writable) {
    if (version != kResultsSchemaVersion && version != 0) {
      throw StoreError(db_->path().string() + ": results schema " + std::to_string(version) +
                       " cannot be read");
    }
    return;
  }
  if (!found.has_application_id) {
    // First, while a new file still has its rollback journal: the header is
    // then written in place, where a probe of the file reads it.
    db_->Exec("PRAGMA application_id = " + std::to_string(kResultsApplicationId));
  }
  SwitchToWal(*db_);
  // WAL with synchronous NORMAL: a commit survives a crash of the process
  // (the tests kill it with SIGKILL); only a power loss may drop the last ones.
  db_->Exec("PRAGMA synchronous = NORMAL");
  // After a checkpoint the WAL file is cut back to 64 MiB: a registration of
  // a million cases writes its whole table through the WAL in one transaction.
  db_->Exec("PRAGMA journal_size_limit = 67108864");
  db_->SetForeignKeys(true);
  if (version == 1) ConvertSchema1(*db_);
  db_->Exec(std::string(ResultsSchemaSql()));
  AddLaterSchema2Columns(*db_);
  if (version != kResultsSchemaVersion) {
    db_->Exec("PRAGMA user_version = " + std::to_string(kResultsSchemaVersion));
  }
  RecordWriterVersion(*db_, GetBuildInfo().version);
}

std::string ResultsStore::CanonicalName(const std::string& study_name) {
  std::string out;
  for (char c : study_name) {
    const auto u = static_cast<unsigned char>(c);
    out += std::isalnum(u) ? static_cast<char>(std::tolower(u)) : '_';
  }
  return out;
}

std::string ResultsStore::TableName(const std::string& study_name) {
  return "study_" + CanonicalName(study_name);
}

std::int64_t ResultsStore::InsertCases(const std::string& table, const Study& study,
                                       const Expansion& expansion, std::int64_t first_index,
                                       std::string* digest) {
  std::string sql = "INSERT OR IGNORE INTO " + QuotedIdentifier(table) +
                    " (case_index, identity, role, role_variable, inputs";
  std::string values = "?1, ?2, ?3, ?4, ?5";
  for (size_t k = 0; k < study.variables.size(); ++k) {
    sql += ", " + QuotedIdentifier(study.variables[k].name);
    values += ", ?" + std::to_string(6 + k);
  }
  Statement insert(*db_, sql + ") VALUES (" + values + ")");
  StudyDigester digester(study);
  // What a row needs, resolved in parallel a piece at a time (a resolved
  // case is large; its row is not), inserted in the design's order.
  struct Row {
    std::string identity, inputs;
    std::vector<double> values;
    CaseRole role = CaseRole::kNone;
    int role_variable = -1;
  };
  constexpr std::int64_t kPiece = 4096;
  std::vector<Row> rows;
  std::int64_t next = first_index, added = 0;
  for (std::int64_t start = 0; start < expansion.size(); start += kPiece) {
    const std::int64_t n = std::min(kPiece, expansion.size() - start);
    rows.assign(static_cast<size_t>(n), Row{});
    tbb::parallel_for(std::int64_t{0}, n, [&](std::int64_t i) {
      const StudyCase c = expansion.At(start + i);
      Row& row = rows[static_cast<size_t>(i)];
      row.identity = c.identity;
      row.values = c.values;
      row.role = c.role;
      row.role_variable = c.role_variable;
      const json delta = InputDelta(c.input, study.base);
      if (!delta.empty()) row.inputs = delta.dump();
    });
    for (const Row& row : rows) {
      digester.Add(row.identity);
      insert.Bind(1, next).Bind(2, row.identity);
      if (row.role == CaseRole::kNone)
        insert.BindNull(3);
      else
        insert.Bind(3, std::string_view(CaseRoleName(row.role)));
      if (row.role_variable < 0)
        insert.BindNull(4);
      else
        insert.Bind(4, study.variables[static_cast<size_t>(row.role_variable)].name);
      if (row.inputs.empty())
        insert.BindNull(5);
      else
        insert.Bind(5, row.inputs);
      for (size_t k = 0; k < row.values.size(); ++k)
        insert.Bind(static_cast<int>(6 + k), row.values[k]);
      insert.Run();
      if (db_->Changes() > 0) {
        ++added;
        ++next;
      } else if (first_index == 0) {
        ++next;  // a first registration keeps the design's position (a repeat leaves a gap)
      }
    }
  }
  *digest = digester.Hex();
  return added;
}

namespace {

std::string BudgetText(const synthesis::CaseBudget& b) {
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.17g", b.max_wall_s);
  return "max_integration_steps " + std::to_string(b.max_integration_steps) +
         ", max_rhs_evaluations " + std::to_string(b.max_rhs_evaluations) + ", max_wall_s " + wall;
}

std::string TargetsText(const Variable& v) {
  std::string out;
  for (const ParameterTarget& t : v.targets) out += (out.empty() ? "" : " ") + t.Name();
  if (v.transform != Transform::kIdentity)
    out += std::string(" (") + TransformName(v.transform) + ")";
  return out;
}

// What --extend may not change: everything but the levels (the values of a
// variable, the sample count). Cases of another mode, budget or design, or
// a variable that names another parameter, would share the study's columns
// and mean something else. Empty when nothing of that changed; else what did.
std::string ChangedBeyondLevels(const Study& stored, const Study& study) {
  std::vector<std::string> changes;
  if (stored.mode != study.mode) {
    changes.push_back(std::string("the mode (stored ") +
                      synthesis::EvaluationModeName(stored.mode) + ", this one " +
                      synthesis::EvaluationModeName(study.mode) + ")");
  }
  const synthesis::CaseBudget &a = stored.budget, &b = study.budget;
  if (a.max_integration_steps != b.max_integration_steps ||
      a.max_rhs_evaluations != b.max_rhs_evaluations || a.max_wall_s != b.max_wall_s) {
    changes.push_back("the budget (stored " + BudgetText(a) + "; this one " + BudgetText(b) + ")");
  }
  if (stored.design.type != study.design.type) {
    changes.push_back(std::string("the design (stored ") + DesignTypeName(stored.design.type) +
                      ", this one " + DesignTypeName(study.design.type) + ")");
  }
  for (size_t k = 0; k < stored.variables.size() && k < study.variables.size(); ++k) {
    const std::string was = TargetsText(stored.variables[k]), now = TargetsText(study.variables[k]);
    if (was != now) {
      changes.push_back("what variable '" + study.variables[k].name + "' sets (stored " + was +
                        ", this one " + now + ")");
    }
  }
  std::string out;
  for (size_t i = 0; i < changes.size(); ++i)
    out += (i == 0 ? "" : i + 1 == changes.size() ? " and " : ", ") + changes[i];
  return out;
}

}  // namespace

RegisterResult ResultsStore::RegisterStudy(const Study& study, const Expansion& expansion,
                                           const RegisterOptions& options) {
  RegisterResult out;
  auto refuse = [&](std::string message) {
    out.outcome = Registration::kRefused;
    out.message = std::move(message);
    return out;
  };
  for (const Variable& v : study.variables) {
    std::string why;
    if (!IsValidVariableName(v.name, &why)) return refuse("variable '" + v.name + "': " + why);
  }
  {
    std::set<std::string> seen;
    for (const Variable& v : study.variables) {
      if (!seen.insert(LowerAscii(v.name)).second)
        return refuse("two variables are named '" + v.name +
                      "' (column names do not tell case apart)");
    }
  }
  if (options.extend && options.shard.count > 1) {
    return refuse("--extend cannot be combined with --shard: extend the whole study, then shard "
                  "it into new databases");
  }
  const std::string canonical = CanonicalName(study.name);
  const std::string table = TableName(study.name);
  json variable_names = json::array();
  for (const Variable& v : study.variables) variable_names.push_back(v.name);
  const std::string key = StudyKey(study);
  const std::string base_identity = CaseIdentity(study.base);

  Transaction transaction(*db_);
  {
    std::string stored_name, stored_digest, stored_variables, stored_base, stored_engine,
        stored_key, stored_warm, stored_definition, stored_base_input;
    Shard stored_shard;
    {
      Statement find(*db_,
                     "SELECT study_id, name, definition_hash, variables, base_identity,"
                     " engine_version, definition_key, COALESCE(shard_index, 1),"
                     " COALESCE(shard_count, 1), COALESCE(warm_start, 'off'), definition,"
                     " base_input FROM studies WHERE canonical_name = ?1");
      find.Bind(1, canonical);
      if (find.Step()) {
        out.study_id = find.Int(0);
        stored_name = find.Text(1);
        stored_digest = find.Text(2);
        stored_variables = find.Text(3);
        stored_base = find.Text(4);
        stored_engine = find.Text(5);
        stored_key = find.Text(6);
        stored_shard = {static_cast<int>(find.Int(7)), static_cast<int>(find.Int(8))};
        stored_warm = find.Text(9);
        stored_definition = find.Text(10);
        stored_base_input = find.Text(11);
      }
    }
    if (out.study_id != 0 && stored_name != study.name) {
      return refuse("study '" + study.name + "' would share the table " + table +
                    " with the stored study '" + stored_name +
                    "' (names are compared in lower case, with every character outside "
                    "[a-z0-9] as '_'): give it another name or database");
    }
    if (out.study_id != 0 && !(stored_shard == options.shard)) {
      auto as = [](const Shard& s) {
        return s.count > 1 ? "as shard " + s.Name() : std::string("as the whole study");
      };
      auto with = [](const Shard& s) {
        return s.count > 1 ? "with --shard " + s.Name() : std::string("without --shard");
      };
      return refuse("study '" + study.name + "' is stored here " + as(stored_shard) +
                    ", not " + as(options.shard) + ": run it " + with(stored_shard) +
                    ", or into another database");
    }
    const std::string warm = WarmStartModeName(study.warm_start);
    if (out.study_id != 0 && stored_warm != warm) {
      auto how = [](const std::string& w) {
        return w == "base" ? std::string(
                                 "warm (warm_start \"base\": every case seeded from the "
                                 "base case's converged state)")
                           : std::string("cold (warm_start \"off\")");
      };
      return refuse("study '" + study.name + "' is stored here as run " + how(stored_warm) +
                    ", and this run is " + how(warm) +
                    ": warm- and cold-started results never share a study. Run it with "
                    "--warm-start " +
                    stored_warm + ", or into another database");
    }
    if (out.study_id == 0) {
      Statement insert(*db_,
                       "INSERT INTO studies (name, canonical_name, table_name, definition,"
                       " definition_hash, mode, variables, base_input, base_identity,"
                       " engine_version, definition_key, shard_index, shard_count, warm_start)"
                       " VALUES (?1, ?2, ?3, ?4, '', ?6, ?7, ?8, ?9, ?10, ?5, ?11, ?12, ?13)");
      insert.Bind(1, study.name)
          .Bind(2, canonical)
          .Bind(3, table)
          .Bind(4, study.definition.dump())
          .Bind(5, key)
          .Bind(6, std::string_view(synthesis::EvaluationModeName(study.mode)))
          .Bind(7, variable_names.dump())
          .Bind(8, input::CaseToJson(study.base).dump())
          .Bind(9, base_identity)
          .Bind(10, options.engine_version);
      if (options.shard.count > 1)
        insert.Bind(11, options.shard.index).Bind(12, options.shard.count);
      else
        insert.BindNull(11).BindNull(12);
      if (study.warm_start == WarmStartMode::kBase)
        insert.Bind(13, warm);
      else
        insert.BindNull(13);
      insert.Run();
      out.study_id = db_->LastInsertRowId();
      std::vector<std::string> names;
      for (const Variable& v : study.variables) names.push_back(v.name);
      CreateStudyTable(*db_, table, names);
      std::string digest;
      out.added_cases = InsertCases(table, study, expansion, 0, &digest);
      if (options.shard.count > 1) {
        // Every placement was inserted, so that a repeated identity keeps its
        // first index as in the whole study; the other shards' rows go.
        Statement others(*db_, "DELETE FROM " + QuotedIdentifier(table) +
                                   " WHERE case_index % ?1 != ?2");
        others.Bind(1, options.shard.count).Bind(2, options.shard.index - 1).Run();
        out.added_cases -= db_->Changes();
      }
      Statement set_digest(*db_, "UPDATE studies SET definition_hash = ?2 WHERE study_id = ?1");
      set_digest.Bind(1, out.study_id).Bind(2, digest).Run();
      out.outcome = Registration::kNew;
    } else {
      if (stored_engine != options.engine_version) {
        if (!options.rerun) {
          return refuse("study '" + study.name + "' was evaluated by sssp " + stored_engine +
                        " and this is sssp " + options.engine_version +
                        ": results of two engines never share a study. Run it into a new "
                        "database, or with --rerun to evaluate every case again under sssp " +
                        options.engine_version + " into this study");
        }
        ResetForRerun(*db_, out.study_id, table, options.engine_version);
        out.outcome = Registration::kRerun;
      } else {
        out.outcome = Registration::kSame;
        if (options.rerun) {
          out.note = "--rerun: every stored case of study '" + study.name +
                     "' was evaluated by this engine already (sssp " + stored_engine +
                     "): none is evaluated again, only the pending cases run. --rerun "
                     "evaluates a study again after an engine change";
        }
      }
      // The same key places the same cases: no expansion needed.
      const std::string digest =
          stored_key == key ? stored_digest : StudyDigest(study, expansion);
      if (stored_digest == digest && stored_key != key) {
        Statement set_key(*db_, "UPDATE studies SET definition_key = ?2 WHERE study_id = ?1");
        set_key.Bind(1, out.study_id).Bind(2, key).Run();
      }
      if (stored_digest != digest) {
        if (!options.extend) {
          return refuse("study '" + study.name +
                        "' is already stored with another definition (digest " + stored_digest +
                        ", this one " + digest +
                        "): run it with --extend to add the new cases and keep the stored ones, "
                        "or give it another name or database");
        }
        if (stored_variables != variable_names.dump()) {
          return refuse("--extend cannot change the variables of study '" + study.name +
                        "' (stored " + stored_variables + ", this one " + variable_names.dump() +
                        "): give the changed study another name or database");
        }
        if (!stored_base.empty() && stored_base != base_identity) {
          return refuse("--extend cannot change the base case of study '" + study.name +
                        "' (stored identity " + stored_base + ", this one " + base_identity +
                        "): cases of two bases would look alike; give it another name or "
                        "database");
        }
        const std::string changed = ChangedBeyondLevels(
            ReadStoredStudy(stored_name, stored_definition, stored_base_input, db_->path()), study);
        if (!changed.empty()) {
          return refuse("--extend adds new levels only, and study '" + study.name + "' changed " +
                        changed +
                        ": its stored cases would mean something else beside the new ones; "
                        "give the changed study another name or database");
        }
        Statement update(*db_,
                         std::string("UPDATE studies SET definition = ?2, definition_hash = ?3,"
                                     " definition_key = ?4, updated = ") +
                             kSqlNow + " WHERE study_id = ?1");
        update.Bind(1, out.study_id).Bind(2, study.definition.dump()).Bind(3, digest).Bind(4, key);
        update.Run();
        std::int64_t next = 0;
        {
          Statement max(*db_, "SELECT COALESCE(MAX(case_index) + 1, 0) FROM " +
                                  QuotedIdentifier(table));
          max.Step();
          next = max.Int(0);
        }
        std::string inserted_digest;
        out.added_cases = InsertCases(table, study, expansion, next, &inserted_digest);
        if (out.outcome == Registration::kSame) out.outcome = Registration::kExtended;
      }
    }
    {
      Statement count(*db_, "SELECT COUNT(*) FROM " + QuotedIdentifier(table));
      count.Step();
      out.total_cases = count.Int(0);
    }
    transaction.Commit();
  }
  writers_.erase(out.study_id);
  return out;
}

bool ResultsStore::FinishRun(std::int64_t study_id, std::int64_t writer_id, bool ran_clean) {
  Rollback();
  return lease_.FinishRun(study_id, writer_id, ran_clean);
}

std::int64_t ResultsStore::PendingCount(std::int64_t study_id) {
  StudyWriter& w = WriterFor(study_id);
  Statement count(*db_, "SELECT COUNT(*) FROM " + QuotedIdentifier(w.table) +
                            " WHERE status = 'pending'");
  count.Step();
  return count.Int(0);
}

std::string ResultsStore::TableOf(std::int64_t study_id) {
  // Not WriterFor: its metric columns are read once, under the write lock of
  // the first Write, so that two runs never both add one.
  Statement find(*db_, "SELECT table_name FROM studies WHERE study_id = ?1");
  find.Bind(1, study_id);
  if (!find.Step())
    throw StoreError(db_->path().string() + ": no study with id " + std::to_string(study_id));
  return find.Text(0);
}

std::int64_t ResultsStore::LastCaseIndex(std::int64_t study_id) {
  Statement last(
      *db_, "SELECT COALESCE(MAX(case_index), -1) FROM " + QuotedIdentifier(TableOf(study_id)));
  last.Step();
  return last.Int(0);
}

std::int64_t ResultsStore::CasesAfter(std::int64_t study_id, std::int64_t case_index) {
  Statement count(*db_, "SELECT COUNT(*) FROM " + QuotedIdentifier(TableOf(study_id)) +
                            " WHERE case_index > ?1");
  count.Bind(1, case_index);
  count.Step();
  return count.Int(0);
}

ResultsStore::StudyWriter& ResultsStore::WriterFor(std::int64_t study_id) {
  auto it = writers_.find(study_id);
  if (it != writers_.end()) return *it->second;
  const std::optional<StudyInfo> info = InfoById(study_id);
  if (!info) throw StoreError(db_->path().string() + ": no study with id " +
                              std::to_string(study_id));
  auto w = std::make_unique<StudyWriter>();
  w->table = info->table;
  for (const std::string& c : StudyTableFixedColumns()) w->taken.insert(c);
  for (const std::string& v : info->variables) w->taken.insert(LowerAscii(v));
  for (const auto& [metric, column] : info->metric_columns) {
    w->metric_slot.emplace(metric, static_cast<int>(w->metric_columns.size()));
    w->metric_columns.push_back(column);
    w->metric_names.push_back(metric);
    w->taken.insert(LowerAscii(column));
  }
  return *writers_.emplace(study_id, std::move(w)).first->second;
}

void ResultsStore::AddMetricColumn(StudyWriter& w, const std::string& metric) {
  const std::string column = MetricColumnName(metric, w.taken);
  db_->Exec("ALTER TABLE " + QuotedIdentifier(w.table) + " ADD COLUMN " +
            QuotedIdentifier(column) + " REAL");
  Statement insert(*db_,
                   "INSERT INTO metric_columns (study_id, position, metric, column_name)"
                   " SELECT study_id, ?2, ?3, ?4 FROM studies WHERE table_name = ?1");
  insert.Bind(1, w.table)
      .Bind(2, static_cast<std::int64_t>(w.metric_columns.size()))
      .Bind(3, metric)
      .Bind(4, column);
  insert.Run();
  w.taken.insert(LowerAscii(column));
  w.metric_slot.emplace(metric, static_cast<int>(w.metric_columns.size()));
  w.metric_columns.push_back(column);
  w.metric_names.push_back(metric);
  w.update.reset();  // the statement names every metric column
}

void ResultsStore::Begin() {
  batch_.emplace(*db_);
  in_transaction_cases_ = 0;
}

void ResultsStore::Commit(std::int64_t writer_id) {
  if (writer_id > 0) lease_.Heartbeat(writer_id);
  batch_->Commit();
  batch_.reset();
  committed_cases_ += in_transaction_cases_;
  in_transaction_cases_ = 0;
}

void ResultsStore::Rollback() {
  batch_.reset();
  in_transaction_cases_ = 0;
}

void ResultsStore::Write(std::int64_t study_id, const CaseOutcome& outcome) {
  StudyWriter& w = WriterFor(study_id);
  const synthesis::CaseResult& r = outcome.result;
  w.last_positions.resize(r.metrics.size(), -1);
  for (size_t i = 0; i < r.metrics.size(); ++i) {
    const std::string& name = r.metrics[i].name;
    int& position = w.last_positions[i];
    if (position >= 0 && w.metric_names[static_cast<size_t>(position)] == name) continue;
    auto it = w.metric_slot.find(name);
    if (it == w.metric_slot.end()) {
      AddMetricColumn(w, name);
      it = w.metric_slot.find(name);
    }
    position = it->second;
  }
  if (!w.update) {
    std::string sql = "UPDATE " + QuotedIdentifier(w.table) +
                      " SET status = ?3, failure_code = ?4, failure_message = ?5,"
                      " iterations = ?6, rhs_evaluations = ?7, integration_steps = ?8,"
                      " wall_s = ?9, notes = ?10, claim = NULL";
    for (size_t i = 0; i < w.metric_columns.size(); ++i)
      sql += ", " + QuotedIdentifier(w.metric_columns[i]) + " = ?" + std::to_string(11 + i);
    sql += " WHERE case_index = ?1 AND identity = ?2 AND status = 'pending'";
    w.update = std::make_unique<Statement>(*db_, sql);
  }
  w.values.assign(w.metric_columns.size(), std::nullopt);
  for (size_t i = 0; i < r.metrics.size(); ++i)
    w.values[static_cast<size_t>(w.last_positions[i])] = r.metrics[i].value;
  Statement& u = *w.update;
  u.Bind(1, outcome.case_index).Bind(2, outcome.identity);
  u.Bind(3, std::string_view(r.succeeded() ? "converged" : "failed"));
  if (r.succeeded()) {
    u.BindNull(4).BindNull(5);
  } else {
    u.Bind(4, r.failure_code).Bind(5, r.message);
  }
  u.Bind(6, r.iterations).Bind(7, r.rhs_evaluations).Bind(8, r.integration_steps);
  u.Bind(9, outcome.wall_s);
  if (r.notes.empty()) {
    u.BindNull(10);
  } else {
    std::string notes;
    for (const std::string& note : r.notes) notes += (notes.empty() ? "" : "\n") + note;
    u.Bind(10, notes);
  }
  for (size_t i = 0; i < w.values.size(); ++i) u.Bind(static_cast<int>(11 + i), w.values[i]);
  u.Run();
  if (db_->Changes() > 0)
    ++in_transaction_cases_;
  else
    ++already_stored_;  // stored already (by another run): keep the first
}

std::optional<StudyInfo> ResultsStore::InfoById(std::int64_t study_id) {
  Statement find(*db_, "SELECT name FROM studies WHERE study_id = ?1");
  find.Bind(1, study_id);
  if (!find.Step()) return std::nullopt;
  return Info(find.Text(0));
}

void ResultsStore::RecordMerge(std::int64_t study_id, const std::vector<MergedSource>& sources) {
  Transaction transaction(*db_);
  Statement row(*db_,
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
    row.Bind(5, m.cases).Bind(6, m.copied).Bind(7, r.engine_version).Bind(8, r.sssp_commit)
        .Bind(9, r.build_type).Bind(10, r.compiler).Bind(11, r.host).Bind(12, r.threads)
        .Bind(13, r.ranks).Bind(14, r.started).Bind(15, r.finished)
        .Run();
  }
  const std::optional<StudyInfo> info = InfoById(study_id);
  Statement pending(*db_, "SELECT COUNT(*) FROM " + QuotedIdentifier(info->table) +
                              " WHERE status = 'pending'");
  pending.Step();
  const bool complete = pending.Int(0) == 0;
  Statement update(*db_, std::string("UPDATE studies SET status = ?2, sssp_version = ?3,"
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

std::vector<std::string> ResultsStore::StudyNames() {
  Statement select(*db_, "SELECT name FROM studies ORDER BY study_id");
  std::vector<std::string> out;
  while (select.Step()) out.push_back(select.Text(0));
  return out;
}

std::optional<StudyInfo> ResultsStore::Info(const std::string& name) {
  StudyInfo info;
  {
    Statement find(
        *db_,
        std::string("SELECT study_id, name, table_name, mode, status, definition,"
                    " base_input, engine_version, variables,"
                    " COALESCE(shard_index, 1), COALESCE(shard_count, 1), ") +
            (HasColumn(*db_, "studies", "warm_start") ? "COALESCE(warm_start, 'off')" : "'off'") +
            " FROM studies WHERE name = ?1");
    find.Bind(1, name);
    if (!find.Step()) return std::nullopt;
    info.study_id = find.Int(0);
    info.name = find.Text(1);
    info.table = find.Text(2);
    info.mode = find.Text(3);
    info.status = find.Text(4);
    info.definition = find.Text(5);
    info.base_input = find.Text(6);
    info.engine_version = find.Text(7);
    info.variables = JsonStrings(find.Text(8));
    info.shard = {static_cast<int>(find.Int(9)), static_cast<int>(find.Int(10))};
    info.warm_start = find.Text(11);
  }
  Statement metrics(*db_, "SELECT metric, column_name FROM metric_columns WHERE study_id = ?1"
                          " ORDER BY position");
  metrics.Bind(1, info.study_id);
  while (metrics.Step()) info.metric_columns.emplace_back(metrics.Text(0), metrics.Text(1));
  return info;
}

std::optional<StudyReport> ResultsStore::Report(const std::string& name) {
  const std::optional<StudyInfo> info = Info(name);
  if (!info) return std::nullopt;
  StudyReport report;
  {
    Statement find(*db_, "SELECT name, table_name, mode, status, created, updated,"
                         " definition_hash, definition, engine_version, COALESCE(sssp_commit, ''),"
                         " COALESCE(build_type, ''), COALESCE(compiler, ''), COALESCE(host, ''),"
                         " COALESCE(started, ''), COALESCE(finished, ''), COALESCE(threads, 0),"
                         " COALESCE(ranks, 0) FROM studies WHERE study_id = ?1");
    find.Bind(1, info->study_id);
    find.Step();
    report.name = find.Text(0);
    report.table = find.Text(1);
    report.mode = find.Text(2);
    report.status = find.Text(3);
    report.created = find.Text(4);
    report.updated = find.Text(5);
    report.digest = find.Text(6);
    report.definition = find.Text(7);
    report.engine_version = find.Text(8);
    report.sssp_commit = find.Text(9);
    report.build_type = find.Text(10);
    report.compiler = find.Text(11);
    report.host = find.Text(12);
    report.started = find.Text(13);
    report.finished = find.Text(14);
    report.threads = find.Int(15);
    report.ranks = find.Int(16);
  }
  report.shard = info->shard;
  report.warm_start = info->warm_start;
  report.writer_alive = lease_.WriterAlive(info->study_id);
  if (report.status == "running" && !report.writer_alive) report.status = "interrupted";
  Statement counts(*db_, "SELECT status, COALESCE(failure_code, ''), COUNT(*) FROM " +
                             QuotedIdentifier(info->table) + " GROUP BY 1, 2 ORDER BY 1, 2");
  while (counts.Step()) {
    const std::string status = counts.Text(0);
    const std::int64_t n = counts.Int(2);
    report.total += n;
    if (status == "converged") report.converged += n;
    if (status == "pending") report.pending += n;
    if (status == "failed") {
      report.failed += n;
      report.failures[counts.Text(1)] += n;
    }
  }
  return report;
}

std::optional<model::CaseInput> ResultsStore::StoredCaseInput(const std::string& study_name,
                                                              std::int64_t case_index) {
  const std::optional<StudyInfo> info = Info(study_name);
  if (!info) return std::nullopt;
  Statement select(*db_, "SELECT COALESCE(inputs, '') FROM " + QuotedIdentifier(info->table) +
                             " WHERE case_index = ?1");
  select.Bind(1, case_index);
  if (!select.Step()) return std::nullopt;
  const std::string where = db_->path().string() + ": " + info->table + " case " +
                            std::to_string(case_index);
  const model::CaseInput base = ParseStoredCase(info->base_input, where + " (base)");
  const std::string inputs = select.Text(0);
  if (inputs.empty()) return base;
  const json delta = json::parse(inputs, nullptr, false);
  if (delta.is_discarded()) throw StoreError(where + ": the stored inputs are not JSON");
  return ApplyInputDelta(base, delta, where);
}

}  // namespace sssp::sweep
