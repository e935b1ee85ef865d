#include "engine/model/case_input.h"

#include <stdexcept>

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

const ParameterSpec& ParameterSet::Spec(std::string_view name) const {
  const ParameterSpec* spec = ParameterRegistry::Get().Find(block_, name);
  if (!spec) {
    throw std::out_of_range("no parameter " + std::string(name) + " in $" +
                            std::string(BlockName(block_)));
  }
  return *spec;
}

double ParameterSet::Get(std::string_view name, std::initializer_list<int> subscripts) const {
  const ParameterSpec& spec = Spec(name);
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
