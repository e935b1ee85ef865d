// The SQLite layer under the store: its one transaction type, its errors
// carrying SQLite's extended result code (a busy database, a broken
// constraint and a bad bind are told apart), and the pragma SQLite ignores
// inside a transaction refused there.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include "sweep/store/sqlite.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

// The StoreError `body` throws (fails the test when it throws none).
template <typename Body>
StoreError ErrorOf(Body&& body) {
  try {
    body();
  } catch (const StoreError& e) {
    return e;
  }
  ADD_FAILURE() << "no StoreError";
  return StoreError("none");
}

std::int64_t CountRows(Connection& db) {
  Statement count(db, "SELECT COUNT(*) FROM t");
  count.Step();
  return count.Int(0);
}

// An uncopied bind stores what a copying one stores, byte for byte (an
// embedded NUL included), from the caller's storage at the step.
TEST(StoreSqlite, AnUncopiedBindStoresTheSameTextAsACopiedOne) {
  Connection db(testing::ScratchDir() / "uncopied.sqlite", OpenMode::kReadWrite);
  db.Exec("CREATE TABLE t (copied TEXT, uncopied TEXT)");
  const std::string text("row \"one\"\0after", 16);
  Statement insert(db, "INSERT INTO t VALUES (?1, ?2)");
  insert.Bind(1, text).BindUncopied(2, text).Run();
  Statement read(db, "SELECT copied, uncopied, copied = uncopied FROM t");
  ASSERT_TRUE(read.Step());
  EXPECT_EQ(read.Text(0), text);
  EXPECT_EQ(read.Text(1), text);
  EXPECT_EQ(read.Int(2), 1);
}

TEST(StoreSqlite, ABusyDatabaseReportsSqliteBusy) {
  const auto path = testing::ScratchDir() / "busy.sqlite";
  Connection writer(path, OpenMode::kReadWrite);
  writer.Exec("CREATE TABLE t (x INTEGER)");
  Connection other(path, OpenMode::kReadWrite, /*busy_timeout_ms=*/0);
  Transaction held(writer);
  const StoreError e = ErrorOf([&] { Transaction second(other); });
  EXPECT_EQ(e.primary_code(), SQLITE_BUSY) << e.what();
  EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
}

TEST(StoreSqlite, AConstraintErrorCarriesItsExtendedCode) {
  Connection db(testing::ScratchDir() / "unique.sqlite", OpenMode::kReadWrite);
  db.Exec("CREATE TABLE t (x INTEGER UNIQUE)");
  Statement insert(db, "INSERT INTO t (x) VALUES (?1)");
  insert.Bind(1, std::int64_t{7}).Run();
  const StoreError e = ErrorOf([&] { insert.Bind(1, std::int64_t{7}).Run(); });
  EXPECT_EQ(e.extended_code(), SQLITE_CONSTRAINT_UNIQUE) << e.what();
  EXPECT_EQ(e.primary_code(), SQLITE_CONSTRAINT);
}

TEST(StoreSqlite, ABindPastTheParametersIsAnError) {
  Connection db(testing::ScratchDir() / "bind.sqlite", OpenMode::kReadWrite);
  Statement select(db, "SELECT ?1");
  const StoreError e = ErrorOf([&] { select.Bind(2, std::int64_t{1}); });
  EXPECT_EQ(e.extended_code(), SQLITE_RANGE) << e.what();
  EXPECT_NE(std::string(e.what()).find("?2"), std::string::npos) << e.what();
  EXPECT_EQ(ErrorOf([&] { select.BindNull(0); }).extended_code(), SQLITE_RANGE);
}

TEST(StoreSqlite, ATransactionRollsBackUnlessCommitted) {
  Connection db(testing::ScratchDir() / "rollback.sqlite", OpenMode::kReadWrite);
  db.Exec("CREATE TABLE t (x INTEGER)");
  {
    Transaction dropped(db);
    db.Exec("INSERT INTO t VALUES (1)");
    EXPECT_TRUE(db.InTransaction());
  }
  EXPECT_FALSE(db.InTransaction());
  EXPECT_EQ(CountRows(db), 0);
  {
    Transaction kept(db);
    db.Exec("INSERT INTO t VALUES (1)");
    kept.Commit();
  }
  EXPECT_EQ(CountRows(db), 1);
  Transaction undone(db);
  db.Exec("INSERT INTO t VALUES (2)");
  undone.Rollback();
  undone.Rollback();  // a second rollback is nothing
  EXPECT_EQ(CountRows(db), 1);
}

TEST(StoreSqlite, ADeferredTransactionTakesTheWriteLockOnlyAtItsFirstWrite) {
  const auto path = testing::ScratchDir() / "deferred.sqlite";
  Connection a(path, OpenMode::kReadWrite);
  a.Exec("PRAGMA journal_mode = WAL");  // as the store's: a writer commits beside a reader
  a.Exec("CREATE TABLE t (x INTEGER)");
  Connection b(path, OpenMode::kReadWrite, /*busy_timeout_ms=*/0);
  {
    Transaction reading(a, TransactionKind::kDeferred);
    EXPECT_EQ(CountRows(a), 0);
    Transaction writing(b);  // not busy: `a` holds no write lock yet
    writing.Commit();
  }
  Transaction immediate(a, TransactionKind::kImmediate);
  EXPECT_EQ(ErrorOf([&] { Transaction writing(b); }).primary_code(), SQLITE_BUSY);
}

TEST(StoreSqlite, ForeignKeysCannotBeSwitchedInsideATransaction) {
  Connection db(testing::ScratchDir() / "fk.sqlite", OpenMode::kReadWrite);
  db.SetForeignKeys(true);
  Transaction transaction(db);
  const StoreError e = ErrorOf([&] { db.SetForeignKeys(false); });
  EXPECT_NE(std::string(e.what()).find("foreign_keys"), std::string::npos) << e.what();
  transaction.Rollback();
  db.SetForeignKeys(false);
  Statement read(db, "PRAGMA foreign_keys");
  ASSERT_TRUE(read.Step());
  EXPECT_EQ(read.Int(0), 0);
}

}  // namespace
}  // namespace sssp::sweep
