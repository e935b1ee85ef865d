#include "engine/synthesis/warm_start.h"

#include <algorithm>
#include <optional>
#include <string>

#include "engine/model/parameter_registry.h"
#include "engine/trajectory/control_variables.h"

namespace sssp::synthesis {
namespace {

void Add(const model::ParameterSet& input, const model::ParameterSet& converged,
         const model::ParameterSpec* spec, int flat_index, std::vector<CarriedElement>* out) {
  const bool seen = std::any_of(out->begin(), out->end(), [&](const CarriedElement& e) {
    return e.spec == spec && e.flat_index == flat_index;
  });
  if (seen) return;
  out->push_back(
      {spec, flat_index, input.Get(*spec, flat_index), converged.Get(*spec, flat_index)});
}

}  // namespace

std::vector<CarriedElement> GisSteering(const model::ParameterSet& input,
                                        const model::ParameterSet& converged) {
  std::vector<CarriedElement> out;
  for (int block = 1; block <= trajectory::kGisBlockCount; ++block) {
    std::string error;
    const std::optional<trajectory::GisBlockDefinition> def =
        trajectory::GisBlockFrom(converged, block, &error);
    if (!def || !def->active()) continue;
    for (const trajectory::ControlGroup& group : def->controls) {
      const trajectory::ControlVariable& v = group.variable;
      Add(input, converged, v.spec, v.primary_flat_index(), &out);
      for (int section : v.secondaries()) Add(input, converged, v.spec, section - 1, &out);
    }
  }
  return out;
}

std::vector<CarriedElement> NamedElements(
    const model::ParameterSet& input, const model::ParameterSet& converged,
    std::initializer_list<std::pair<const char*, int>> names) {
  std::vector<CarriedElement> out;
  for (const auto& [name, subscript] : names) {
    const model::ParameterSpec* spec = model::ParameterRegistry::Get().Find(input.block(), name);
    if (spec == nullptr) continue;
    const std::vector<int> subscripts =
        subscript > 0 ? std::vector<int>{subscript} : std::vector<int>{};
    if (const auto flat = spec->FlatIndex(subscripts)) Add(input, converged, spec, *flat, &out);
  }
  return out;
}

int SeedElements(const std::vector<CarriedElement>& elements, const model::ParameterSet& case_input,
                 model::ParameterSet* target) {
  int written = 0;
  for (const CarriedElement& e : elements) {
    if (case_input.Get(*e.spec, e.flat_index) != e.input_value) continue;
    target->Set(*e.spec, e.flat_index, e.converged_value);
    ++written;
  }
  return written;
}

}  // namespace sssp::synthesis
