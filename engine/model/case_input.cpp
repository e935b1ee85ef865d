#include "engine/model/case_input.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/model/compiled_parameters.h"

namespace sssp::model {

ParameterSet::ParameterSet(Block block) : block_(block) { ResetToDefaults(); }

void ParameterSet::ResetToDefaults() {
  // The block's compiled values in storage order: no registry needed.
  const std::span<const double> defaults = compiled::Defaults(block_);
  values_.assign(defaults.begin(), defaults.end());
}

std::span<const double> ParameterSet::Values(const ParameterSpec& spec) const {
  if (read_marks_) MarkRead(spec.offset, spec.element_count());
  return std::span<const double>(values_).subspan(static_cast<size_t>(spec.offset),
                                                  static_cast<size_t>(spec.element_count()));
}

std::span<double> ParameterSet::Values(const ParameterSpec& spec) {
  return std::span<double>(values_).subspan(static_cast<size_t>(spec.offset),
                                            static_cast<size_t>(spec.element_count()));
}

void ParameterSet::MarkRead(int first, int count) const {
  for (int i = first; i < first + count; ++i) (*read_marks_)[static_cast<size_t>(i)] |= reader_;
}

double ParameterSet::Get(const ParameterSpec& spec, int flat_index) const {
  if (read_marks_) MarkRead(spec.offset + flat_index, 1);
  return values_[static_cast<size_t>(spec.offset + flat_index)];
}

void ParameterSet::Set(const ParameterSpec& spec, int flat_index, double value) {
  values_[static_cast<size_t>(spec.offset + flat_index)] = value;
}

bool ParameterSet::IsDefault(const ParameterSpec& spec, int flat_index) const {
  return Get(spec, flat_index) == spec.defaults[static_cast<size_t>(flat_index)];
}

namespace {

// The readers that run every pass (the section settings, the stage inputs)
// name their parameters by literals: the same few hundred names at the same
// addresses, each looked up thousands of times a case. A small table per
// thread remembers which spec the characters at an address named; a hit is
// taken only when the spec's own name equals the characters given, so a
// buffer that now holds another name is looked up afresh, and a name given
// in lower case is always looked up (the registry upper-cases it).
struct NameMemoEntry {
  const char* data = nullptr;
  std::size_t size = 0;
  const ParameterSpec* spec = nullptr;
};
constexpr std::size_t kNameMemoSlots = 1024;  // a power of two
using NameMemo = std::array<NameMemoEntry, kNameMemoSlots>;
// Made at a thread's first look-up: a table of 24 KB in static TLS would be
// cleared for every thread, and at every process start, whether it looks up
// a name or not.
thread_local std::unique_ptr<NameMemo> name_memo;

}  // namespace

const ParameterSpec& ParameterSet::Spec(std::string_view name) const {
  const auto address = reinterpret_cast<std::uintptr_t>(name.data());
  if (!name_memo) name_memo = std::make_unique<NameMemo>();
  NameMemoEntry& memo =
      (*name_memo)[(address ^ (address >> 10) ^ static_cast<std::size_t>(block_)) &
                   (kNameMemoSlots - 1)];  // literals lie bytes apart: the low bits differ
  if (memo.data == name.data() && memo.size == name.size() && memo.spec != nullptr &&
      memo.spec->block == block_ && memo.spec->name == name) {
    return *memo.spec;
  }
  const ParameterSpec* spec = ParameterRegistry::Get().Find(block_, name);
  if (!spec) ThrowUnknownName(block_, name);
  memo = {name.data(), name.size(), spec};
  return *spec;
}

void ParameterSet::ThrowUnknownName(Block block, std::string_view name) {
  throw std::out_of_range("no parameter " + std::string(name) + " in $" +
                          std::string(BlockName(block)));
}

double ParameterSet::Get(std::string_view name, std::initializer_list<int> subscripts) const {
  return ElementAt(Spec(name), subscripts);
}

double ParameterSet::ElementAt(const ParameterSpec& spec,
                               std::initializer_list<int> subscripts) const {
  // Most per-pass reads are a scalar or one section's element: their flat
  // index without FlatIndex's loop (the same index, the same bounds).
  if (subscripts.size() == spec.extents.size()) {
    if (subscripts.size() == 0) return Get(spec, 0);
    if (subscripts.size() == 1) {
      const int k = *subscripts.begin();
      if (k >= 1 && k <= spec.extents[0]) return Get(spec, k - 1);
    }
  }
  auto flat = spec.FlatIndex(std::span<const int>(subscripts.begin(), subscripts.size()));
  if (!flat) throw std::out_of_range("subscript outside " + spec.DeclaredName());
  return Get(spec, *flat);
}

void ParameterSet::Set(std::string_view name, std::initializer_list<int> subscripts, double value) {
  const ParameterSpec& spec = Spec(name);
  auto flat = spec.FlatIndex(std::span<const int>(subscripts.begin(), subscripts.size()));
  if (!flat) throw std::out_of_range("subscript outside " + spec.DeclaredName());
  Set(spec, *flat, value);
}

std::vector<ElementRun> ChangedRuns(const ParameterSet& set, const ParameterSet& base,
                                    const ParameterSpec& spec) {
  const auto values = set.Values(spec);
  const auto old = base.Values(spec);
  const int n = spec.element_count();
  const bool split = !spec.element_notes.empty();
  std::vector<ElementRun> runs;
  for (int i = 0; i < n;) {
    if (values[static_cast<size_t>(i)] == old[static_cast<size_t>(i)]) {
      ++i;
      continue;
    }
    int end = i + 1;
    while (!split && end < n && values[static_cast<size_t>(end)] != old[static_cast<size_t>(end)]) {
      ++end;
    }
    runs.push_back({i, end});
    i = end;
  }
  return runs;
}

int EffectiveMprnt(int jo, int jb, int mprnto, int mprntb) {
  if (jb != 0) return mprntb;
  if (jo != 0) return mprnto;
  return 0;
}

CaseInput::CaseInput()
    : orbiter(Block::kData3),
      booster(Block::kData3),
      synthesis(Block::kData2),
      trajectory(Block::kData1) {}

std::string_view ScopeName(Scope scope) {
  switch (scope) {
    case Scope::kOrbiter: return "orbiter";
    case Scope::kBooster: return "booster";
    case Scope::kSynthesis: return "synthesis";
    case Scope::kTrajectory: return "trajectory";
  }
  return "?";
}

Block ScopeBlock(Scope scope) {
  switch (scope) {
    case Scope::kOrbiter:
    case Scope::kBooster: return Block::kData3;
    case Scope::kSynthesis: return Block::kData2;
    case Scope::kTrajectory: return Block::kData1;
  }
  return Block::kData1;
}

ParameterSet& ScopeSet(CaseInput& input, Scope scope) {
  switch (scope) {
    case Scope::kOrbiter: return input.orbiter;
    case Scope::kBooster: return input.booster;
    case Scope::kSynthesis: return input.synthesis;
    case Scope::kTrajectory: return input.trajectory;
  }
  return input.trajectory;
}

const ParameterSet& ScopeSet(const CaseInput& input, Scope scope) {
  return ScopeSet(const_cast<CaseInput&>(input), scope);
}

}  // namespace sssp::model
