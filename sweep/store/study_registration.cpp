#include "sweep/store/study_registration.h"

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <vector>

#include "sweep/store/schema_migration.h"
#include "sweep/store/study_registry.h"
#include "sweep/study/study_changes.h"

namespace sssp::sweep {
namespace {

// One registration: each step either goes on (nullopt) or is the refusal,
// whose message the result carries; a refusal rolls the transaction back.
class Registrar {
 public:
  Registrar(Connection& db, CaseRows& rows, const RegisterOptions& options)
      : db_(db),
        registry_(db),
        rows_(rows),
        study_(rows.study()),
        record_(RecordOf(study_)),
        table_(StudyRegistry::TableName(study_.name)),
        options_(options) {}

  RegisterResult Run();

 private:
  using Refusal = std::optional<std::string>;

  Refusal CheckColumns() const;
  Refusal CheckStoredAlike(const StoredStudyRow& stored) const;
  void RegisterNew();
  Refusal Resume(const StoredStudyRow& stored);
  Refusal CheckExtension(const StoredStudyRow& stored, const std::string& digest) const;
  /// Inserts every row from case_index `next` on (StudyRegistry::InsertPendingCases);
  /// returns the rows added.
  std::int64_t InsertRows(std::int64_t next, bool keep_positions);

  Connection& db_;
  StudyRegistry registry_;
  CaseRows& rows_;
  const Study& study_;
  const StudyRecord record_;
  const std::string table_;
  const RegisterOptions& options_;
  RegisterResult out_;
};

RegisterResult Registrar::Run() {
  auto refused = [&](std::string message) {
    out_.outcome = Registration::kRefused;
    out_.message = std::move(message);
    return out_;
  };
  if (Refusal why = CheckColumns()) return refused(*why);
  Transaction transaction(db_);
  const std::optional<StoredStudyRow> stored =
      registry_.FindByCanonicalName(StudyRegistry::CanonicalName(study_.name));
  if (stored) {
    out_.study_id = stored->study_id;
    if (Refusal why = CheckStoredAlike(*stored)) return refused(*why);
    if (Refusal why = Resume(*stored)) return refused(*why);
  } else {
    RegisterNew();
  }
  out_.total_cases = registry_.CaseCount(table_);
  transaction.Commit();
  return out_;
}

// Every variable names a column: valid, and distinct as SQLite compares them.
Registrar::Refusal Registrar::CheckColumns() const {
  std::set<std::string> seen;
  for (const Variable& v : study_.variables) {
    std::string why;
    if (!IsValidVariableName(v.name, &why)) return "variable '" + v.name + "': " + why;
  }
  for (const Variable& v : study_.variables) {
    if (!seen.insert(LowerAscii(v.name)).second)
      return "two variables are named '" + v.name + "' (column names do not tell case apart)";
  }
  if (options_.extend && options_.shard.count > 1) {
    return std::string(
        "--extend cannot be combined with --shard: extend the whole study, then shard it into "
        "new databases");
  }
  return std::nullopt;
}

// The stored study is this one by its name, its shard and its warm start.
Registrar::Refusal Registrar::CheckStoredAlike(const StoredStudyRow& stored) const {
  if (stored.name != study_.name) {
    return "study '" + study_.name + "' would share the table " + table_ +
           " with the stored study '" + stored.name +
           "' (names are compared in lower case, with every character outside "
           "[a-z0-9] as '_'): give it another name or database";
  }
  if (!(stored.shard == options_.shard)) {
    auto as = [](const Shard& s) {
      return s.count > 1 ? "as shard " + s.Name() : std::string("as the whole study");
    };
    auto with = [](const Shard& s) {
      return s.count > 1 ? "with --shard " + s.Name() : std::string("without --shard");
    };
    return "study '" + study_.name + "' is stored here " + as(stored.shard) + ", not " +
           as(options_.shard) + ": run it " + with(stored.shard) + ", or into another database";
  }
  if (stored.warm_start != record_.warm_start) {
    auto how = [](const std::string& w) {
      return w == WarmStartModeName(WarmStartMode::kBase)
                 ? std::string(
                       "warm (warm_start \"base\": every case seeded from the "
                       "base case's converged state)")
                 : std::string("cold (warm_start \"off\")");
    };
    return "study '" + study_.name + "' is stored here as run " + how(stored.warm_start) +
           ", and this run is " + how(record_.warm_start) +
           ": warm- and cold-started results never share a study. Run it with --warm-start " +
           stored.warm_start + ", or into another database";
  }
  return std::nullopt;
}

void Registrar::RegisterNew() {
  out_.study_id = registry_.InsertStudy(record_, options_.engine_version, options_.shard);
  registry_.CreateCaseTable(table_, record_.variables);
  out_.added_cases = InsertRows(0, true);
  if (options_.shard.count > 1) {
    // Every placement was inserted, so that a repeated identity keeps its
    // first index as in the whole study; the other shards' rows go.
    out_.added_cases -= registry_.DeleteOtherShards(table_, options_.shard);
  }
  registry_.SetDigest(out_.study_id, rows_.DigestOfRowsTaken());
  out_.outcome = Registration::kNew;
}

Registrar::Refusal Registrar::Resume(const StoredStudyRow& stored) {
  if (stored.engine_version != options_.engine_version) {
    if (!options_.rerun) {
      return "study '" + study_.name + "' was evaluated by sssp " + stored.engine_version +
             " and this is sssp " + options_.engine_version +
             ": results of two engines never share a study. Run it into a new database, or with "
             "--rerun to evaluate every case again under sssp " +
             options_.engine_version + " into this study";
    }
    ResetForRerun(db_, out_.study_id, table_, options_.engine_version);
    out_.outcome = Registration::kRerun;
  } else {
    out_.outcome = Registration::kSame;
    if (options_.rerun) {
      out_.note = "--rerun: every stored case of study '" + study_.name +
                  "' was evaluated by this engine already (sssp " + stored.engine_version +
                  "): none is evaluated again, only the pending cases run. --rerun evaluates a "
                  "study again after an engine change";
    }
  }
  // The same key places the same cases: no expansion needed.
  const std::string digest = stored.key == record_.key ? stored.digest : rows_.Digest();
  if (stored.digest == digest) {
    if (stored.key != record_.key) registry_.SetKey(out_.study_id, record_.key);
    return std::nullopt;
  }
  if (Refusal why = CheckExtension(stored, digest)) return why;
  registry_.SetDefinition(out_.study_id, record_, digest);
  const std::int64_t next = registry_.NextCaseIndex(table_);
  out_.added_cases = InsertRows(next, next == 0);
  if (out_.outcome == Registration::kSame) out_.outcome = Registration::kExtended;
  return std::nullopt;
}

// A stored study of another digest is extended only when asked, and only
// where its stored cases keep their meaning beside the new ones.
Registrar::Refusal Registrar::CheckExtension(const StoredStudyRow& stored,
                                             const std::string& digest) const {
  if (!options_.extend) {
    return "study '" + study_.name + "' is already stored with another definition (digest " +
           stored.digest + ", this one " + digest +
           "): run it with --extend to add the new cases and keep the stored ones, or give it "
           "another name or database";
  }
  const std::string variables = nlohmann::ordered_json(record_.variables).dump();
  if (stored.variables != variables) {
    return "--extend cannot change the variables of study '" + study_.name + "' (stored " +
           stored.variables + ", this one " + variables +
           "): give the changed study another name or database";
  }
  if (!stored.base_identity.empty() && stored.base_identity != record_.base_identity) {
    return "--extend cannot change the base case of study '" + study_.name + "' (stored identity " +
           stored.base_identity + ", this one " + record_.base_identity +
           "): cases of two bases would look alike; give it another name or database";
  }
  const std::string changed = ChangedBeyondLevels(
      ReadStoredStudy(stored.name, stored.definition, stored.base_input, db_.path()), study_);
  if (!changed.empty()) {
    return "--extend adds new levels only, and study '" + study_.name + "' changed " + changed +
           ": its stored cases would mean something else beside the new ones; give the changed "
           "study another name or database";
  }
  return std::nullopt;
}

std::int64_t Registrar::InsertRows(std::int64_t next, bool keep_positions) {
  std::int64_t added = 0;
  std::vector<CaseRow> piece;
  while (rows_.Next(&piece)) {
    added += registry_.InsertPendingCases(table_, record_.variables, piece, keep_positions, &next);
  }
  return added;
}

}  // namespace

RegisterResult RegisterStudy(Connection& db, CaseRows& rows, const RegisterOptions& options) {
  return Registrar(db, rows, options).Run();
}

}  // namespace sssp::sweep
