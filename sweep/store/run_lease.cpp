#include "sweep/store/run_lease.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "engine/version/build_info.h"
#include "sweep/store/case_status.h"
#include "sweep/store/schema_migration.h"

namespace sssp::sweep {
namespace {

using json = nlohmann::ordered_json;

// When process `pid` started: field 22 of /proc/PID/stat, in clock ticks
// since boot; nullopt where there is no such process or no /proc. On its own
// host a writer is dead as soon as its pid is gone or names a process that
// started at another time (the pid was reused).
std::optional<std::int64_t> ProcessStartTicks(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return std::nullopt;
  // Field 2, the command name, is in parentheses and may hold spaces or
  // parentheses itself: count from the last ')', which ends it (field 3 follows).
  const size_t end = text.rfind(')');
  if (end == std::string::npos) return std::nullopt;
  std::istringstream fields(text.substr(end + 1));
  std::string field;
  for (int number = 3; fields >> field; ++number) {
    if (number == 22) {
      try {
        return std::stoll(field);
      } catch (const std::exception&) {
        return std::nullopt;
      }
    }
  }
  return std::nullopt;
}

double UnixSeconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// The table and variables of a stored study (throws StoreError for no such study).
struct StudyTable {
  std::string table;
  std::vector<std::string> variables;
};

StudyTable TableOf(Connection& db, std::int64_t study_id) {
  Statement find(db, "SELECT table_name, variables FROM studies WHERE study_id = ?1");
  find.Bind(1, study_id);
  if (!find.Step())
    throw StoreError(db.path().string() + ": no study with id " + std::to_string(study_id));
  StudyTable out{find.Text(0), {}};
  const json variables = json::parse(find.Text(1), nullptr, false);
  if (variables.is_array()) {
    for (const json& v : variables) {
      if (v.is_string()) out.variables.push_back(v.get<std::string>());
    }
  }
  return out;
}

// Up to ?2 pending cases after case_index ?1 that satisfy `also`, in
// case_index order: case_index, identity, role, role_variable, inputs, then
// each variable's value. "+status" keeps SQLite walking the table from the
// cursor: with the status index it would sort every pending row for each
// piece, quadratic in the study's size.
std::string PendingSql(const StudyTable& study, const std::string& also) {
  std::string sql =
      "SELECT case_index, identity, COALESCE(role, ''), role_variable, COALESCE(inputs, '')";
  for (const std::string& v : study.variables) sql += ", " + QuotedIdentifier(v);
  return sql + " FROM " + QuotedIdentifier(study.table) +
         " WHERE +status = ?4 AND case_index > ?1"
         " AND (" +
         also + ") ORDER BY case_index LIMIT ?2";
}

std::int64_t CountPending(Connection& db, const std::string& table) {
  Statement pending(db, "SELECT COUNT(*) FROM " + QuotedIdentifier(table) + " WHERE status = ?1");
  pending.Bind(1, StatusText(CaseStatus::kPending));
  pending.Step();
  return pending.Int(0);
}

std::vector<PendingCase> ReadPending(Statement& select, const StudyTable& study) {
  std::vector<PendingCase> out;
  while (select.Step()) {
    PendingCase c;
    c.case_index = select.Int(0);
    c.identity = select.Text(1);
    c.role = ParseRole(select.Text(2)).value_or(CaseRole::kNone);
    if (!select.IsNull(3)) {
      const std::string variable = select.Text(3);
      for (size_t k = 0; k < study.variables.size(); ++k) {
        if (study.variables[k] == variable) c.role_variable = static_cast<int>(k);
      }
    }
    c.inputs = select.Text(4);
    c.values.resize(study.variables.size());
    for (size_t k = 0; k < c.values.size(); ++k)
      c.values[k] = select.OptionalDouble(static_cast<int>(5 + k));
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

std::string HostName() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) return "unknown";
  return host;
}

Provenance CurrentProvenance(int threads, int ranks) {
  Provenance p;
  const BuildInfo& build = GetBuildInfo();
  p.sssp_version = std::string(build.version);
  p.sssp_commit = std::string(build.commit);
  p.build_type = std::string(build.build_type);
  p.compiler = std::string(build.compiler);
  p.host = HostName();
  p.threads = threads;
  p.ranks = ranks;
  return p;
}

std::int64_t RunLease::StartRun(std::int64_t study_id, const Provenance& p) {
  Transaction transaction(db_);
  Statement writer(db_,
                   "INSERT INTO writers (study_id, host, pid, heartbeat_s, pid_start)"
                   " VALUES (?1, ?2, ?3, ?4, ?5)");
  writer.Bind(1, study_id)
      .Bind(2, p.host)
      .Bind(3, static_cast<std::int64_t>(getpid()))
      .Bind(4, UnixSeconds());
  if (const std::optional<std::int64_t> start = ProcessStartTicks(getpid()))
    writer.Bind(5, *start);
  else
    writer.BindNull(5);
  writer.Run();
  const std::int64_t writer_id = db_.LastInsertRowId();
  Statement update(db_, std::string("UPDATE studies SET status = 'running', sssp_version = ?2,"
                                    " sssp_commit = ?3, build_type = ?4, compiler = ?5,"
                                    " host = ?6, threads = ?7, ranks = ?8, started = ") +
                            kSqlNow + ", finished = NULL, updated = " + kSqlNow +
                            " WHERE study_id = ?1");
  update.Bind(1, study_id)
      .Bind(2, p.sssp_version)
      .Bind(3, p.sssp_commit)
      .Bind(4, p.build_type)
      .Bind(5, p.compiler)
      .Bind(6, p.host)
      .Bind(7, p.threads)
      .Bind(8, p.ranks);
  update.Run();
  transaction.Commit();
  return writer_id;
}

bool RunLease::FinishRun(std::int64_t study_id, std::int64_t writer_id, bool ran_clean) {
  // One transaction: two runs finishing together must not interleave their
  // "is anything left?" and their status, or the one that saw the other alive
  // could write "running" over the other's "complete".
  Transaction transaction(db_);
  Statement writer(
      db_, std::string("UPDATE writers SET finished = ") + kSqlNow + " WHERE writer_id = ?1");
  writer.Bind(1, writer_id).Run();
  // Cases claimed by this run and not stored are free again for any run.
  const std::string table = TableOf(db_, study_id).table;
  Statement release(db_,
                    "UPDATE " + QuotedIdentifier(table) + " SET claim = NULL WHERE claim = ?1");
  release.Bind(1, writer_id).Run();
  const bool complete = ran_clean && CountPending(db_, table) == 0;
  const char* status = complete                                ? "complete"
                       : OtherWriterAlive(study_id, writer_id) ? "running"
                                                               : "interrupted";
  Statement update(db_, std::string("UPDATE studies SET status = ?2, finished = ") + kSqlNow +
                            ", updated = " + kSqlNow + " WHERE study_id = ?1");
  update.Bind(1, study_id).Bind(2, std::string_view(status));
  update.Run();
  transaction.Commit();
  return complete;
}

void RunLease::Heartbeat(std::int64_t writer_id) {
  if (!heartbeat_)
    heartbeat_ = std::make_unique<Statement>(
        db_, "UPDATE writers SET heartbeat_s = ?2 WHERE writer_id = ?1");
  heartbeat_->Bind(1, writer_id).Bind(2, UnixSeconds()).Run();
}

Statement& RunLease::Prepared(const std::string& sql) {
  auto it = prepared_.find(sql);
  if (it == prepared_.end())
    it = prepared_.emplace(sql, std::make_unique<Statement>(db_, sql)).first;
  Statement& statement = *it->second;
  statement.Reset();
  statement.ClearBindings();
  return statement;
}

std::vector<PendingCase> RunLease::PendingCases(std::int64_t study_id, std::int64_t after_index,
                                                int max_cases) {
  const StudyTable study = TableOf(db_, study_id);
  Statement& select = Prepared(PendingSql(study, "1"));
  select.Bind(1, after_index).Bind(2, max_cases).Bind(4, StatusText(CaseStatus::kPending));
  std::vector<PendingCase> out = ReadPending(select, study);
  select.Reset();
  return out;
}

std::vector<PendingCase> RunLease::ClaimPending(std::int64_t study_id, std::int64_t writer_id,
                                                std::int64_t after_index, int max_cases) {
  const StudyTable study = TableOf(db_, study_id);
  Transaction transaction(db_);
  // Free: unclaimed, or claimed by a run that is gone. This run's own
  // claims are in flight (the cursor has passed them): never again.
  json live = json::array({writer_id});
  for (std::int64_t id : LiveWriters(study_id)) {
    if (id != writer_id) live.push_back(id);
  }
  const std::string live_text = live.dump();
  const std::string free = "claim IS NULL OR claim NOT IN (SELECT value FROM json_each(?3))";
  Statement& select = Prepared(PendingSql(study, free));
  select.Bind(1, after_index).Bind(2, max_cases).Bind(3, live_text);
  select.Bind(4, StatusText(CaseStatus::kPending));
  std::vector<PendingCase> out = ReadPending(select, study);
  select.Reset();
  if (!out.empty()) {
    // One statement claims the piece: inside this transaction the cases
    // from the piece's first case_index to its last that are pending and
    // free are exactly the ones read (the read took them in case_index
    // order, up to its limit), so no case outside it is claimed.
    Statement& claim = Prepared("UPDATE " + QuotedIdentifier(study.table) +
                                " SET claim = ?5 WHERE case_index BETWEEN ?1 AND ?2"
                                " AND +status = ?4 AND (" +
                                free + ")");
    claim.Bind(1, out.front().case_index).Bind(2, out.back().case_index).Bind(3, live_text);
    claim.Bind(4, StatusText(CaseStatus::kPending)).Bind(5, writer_id).Run();
  }
  transaction.Commit();
  return out;
}

std::vector<std::int64_t> RunLease::LiveWriters(std::int64_t study_id) {
  if (live_writers_sql_.empty()) {
    // A read-only database of sssp 0.2.0 has no pid_start: the heartbeat decides.
    live_writers_sql_ = std::string("SELECT writer_id, host, pid, heartbeat_s, ") +
                        (HasColumn(db_, "writers", "pid_start") ? "pid_start" : "NULL") +
                        " FROM writers WHERE study_id = ?1 AND finished IS NULL";
  }
  Statement& select = Prepared(live_writers_sql_);
  select.Bind(1, study_id);
  const std::string host = HostName();
  const double now = UnixSeconds();
  std::vector<std::int64_t> out;
  while (select.Step()) {
    bool alive = now - select.Double(3) < kLeaseSeconds;
    if (alive && select.Text(1) == host) {
      const std::int64_t pid = select.Int(2);
      const bool pid_exists = pid > 0 && pid <= std::numeric_limits<pid_t>::max() &&
                              (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
      alive = pid_exists;
      if (alive && !select.IsNull(4)) {
        const std::optional<std::int64_t> start = ProcessStartTicks(static_cast<pid_t>(pid));
        alive = !start || *start == select.Int(4);
      }
    }
    if (alive) out.push_back(select.Int(0));
  }
  select.Reset();
  return out;
}

std::int64_t RunLease::PendingCount(std::int64_t study_id) {
  return CountPending(db_, TableOf(db_, study_id).table);
}

std::int64_t RunLease::LastCaseIndex(std::int64_t study_id) {
  Statement last(db_, "SELECT COALESCE(MAX(case_index), -1) FROM " +
                          QuotedIdentifier(TableOf(db_, study_id).table));
  last.Step();
  return last.Int(0);
}

std::int64_t RunLease::CasesAfter(std::int64_t study_id, std::int64_t case_index) {
  Statement count(db_, "SELECT COUNT(*) FROM " + QuotedIdentifier(TableOf(db_, study_id).table) +
                           " WHERE case_index > ?1");
  count.Bind(1, case_index);
  count.Step();
  return count.Int(0);
}

bool RunLease::WriterAlive(std::int64_t study_id) { return !LiveWriters(study_id).empty(); }

bool RunLease::OtherWriterAlive(std::int64_t study_id, std::int64_t writer_id) {
  for (std::int64_t id : LiveWriters(study_id)) {
    if (id != writer_id) return true;
  }
  return false;
}

}  // namespace sssp::sweep
