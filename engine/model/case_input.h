// CaseInput: everything one SSSP case reads (manual §4.1-4.2), each value
// starting at the manual's compiled value. It is a plain value: copy it,
// compare it, hand it to the engine; nothing in it refers to a file.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/model/parameter_registry.h"

namespace sssp::model {

/// A parameter's name given when compiling, as a template argument:
/// `set.Get<"STEP">({k})`. The readers that run at every pass name their
/// parameters this way, so each name is looked up in the registry once per
/// process, not at every read.
template <std::size_t N>
struct ParameterName {
  char chars[N]{};
  constexpr ParameterName(const char (&name)[N]) { std::copy_n(name, N, chars); }
  constexpr std::string_view view() const { return std::string_view(chars, N - 1); }
};

/// The values of one NAMELIST block: one double per element of every
/// parameter of the block, laid out in registry order.
class ParameterSet {
 public:
  explicit ParameterSet(Block block);  ///< every element at its compiled value
  /// A copy holds the values, never the recording of reads (RecordReads).
  ParameterSet(const ParameterSet& other) : block_(other.block_), values_(other.values_) {}
  ParameterSet(ParameterSet&& other) noexcept
      : block_(other.block_), values_(std::move(other.values_)) {}
  ParameterSet& operator=(const ParameterSet& other) {
    block_ = other.block_;
    values_ = other.values_;
    return *this;
  }
  ParameterSet& operator=(ParameterSet&& other) noexcept {
    block_ = other.block_;
    values_ = std::move(other.values_);
    return *this;
  }

  Block block() const { return block_; }
  /// Every element of `spec` (which must belong to this block).
  std::span<const double> Values(const ParameterSpec& spec) const;
  std::span<double> Values(const ParameterSpec& spec);
  double Get(const ParameterSpec& spec, int flat_index) const;
  void Set(const ParameterSpec& spec, int flat_index, double value);

  /// Every element of the parameter `name` in storage order (an array's
  /// first subscript varies fastest); throws std::out_of_range for an unknown
  /// name. One look-up for a whole array, where Get would make one an element.
  std::span<const double> Values(std::string_view name) const { return Values(Spec(name)); }

  /// Convenience lookup by name and one-based subscripts, e.g.
  /// Get("C", {103}); throws std::out_of_range for an unknown name or subscript.
  double Get(std::string_view name, std::initializer_list<int> subscripts = {}) const;
  void Set(std::string_view name, std::initializer_list<int> subscripts, double value);
  /// Get by a name known when compiling: the same element, the same recorded
  /// read and the same std::out_of_range for an unknown name or subscript,
  /// with the name resolved to its spec once per process and block (the
  /// registry never changes).
  template <ParameterName Name>
  double Get(std::initializer_list<int> subscripts = {}) const {
    return ElementAt(NamedSpec<Name>(block_), subscripts);
  }

  /// Resets every element to the compiled value (SET0 of the original for $DATA3).
  void ResetToDefaults();
  bool IsDefault(const ParameterSpec& spec, int flat_index) const;

  bool operator==(const ParameterSet& other) const {
    return block_ == other.block_ && values_ == other.values_;
  }

  /// Every element of the block in registry order (a read that is not recorded).
  std::span<const double> storage() const { return values_; }
  /// The same, to write: element i of storage() (a write that is not recorded).
  std::span<double> mutable_storage() { return values_; }
  /// Records reads: while on, every element read through Get or the const
  /// Values has `reader` ORed into (*marks)[its storage index]; `marks` must
  /// have storage().size() entries and outlive the recording. Lets a caller
  /// rebuild only what read an element that changed (the trajectory inputs
  /// of a GIS trial). nullptr stops it.
  void RecordReads(std::vector<std::uint32_t>* marks, std::uint32_t reader) {
    read_marks_ = marks;
    reader_ = reader;
  }

 private:
  template <ParameterName Name>
  static const ParameterSpec& NamedSpec(Block block) {
    static const std::array<const ParameterSpec*, 3> specs = {
        ParameterRegistry::Get().Find(Block::kData3, Name.view()),
        ParameterRegistry::Get().Find(Block::kData2, Name.view()),
        ParameterRegistry::Get().Find(Block::kData1, Name.view())};
    const ParameterSpec* spec = specs[static_cast<std::size_t>(block)];
    if (spec == nullptr) ThrowUnknownName(block, Name.view());
    return *spec;
  }
  [[noreturn]] static void ThrowUnknownName(Block block, std::string_view name);
  double ElementAt(const ParameterSpec& spec, std::initializer_list<int> subscripts) const;
  const ParameterSpec& Spec(std::string_view name) const;
  void MarkRead(int first, int count) const;

  Block block_;
  std::vector<double> values_;
  std::vector<std::uint32_t>* read_marks_ = nullptr;
  std::uint32_t reader_ = 0;
};

/// A run of consecutive elements [first, end) that differ from a base set.
struct ElementRun {
  int first = 0;
  int end = 0;
};

/// The runs of elements of `spec` whose values in `set` differ from `base`,
/// as the writers (JSON, punch) group them: serial runs for tables and
/// section arrays; one element a run for arrays whose elements are distinct
/// coefficients (those with element notes, such as C, K, MR, STGV), so that
/// "C(68)" is written under its own name.
std::vector<ElementRun> ChangedRuns(const ParameterSet& set, const ParameterSet& base,
                                    const ParameterSpec& spec);

/// The print and punch flags of the IOS card (manual §4.1.2.2-4.1.2.3).
struct PrintFlags {
  int MPRNTO = 0;  ///< 1 = print the orbiter $DATA3 input
  int MPRNTB = 0;  ///< 1 = print the booster $DATA3 input
  int MPNCHO = 0;  ///< 1 = punch the cleaned orbiter $DATA3 block
  int MPNCHB = 0;  ///< 1 = punch the cleaned booster $DATA3 block
  bool operator==(const PrintFlags& other) const = default;
};

/// MPRNT, the internal flag that prints the $DATA2 input, from the IOS card
/// (manual §4.1.2.2 table): MPRNTB when the booster block is read, else MPRNTO
/// when the orbiter block is read, else 0. A JSON case has no JO/JB and
/// prints $DATA2 as a first case (JO=JB=1) would: MPRNTB.
int EffectiveMprnt(int jo, int jb, int mprnto, int mprntb);

/// One SSSP case: title, print flags and the four NAMELIST blocks.
struct CaseInput {
  CaseInput();

  std::string title;  ///< columns 2-60 of the TITLES card before the booster block
  PrintFlags print;
  ParameterSet orbiter;     ///< $DATA3, orbiter weight/volume data
  ParameterSet booster;     ///< $DATA3, booster weight/volume data
  ParameterSet synthesis;   ///< $DATA2, synthesis driver data
  ParameterSet trajectory;  ///< $DATA1, GTSM trajectory data

  bool operator==(const CaseInput& other) const = default;
};

/// Scope names used by JSON cases and study variables: "orbiter", "booster",
/// "synthesis", "trajectory".
enum class Scope { kOrbiter, kBooster, kSynthesis, kTrajectory };
std::string_view ScopeName(Scope scope);
Block ScopeBlock(Scope scope);
ParameterSet& ScopeSet(CaseInput& input, Scope scope);
const ParameterSet& ScopeSet(const CaseInput& input, Scope scope);
inline constexpr Scope kAllScopes[] = {Scope::kOrbiter, Scope::kBooster, Scope::kSynthesis,
                                       Scope::kTrajectory};

}  // namespace sssp::model
