// Registering a study in a results database: storing it and its cases as
// pending, or checking the stored one against it (digest, variables, base,
// shard, warm start, engine version) and resuming, extending or rerunning
// it. One transaction; what is refused changes nothing. The rows come made
// (sweep/study/case_rows.h): registration decides, the registry inserts.
#pragma once

#include <cstdint>
#include <string>

#include "sweep/store/sqlite.h"
#include "sweep/study/case_rows.h"
#include "sweep/study/shard.h"

namespace sssp::sweep {

/// What registering a study found.
enum class Registration {
  kNew,       ///< the study was not stored: it and all its cases are added as pending
  kSame,      ///< stored with the same digest: resume
  kExtended,  ///< stored with another digest and extend was asked: new cases added
  kRerun,     ///< stored by another engine version and rerun was asked: every case pending again
  kRefused,   ///< nothing changed: see message (exit 2)
};

struct RegisterOptions {
  bool extend = false;         ///< accept a changed design with the same variables and base
  bool rerun = false;          ///< accept another engine version: every case is evaluated again
  std::string engine_version;  ///< the version that will evaluate (Provenance::sssp_version)
  /// The cases this database holds: a shard (count > 1) registers only the
  /// placements whose index it holds; a stored study registered as another
  /// shard, or as the whole study, is refused. extend cannot be combined with it.
  Shard shard;
};

struct RegisterResult {
  Registration outcome = Registration::kNew;
  std::int64_t study_id = 0;
  std::string message;  ///< for kRefused: what differs and what to do
  /// Else, when non-empty: what the run should say before it starts (a
  /// --rerun that found every stored case from this engine already).
  std::string note;
  std::int64_t added_cases = 0;
  std::int64_t total_cases = 0;  ///< stored cases of the study after registration
};

/// Registers `rows.study()` on `db` (see Registration), taking its cases
/// from `rows` a piece at a time. Throws StoreError.
RegisterResult RegisterStudy(Connection& db, CaseRows& rows, const RegisterOptions& options);

}  // namespace sssp::sweep
