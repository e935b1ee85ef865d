#include "sweep/store/sqlite.h"

#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <system_error>

namespace sssp::sweep {
namespace {

// A file: URI for sqlite3_open_v2 (percent-encoding what URIs reserve).
std::string FileUri(const std::filesystem::path& path, const char* query) {
  const std::string text = std::filesystem::absolute(path).string();
  std::string out = "file:";
  for (unsigned char c : text) {
    if (c == '%' || c == '?' || c == '#' || c < 0x20 || c == ' ') {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "?" + query;
}

bool DirectoryWritable(const std::filesystem::path& path) {
  std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
  return access(dir.c_str(), W_OK) == 0;
}

// Whether the file's header says WAL mode (bytes 18 and 19, the file format
// write and read versions, are 2; 1 is a rollback journal).
bool HeaderSaysWal(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  char header[20] = {};
  if (!file.read(header, sizeof header)) return false;
  return std::string_view(header, 16) == std::string_view("SQLite format 3\0", 16) &&
         header[18] == 2 && header[19] == 2;
}

}  // namespace

Connection::Connection(const std::filesystem::path& path, OpenMode mode, int busy_timeout_ms)
    : path_(path) {
  std::string target = path.string();
  int flags = SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_URI;
  if (mode == OpenMode::kReadWrite) {
    flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
    target = FileUri(path, "mode=rwc");
  } else {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      throw StoreError(path.string() + ": no such database");
    flags |= SQLITE_OPEN_READONLY;
    const bool wal_files = std::filesystem::exists(path.string() + "-shm", ec);
    if (mode == OpenMode::kProbe && !wal_files &&
        !std::filesystem::exists(path.string() + "-wal", ec) && HeaderSaysWal(path)) {
      target = FileUri(path, "mode=ro&immutable=1");
    } else if (DirectoryWritable(path) || wal_files) {
      target = FileUri(path, "mode=ro");
    } else {
      // No -shm can be made here for a WAL database: read the file as it
      // stands (a writer that closed cleanly left everything in it).
      target = FileUri(path, "mode=ro&immutable=1");
      read_only_note_ = "note: " + path.string() +
                        " is in a read-only place: opened immutable (changes of a writer still"
                        " running elsewhere are not seen)";
    }
  }
  const int opened = sqlite3_open_v2(target.c_str(), &db_, flags, nullptr);
  if (opened != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    const int code = db_ ? sqlite3_extended_errcode(db_) : opened;
    sqlite3_close(db_);
    db_ = nullptr;
    throw StoreError(path.string() + ": cannot open the database: " + why, code);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, busy_timeout_ms);
}

Connection::~Connection() { sqlite3_close_v2(db_); }

void Connection::Exec(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error ? error : sqlite3_errmsg(db_);
    sqlite3_free(error);
    throw StoreError(path_.string() + ": " + why, sqlite3_extended_errcode(db_));
  }
}

std::int64_t Connection::LastInsertRowId() const { return sqlite3_last_insert_rowid(db_); }
int Connection::Changes() const { return sqlite3_changes(db_); }
bool Connection::InTransaction() const { return sqlite3_get_autocommit(db_) == 0; }

void Connection::SetForeignKeys(bool on) {
  if (InTransaction()) {
    throw StoreError(path_.string() +
                     ": PRAGMA foreign_keys inside a transaction (SQLite ignores it there)");
  }
  Exec(on ? "PRAGMA foreign_keys = ON" : "PRAGMA foreign_keys = OFF");
}

void Connection::Fail(const std::string& what) const {
  throw StoreError(path_.string() + ": " + what + ": " + sqlite3_errmsg(db_),
                   sqlite3_extended_errcode(db_));
}

void Connection::Fail(const std::string& what, int extended_code) const {
  throw StoreError(path_.string() + ": " + what + ": " + sqlite3_errstr(extended_code),
                   extended_code);
}

Statement::Statement(Connection& db, const std::string& sql) : db_(db) {
  if (sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
    sqlite3_finalize(stmt_);
    stmt_ = nullptr;
    db.Fail("cannot prepare a statement");
  }
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement& Statement::Bound(int rc, int index) {
  if (rc != SQLITE_OK) db_.Fail("cannot bind parameter ?" + std::to_string(index), rc);
  return *this;
}

Statement& Statement::Bind(int index, std::string_view text) {
  // Not a size_t past INT_MAX: sqlite3_bind_text64 refuses it with SQLITE_TOOBIG.
  return Bound(
      sqlite3_bind_text64(stmt_, index, text.data(), text.size(), SQLITE_TRANSIENT, SQLITE_UTF8),
      index);
}

Statement& Statement::BindUncopied(int index, std::string_view text) {
  return Bound(
      sqlite3_bind_text64(stmt_, index, text.data(), text.size(), SQLITE_STATIC, SQLITE_UTF8),
      index);
}

Statement& Statement::Bind(int index, std::int64_t value) {
  return Bound(sqlite3_bind_int64(stmt_, index, value), index);
}

Statement& Statement::Bind(int index, double value) {
  if (!std::isfinite(value)) return BindNull(index);
  return Bound(sqlite3_bind_double(stmt_, index, value), index);
}

Statement& Statement::Bind(int index, std::optional<double> value) {
  return value ? Bind(index, *value) : BindNull(index);
}

Statement& Statement::BindNull(int index) { return Bound(sqlite3_bind_null(stmt_, index), index); }

void Statement::Reset() { sqlite3_reset(stmt_); }

void Statement::ClearBindings() { sqlite3_clear_bindings(stmt_); }

bool Statement::Step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  const std::string why = sqlite3_errmsg(db_.handle());
  const int code = sqlite3_extended_errcode(db_.handle());
  sqlite3_reset(stmt_);
  throw StoreError(db_.path().string() + ": " + why, code);
}

void Statement::Run() {
  while (Step()) {
  }
  sqlite3_reset(stmt_);
}

std::string Statement::Text(int column) const {
  const unsigned char* text = sqlite3_column_text(stmt_, column);
  return text ? std::string(reinterpret_cast<const char*>(text),
                            static_cast<size_t>(sqlite3_column_bytes(stmt_, column)))
              : std::string();
}
std::int64_t Statement::Int(int column) const { return sqlite3_column_int64(stmt_, column); }
double Statement::Double(int column) const { return sqlite3_column_double(stmt_, column); }
bool Statement::IsNull(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}
std::optional<double> Statement::OptionalDouble(int column) const {
  if (IsNull(column)) return std::nullopt;
  return Double(column);
}
Transaction::Transaction(Connection& db, TransactionKind kind) : db_(db) {
  db_.Exec(kind == TransactionKind::kImmediate ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED");
}

Transaction::~Transaction() { Rollback(); }

void Transaction::Commit() {
  try {
    db_.Exec("COMMIT");
  } catch (const StoreError&) {
    Rollback();
    throw;
  }
  open_ = false;
}

void Transaction::Rollback() noexcept {
  if (!open_) return;
  open_ = false;
  // After a full disk SQLite may have rolled back already: nothing is left to undo.
  if (!db_.InTransaction()) return;
  try {
    db_.Exec("ROLLBACK");
  } catch (const StoreError&) {
    // The failure that ended the transaction is the one to report.
  }
}

std::string QuotedIdentifier(std::string_view identifier) {
  std::string out = "\"";
  for (char c : identifier) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace sssp::sweep
