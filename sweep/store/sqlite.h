// The one way the project talks to SQLite: a connection and its prepared
// statements, each finalized on scope exit, every failure a StoreError that
// names what was being done and SQLite's own message. The store, the
// analysis commands and the merge all go through it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace sssp::sweep {

/// The database cannot be opened, read or written (a disk or file problem,
/// or a file that is not a results database; exit 5).
class StoreError : public std::runtime_error {
 public:
  /// `extended_code`: SQLite's extended result code of the failure
  /// (sqlite3_extended_errcode), 0 where the failure is not SQLite's own.
  explicit StoreError(const std::string& message, int extended_code = 0)
      : std::runtime_error(message), extended_code_(extended_code) {}
  /// SQLITE_BUSY_SNAPSHOT, SQLITE_FULL, SQLITE_CORRUPT, SQLITE_CONSTRAINT_UNIQUE, ...:
  /// what a caller tells a busy database from a full disk or a damaged file by.
  int extended_code() const { return extended_code_; }
  /// The primary result code (SQLITE_BUSY, SQLITE_FULL, ...): the low byte of the extended one.
  int primary_code() const { return extended_code_ & 0xff; }

 private:
  int extended_code_ = 0;
};

/// How a connection opens its file.
enum class OpenMode {
  kReadWrite,  ///< create when absent; WAL
  kReadOnly,   ///< an existing file; where its directory cannot be written (no -shm can
               ///< be made beside a WAL database), opened immutable (see read_only_note)
  /// An existing file read only to tell what it is, leaving no trace: a
  /// reader of a WAL database makes its -wal and -shm files, so a WAL
  /// database with neither beside it (closed cleanly: the file holds
  /// everything) is opened immutable; else as kReadOnly.
  kProbe,
};

class Connection {
 public:
  Connection(const std::filesystem::path& path, OpenMode mode, int busy_timeout_ms = 10000);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  sqlite3* handle() const { return db_; }
  const std::filesystem::path& path() const { return path_; }
  /// Non-empty when the file was opened immutable because its place is read-only.
  const std::string& read_only_note() const { return read_only_note_; }

  /// Runs statements without results (no values: those are bound through a Statement).
  void Exec(const std::string& sql);
  std::int64_t LastInsertRowId() const;
  int Changes() const;
  /// Inside a transaction (not in autocommit mode).
  bool InTransaction() const;
  /// PRAGMA foreign_keys, which SQLite ignores inside a transaction: refused
  /// there (StoreError) rather than silently doing nothing.
  void SetForeignKeys(bool on);
  /// Throws StoreError naming `what`, with the connection's last failure
  /// (its message and sqlite3_extended_errcode).
  [[noreturn]] void Fail(const std::string& what) const;
  /// The same for a failure whose code `extended_code` SQLite returned
  /// without recording it on the connection.
  [[noreturn]] void Fail(const std::string& what, int extended_code) const;

 private:
  sqlite3* db_ = nullptr;
  std::filesystem::path path_;
  std::string read_only_note_;
};

class Statement {
 public:
  Statement(Connection& db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& Bind(int index, std::string_view text);  ///< SQLite keeps its own copy
  /// Binds `text` without copying it (SQLITE_STATIC): SQLite reads the
  /// caller's bytes when the statement steps. Only for text whose storage
  /// stays alive and unchanged until the last Step() or Run() of this
  /// binding, and until the parameter is bound again or the statement is
  /// reset for new bindings: each caller says in a comment why its text does.
  /// It spares the copy's allocation on every row.
  Statement& BindUncopied(int index, std::string_view text);
  Statement& Bind(int index, std::int64_t value);
  Statement& Bind(int index, int value) { return Bind(index, static_cast<std::int64_t>(value)); }
  Statement& Bind(int index, double value);  ///< a non-finite value binds NULL
  Statement& Bind(int index, std::optional<double> value);
  Statement& BindNull(int index);
  /// Ready to step again from the first row, bindings kept.
  void Reset();
  /// Every parameter NULL again (sqlite3_clear_bindings).
  void ClearBindings();
  /// True while a row is ready, false when done; throws on failure.
  bool Step();
  /// Steps a statement without results to its end, then resets it for new bindings.
  void Run();

  std::string Text(int column) const;
  std::int64_t Int(int column) const;
  double Double(int column) const;
  bool IsNull(int column) const;
  std::optional<double> OptionalDouble(int column) const;

 private:
  /// Throws StoreError for a bind that returned `rc` != SQLITE_OK.
  Statement& Bound(int rc, int index);

  Connection& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// How a transaction takes its locks.
enum class TransactionKind {
  /// BEGIN IMMEDIATE: the write lock now, so that what is read inside is
  /// still true when it is written (every transaction that writes).
  kImmediate,
  /// BEGIN DEFERRED: a consistent snapshot for reads; the write lock only
  /// at the first write.
  kDeferred,
};

/// The one way the project writes a transaction: begun on construction,
/// rolled back on destruction unless Commit() was called (a failure between
/// the two leaves nothing half written).
class Transaction {
 public:
  explicit Transaction(Connection& db, TransactionKind kind = TransactionKind::kImmediate);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  /// Throws StoreError when the commit fails; the transaction is then rolled back.
  void Commit();
  /// Rolls back now; never throws (after a full disk SQLite may have rolled back already).
  void Rollback() noexcept;

 private:
  Connection& db_;
  bool open_ = true;
};

/// The SQL expression of the current time, as every timestamp column holds
/// it (ISO 8601 UTC with milliseconds): part of the statement, not a value.
inline constexpr const char* kSqlNow = "strftime('%Y-%m-%dT%H:%M:%fZ', 'now')";

/// "name" with embedded quotes doubled: an SQL identifier.
std::string QuotedIdentifier(std::string_view identifier);

}  // namespace sssp::sweep
