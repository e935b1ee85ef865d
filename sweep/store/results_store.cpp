#include "sweep/store/results_store.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "engine/version/build_info.h"
#include "sweep/store/schema_migration.h"
#include "sweep/study/case_rows.h"

namespace sssp::sweep {
namespace {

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
  // A schema-1 database is converted once by the first sssp that opens it.
  const DatabaseIdentity found = ProbeDatabase(path);
  RefuseForeign(found, path);
  const int version = found.kind == DatabaseIdentity::Kind::kOurs ? found.schema_version : 0;
  std::string note;
  if (version == 1) {
    if (access(path.c_str(), W_OK) != 0) {
      throw StoreError(path.string() +
                       ": a results database of schema 1 (sssp 0.1.0) in a place this sssp "
                       "cannot write: copy it somewhere writable, where it is converted");
    }
    note = ResultsStore(path).open_note();
  }
  auto store = std::unique_ptr<ResultsStore>(
      new ResultsStore(std::make_unique<Connection>(path, OpenMode::kReadOnly), false));
  store->open_note_ = std::move(note);
  return store;
}

ResultsStore::~ResultsStore() = default;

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
    if (!ReadableAsIs(version)) {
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
  open_note_ = MigrateSchema(*db_, version);
  RecordWriterVersion(*db_, GetBuildInfo().version);
}

RegisterResult ResultsStore::RegisterStudy(const Study& study, const Expansion& expansion,
                                           const RegisterOptions& options) {
  CaseRows rows(study, expansion);
  return sweep::RegisterStudy(*db_, rows, options);
}

}  // namespace sssp::sweep
