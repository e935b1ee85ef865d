// What registering a study stores, made from the study and its expansion:
// the study's own record (its definition, base case and their digests), and
// a row per placement, resolved in parallel a piece at a time, its input as
// a delta from the base case, with the study's digest computed on the way.
// This is the domain work of registering a study; the store inserts what it
// is given (sweep/store/study_registration.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sweep/study/case_role.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"

namespace sssp::sweep {

/// The study's row of the `studies` table, as text.
struct StudyRecord {
  std::string name;
  std::string definition;              ///< the study document
  std::string key;                     ///< StudyKey: a resume with the same key skips the expansion
  std::string mode;                    ///< EvaluationModeName
  std::vector<std::string> variables;  ///< their names (= their columns), in study order
  std::string base_input;              ///< the base case as a JSON case
  std::string base_identity;           ///< CaseIdentity of the base case
  std::string warm_start;              ///< WarmStartModeName: "off" or "base"
};

/// The record of `study`.
StudyRecord RecordOf(const Study& study);

/// One placement as the store keeps it while it is pending.
struct CaseRow {
  std::string identity;        ///< CaseIdentity of the resolved input
  std::string inputs;          ///< InputDelta from the base as JSON text; "" when none
  std::vector<double> values;  ///< one per study variable, in the variable's unit
  CaseRole role = CaseRole::kNone;
  int role_variable = -1;  ///< as StudyCase::role_variable
};

/// The rows of a study's placements in the design's order, a piece at a
/// time: a resolved case is large, its row is not, so memory holds one piece.
class CaseRows {
 public:
  /// Placements resolved at once (and rows held) at most.
  static constexpr std::int64_t kPiece = 4096;

  /// Both must outlive the rows.
  CaseRows(const Study& study, const Expansion& expansion);

  const Study& study() const { return study_; }
  std::int64_t size() const { return expansion_.size(); }

  /// The next piece, replacing *piece; false, with *piece empty, after the last.
  bool Next(std::vector<CaseRow>* piece);
  /// StudyDigest of the placements Next has given: the study's digest once
  /// every piece has been taken.
  std::string DigestOfRowsTaken() const { return digester_.Hex(); }
  /// StudyDigest of the whole study, without making rows (identities only).
  std::string Digest() const { return StudyDigest(study_, expansion_); }

 private:
  const Study& study_;
  const Expansion& expansion_;
  StudyDigester digester_;
  std::int64_t next_ = 0;
};

}  // namespace sssp::sweep
