// Study -> cases: the design places every variable, each case's inputs are
// resolved from the base, and its identity (sweep/identity) is computed.
// Expansion is lazy: case N is resolved when someone asks for it, so memory
// does not grow with the study's points (a Latin hypercube keeps its strata
// permutations, 4 bytes per sample and variable, at most 100 MB; a saltelli
// design checks its rows are distinct with 8 bytes per row, for a moment). Cases with the same
// identity collapse to the first. The order is the design's, independent of any later scheduling.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/case_input.h"
#include "sweep/identity/case_identity.h"
#include "sweep/study/case_role.h"
#include "sweep/study/sampling.h"
#include "sweep/study/study.h"

namespace sssp::sweep {

struct StudyCase {
  std::int64_t index = 0;  ///< position in the expansion (the design's order)
  std::string identity;    ///< CaseIdentity(input)
  model::CaseInput input;
  std::vector<double> values;  ///< one per study variable, in the variable's unit
  CaseRole role = CaseRole::kNone;
  int role_variable = -1;  ///< the variable a minus/plus case moves; i of a sample_ab case
};

/// Where a placement puts the study's variables, before its input is
/// resolved: a few numbers, which is what an MPI rank is sent of a case.
struct CasePlacement {
  std::int64_t index = 0;      ///< position in the expansion
  std::vector<double> values;  ///< one per study variable, in the variable's unit
  CaseRole role = CaseRole::kNone;
  int role_variable = -1;  ///< as StudyCase::role_variable
};

/// The input of a placed case: the study's base with the parameters of every
/// variable the placement moves (all of them, except in a one-at-a-time
/// design) written over, bit for bit the input Expansion::At resolves.
model::CaseInput PlacedInput(const Study& study, const CasePlacement& placement);
/// PlacedInput written into *input, whose storage is kept from call to call:
/// a caller that reuses one (a worker's) allocates nothing for the input.
void PlaceInput(const Study& study, const CasePlacement& placement, model::CaseInput* input);

/// The cases of a study, one at a time. Placement `index` in [0, size())
/// is the design's index-th point; two placements may resolve to the same
/// identity (a repeated level), and the store keeps the first.
class Expansion {
 public:
  explicit Expansion(const Study& study);
  std::int64_t size() const { return size_; }
  /// The case at placement `index`, resolved and with its identity.
  StudyCase At(std::int64_t index) const;
  /// Placement `index` alone: its values and role, without resolving its
  /// input or identity (At is Place, PlacedInput and the identity).
  CasePlacement Place(std::int64_t index) const;
  /// The identity of a resolved input (CaseIdentity, as At gives it).
  std::string Identify(const model::CaseInput& input) const { return identify_(input); }

 private:
  const Study& study_;
  /// Throws input::InputError when two rows of the saltelli design are one case.
  void CheckSaltelliRowsDistinct() const;

  CaseIdentifier identify_;  ///< identities, written again only where a case differs from the base
  std::int64_t size_ = 0;
  std::optional<LatinHypercubeDesign> latin_hypercube_;
  std::optional<SaltelliDesign> saltelli_;
  std::optional<SobolSequence> sobol_;
  std::vector<std::uint32_t> sobol_shift_;
};

/// Every case of a study, duplicates removed (for listings and small studies).
/// A saltelli design whose rows coincide throws input::InputError (its
/// A/B/A_B^i groups would break); so does constructing its Expansion.
std::vector<StudyCase> ExpandStudy(const Study& study);

/// A digest of what a study evaluates: its mode, budget, variable names, warm
/// start (only when on) and
/// the ordered identities of its placements. Two studies with the same
/// digest store the same rows; resume refuses a study whose digest changed.
/// Streams through the expansion: nothing is kept.
std::string StudyDigest(const Study& study, const Expansion& expansion);

/// StudyDigest built one placement at a time, for a pass that does more.
class StudyDigester {
 public:
  explicit StudyDigester(const Study& study);
  void Add(const std::string& identity);  ///< the next placement's identity
  std::string Hex() const;

 private:
  std::uint64_t hash_ = 0;
};

/// A digest of everything that places and resolves a study's cases (mode,
/// budget, each variable's definition, the design, the base case): two
/// studies with the same key expand to the same cases, so a resume can skip
/// the expansion. Cheap: it does not expand.
std::string StudyKey(const Study& study);

/// The elements where `input` differs from `base`, as a JSON object
/// {"orbiter.C(103)": 30000, ...} (plus "title" where it differs); an empty
/// object when none does.
nlohmann::ordered_json InputDelta(const model::CaseInput& input, const model::CaseInput& base);
/// InputDelta(input, base).dump() written into *text (replaced; its
/// capacity kept), or "" when the delta is empty: the same bytes, written
/// directly where no title differs, so a reused *text allocates nothing.
void WriteInputDelta(const model::CaseInput& input, const model::CaseInput& base,
                     std::string* text);
/// `base` with a delta of InputDelta applied. Throws input::InputError
/// naming `where` for an element that is not a manual parameter.
model::CaseInput ApplyInputDelta(const model::CaseInput& base, const nlohmann::ordered_json& delta,
                                 const std::string& where);

/// ApplyInputDelta for the stored text of a delta, into an input a worker
/// keeps from case to case: once its keys have been seen, a case allocates
/// nothing (the runner's share of a case's allocations, docs/performance.md).
/// The text WriteInputDelta writes (numbers, no title) is read by a strict
/// reader of that one shape; anything else (a title, an escape, a value that
/// is not a JSON number) goes through nlohmann and ApplyInputDelta, so the
/// input and every error are those of ApplyInputDelta(base, parse(text)).
class StoredDeltaApplier {
 public:
  /// `base` must outlive the applier.
  explicit StoredDeltaApplier(const model::CaseInput& base);
  /// `base` with the delta `text` applied, valid until the next call; the
  /// base itself for an empty text. Throws input::InputError naming `where`.
  const model::CaseInput& Apply(std::string_view text, const std::string& where);

 private:
  bool ApplyPlain(std::string_view text);
  const ParameterTarget* Target(std::string_view key);

  const model::CaseInput& base_;
  model::CaseInput input_;
  /// The keys met so far with their elements: a study's cases share a few.
  std::vector<std::pair<std::string, ParameterTarget>> targets_;
};

}  // namespace sssp::sweep
