#include "sweep/study/expansion.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <unordered_set>

#include "engine/input/diagnostics.h"
#include "sweep/identity/case_identity.h"
#include "sweep/study/sampling.h"

namespace sssp::sweep {
namespace {

// A one-at-a-time case moves its own variable only, so every other one keeps
// the base's value bit for bit; every other design moves them all.
bool Moves(const CasePlacement& placement, size_t variable) {
  const CaseRole role = placement.role;
  if (role != CaseRole::kBase && role != CaseRole::kMinus && role != CaseRole::kPlus) return true;
  return placement.role_variable >= 0 && static_cast<size_t>(placement.role_variable) == variable;
}

}  // namespace

Expansion::Expansion(const Study& study) : study_(study), identify_(study.base) {
  const auto& vars = study.variables;
  switch (study.design.type) {
    case DesignType::kGrid:
      size_ = 1;
      for (const Variable& v : vars) size_ *= static_cast<std::int64_t>(v.LevelCount());
      break;
    case DesignType::kZip:
      size_ = vars.empty() ? 0 : static_cast<std::int64_t>(vars.front().LevelCount());
      break;
    case DesignType::kOneAtATime:
      size_ = 1 + 2 * static_cast<std::int64_t>(vars.size());
      break;
    case DesignType::kLatinHypercube:
      latin_hypercube_.emplace(study.design.samples, static_cast<int>(vars.size()),
                               study.design.seed);
      size_ = study.design.samples;
      break;
    case DesignType::kSobol:
      size_ = study.design.samples;
      sobol_.emplace(static_cast<int>(vars.size()));
      sobol_shift_ = SobolShift(static_cast<int>(vars.size()), study.design.seed);
      break;
    case DesignType::kSaltelli:
      saltelli_.emplace(study.design.samples, static_cast<int>(vars.size()), study.design.seed);
      size_ = saltelli_->size();
      CheckSaltelliRowsDistinct();
      break;
    case DesignType::kOptimize:
      size_ = 0;  // the optimizer stores its cases as it makes them (sweep/optimize)
      break;
  }
}

void Expansion::CheckSaltelliRowsDistinct() const {
  // The A/B/A_B^i groups need every row to be its own case. A case is the
  // base with each variable's parameter value written over its targets
  // (which no two variables share), so two rows are one case exactly when
  // their parameter values agree bit for bit: sort a digest of those per
  // row, and compare the rows of an equal pair in full.
  const size_t nv = study_.variables.size();
  auto parameter_bits = [&](std::int64_t index) {
    const SaltelliRow row = saltelli_->Row(index);
    std::vector<std::uint64_t> bits(nv);
    for (size_t k = 0; k < nv; ++k) {
      const Variable& v = study_.variables[k];
      const double parameter = v.ParameterValue(v.AtUnit(row.unit[k]));
      std::memcpy(&bits[k], &parameter, sizeof parameter);
    }
    return bits;
  };
  auto digest = [&](std::int64_t index) {
    const std::vector<std::uint64_t> bits = parameter_bits(index);
    return Fnv1a64(std::string_view(reinterpret_cast<const char*>(bits.data()),
                                    bits.size() * sizeof(std::uint64_t)));
  };
  std::vector<std::uint64_t> digests(static_cast<size_t>(size_));  // 8 bytes a row, for now
  for (std::int64_t i = 0; i < size_; ++i) digests[static_cast<size_t>(i)] = digest(i);
  std::sort(digests.begin(), digests.end());
  std::vector<std::uint64_t> repeated;
  for (size_t i = 1; i < digests.size(); ++i) {
    if (digests[i] == digests[i - 1] && (repeated.empty() || repeated.back() != digests[i]))
      repeated.push_back(digests[i]);
  }
  digests = {};
  if (repeated.empty()) return;
  // Rows whose digests agree (rare): compare them in full.
  std::vector<std::pair<std::uint64_t, std::int64_t>> candidates;
  for (std::int64_t i = 0; i < size_; ++i) {
    const std::uint64_t d = digest(i);
    if (std::binary_search(repeated.begin(), repeated.end(), d)) candidates.push_back({d, i});
  }
  std::sort(candidates.begin(), candidates.end());
  bool coincide = false;
  for (size_t i = 0; i < candidates.size() && !coincide; ++i) {
    for (size_t k = i + 1; k < candidates.size() && candidates[k].first == candidates[i].first;
         ++k) {
      if (parameter_bits(candidates[i].second) == parameter_bits(candidates[k].second)) {
        coincide = true;
        break;
      }
    }
  }
  if (coincide) {
    throw input::InputError({{input::Severity::kError,
                              {study_.file.string(), 0, 0},
                              "",
                              "saltelli design: two of its rows give the same case, which "
                              "breaks the A/B/A_B^i groups; choose another seed "
                              "(at /design/seed)"}});
  }
}

CasePlacement Expansion::Place(std::int64_t index) const {
  const auto& vars = study_.variables;
  const size_t nv = vars.size();
  CasePlacement c;
  c.index = index;
  c.values.assign(nv, 0.0);
  switch (study_.design.type) {
    case DesignType::kGrid: {
      std::int64_t rest = index;
      for (size_t k = nv; k-- > 0;) {  // the last variable varies fastest
        const auto n = static_cast<std::int64_t>(vars[k].LevelCount());
        c.values[k] = vars[k].LevelAt(static_cast<size_t>(rest % n));
        rest /= n;
      }
      break;
    }
    case DesignType::kZip:
      for (size_t k = 0; k < nv; ++k) c.values[k] = vars[k].LevelAt(static_cast<size_t>(index));
      break;
    case DesignType::kOneAtATime: {
      for (size_t k = 0; k < nv; ++k) c.values[k] = vars[k].base_value;
      if (index == 0) {
        c.role = CaseRole::kBase;
      } else {
        const auto k = static_cast<size_t>((index - 1) / 2);
        c.role = (index - 1) % 2 == 0 ? CaseRole::kMinus : CaseRole::kPlus;
        c.role_variable = static_cast<int>(k);
        c.values[k] = vars[k].base_value +
                      (c.role == CaseRole::kMinus ? -vars[k].StepSize() : vars[k].StepSize());
      }
      break;
    }
    case DesignType::kLatinHypercube:
      for (size_t k = 0; k < nv; ++k) {
        c.values[k] =
            vars[k].AtUnit(latin_hypercube_->Unit(static_cast<int>(index), static_cast<int>(k)));
      }
      break;
    case DesignType::kSobol: {
      const std::vector<double> u = sobol_->Point(static_cast<std::uint32_t>(index), sobol_shift_);
      for (size_t k = 0; k < nv; ++k) c.values[k] = vars[k].AtUnit(u[k]);
      break;
    }
    case DesignType::kSaltelli: {
      const SaltelliRow row = saltelli_->Row(index);
      for (size_t k = 0; k < nv; ++k) c.values[k] = vars[k].AtUnit(row.unit[k]);
      c.role = row.matrix == SaltelliRow::Matrix::kA   ? CaseRole::kSampleA
               : row.matrix == SaltelliRow::Matrix::kB ? CaseRole::kSampleB
                                                       : CaseRole::kSampleAB;
      c.role_variable = row.variable;
      break;
    }
    case DesignType::kOptimize:
      break;  // no placements (size() is 0)
  }
  return c;
}

model::CaseInput PlacedInput(const Study& study, const CasePlacement& placement) {
  model::CaseInput input = study.base;
  PlaceInput(study, placement, &input);
  return input;
}

void PlaceInput(const Study& study, const CasePlacement& placement, model::CaseInput* input) {
  const auto& vars = study.variables;
  const size_t nv = vars.size();
  if (input != &study.base) *input = study.base;  // copy-assigned: its vectors keep their storage
  for (size_t k = 0; k < nv && k < placement.values.size(); ++k) {
    if (!Moves(placement, k)) continue;
    const Variable& v = vars[k];
    const double parameter = v.ParameterValue(placement.values[k]);
    for (const ParameterTarget& t : v.targets) {
      model::ScopeSet(*input, t.scope).Set(*t.spec, t.flat_index, parameter);
    }
  }
}

StudyCase Expansion::At(std::int64_t index) const {
  CasePlacement placement = Place(index);
  StudyCase c;
  c.index = index;
  c.input = PlacedInput(study_, placement);
  c.values = std::move(placement.values);
  c.role = placement.role;
  c.role_variable = placement.role_variable;
  c.identity = identify_(c.input);
  return c;
}

std::vector<StudyCase> ExpandStudy(const Study& study) {
  const Expansion expansion(study);
  std::vector<StudyCase> cases;
  std::unordered_set<std::string> seen;
  for (std::int64_t i = 0; i < expansion.size(); ++i) {
    StudyCase c = expansion.At(i);
    if (seen.insert(c.identity).second) cases.push_back(std::move(c));
  }
  return cases;
}

StudyDigester::StudyDigester(const Study& study) {
  std::string text = synthesis::EvaluationModeName(study.mode);
  text += "\nbudget " + std::to_string(study.budget.max_integration_steps) + " " +
          std::to_string(study.budget.max_rhs_evaluations) + " " +
          std::to_string(study.budget.max_wall_s) + "\nvariables";
  for (const Variable& v : study.variables) text += " " + v.name;
  // Only a warm start enters: a cold study keeps the digest it always had.
  if (study.warm_start != WarmStartMode::kOff)
    text += std::string("\nwarm_start ") + WarmStartModeName(study.warm_start);
  text += "\ncases";
  hash_ = Fnv1a64(text);
}

void StudyDigester::Add(const std::string& identity) {
  hash_ = Fnv1a64Continue(Fnv1a64Continue(hash_, " "), identity);
}

std::string StudyDigester::Hex() const { return HexDigest(hash_); }

std::string StudyDigest(const Study& study, const Expansion& expansion) {
  StudyDigester digest(study);
  for (std::int64_t i = 0; i < expansion.size(); ++i) digest.Add(expansion.At(i).identity);
  return digest.Hex();
}

std::string StudyKey(const Study& study) {
  // Doubles as their bits: the key must change whenever a placement can.
  auto bits = [](double v) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return std::to_string(b);
  };
  std::string text = std::string(synthesis::EvaluationModeName(study.mode)) + "\nbudget " +
                     std::to_string(study.budget.max_integration_steps) + " " +
                     std::to_string(study.budget.max_rhs_evaluations) + " " +
                     bits(study.budget.max_wall_s) + "\ndesign " +
                     DesignTypeName(study.design.type) + " " +
                     std::to_string(study.design.samples) + " " +
                     std::to_string(study.design.seed);
  for (const Variable& v : study.variables) {
    text += "\nvariable " + v.name + " " + TransformName(v.transform) + " " +
            std::to_string(static_cast<int>(v.source)) + " " + bits(v.from) + " " + bits(v.to) +
            " " + std::to_string(v.count) + " " + bits(v.relative_span) + " " + bits(v.step) +
            " " + (v.step_is_relative ? "relative" : "absolute") + " " + bits(v.base_value);
    for (const ParameterTarget& t : v.targets) text += " " + t.Name();
    for (double x : v.values) text += " " + bits(x);
  }
  text += "\nbase " + CanonicalInputText(study.base);
  if (study.warm_start != WarmStartMode::kOff)
    text += std::string("\nwarm_start ") + WarmStartModeName(study.warm_start);
  return HexDigest(Fnv1a64(text));
}

namespace {

// Each element of `input` that differs from `base`'s, scope by scope in the
// registry's order: visit(scope, spec, flat_index, value). Bitwise: a NaN
// that stays a NaN is no difference, -0 and +0 are.
template <class Visit>
void ForEachChangedElement(const model::CaseInput& input, const model::CaseInput& base,
                           Visit&& visit) {
  const model::ParameterRegistry& registry = model::ParameterRegistry::Get();
  for (model::Scope scope : model::kAllScopes) {
    const model::ParameterSet& set = model::ScopeSet(input, scope);
    const model::ParameterSet& from = model::ScopeSet(base, scope);
    if (set == from) continue;
    for (const model::ParameterSpec& spec : registry.Parameters(model::ScopeBlock(scope))) {
      const std::span<const double> a = set.Values(spec), b = from.Values(spec);
      for (size_t i = 0; i < a.size(); ++i) {
        if (std::memcmp(&a[i], &b[i], sizeof(double)) == 0) continue;
        visit(scope, spec, static_cast<int>(i), a[i]);
      }
    }
  }
}

}  // namespace

nlohmann::ordered_json InputDelta(const model::CaseInput& input, const model::CaseInput& base) {
  nlohmann::ordered_json delta = nlohmann::ordered_json::object();
  if (input.title != base.title) delta["title"] = input.title;
  ForEachChangedElement(input, base, [&](model::Scope scope, const model::ParameterSpec& spec,
                                         int flat_index, double value) {
    delta[ParameterTarget{scope, &spec, flat_index}.Name()] = value;
  });
  return delta;
}

void WriteInputDelta(const model::CaseInput& input, const model::CaseInput& base,
                     std::string* text) {
  text->clear();
  if (input.title != base.title) {  // a title is escaped as JSON: nlohmann writes it
    const nlohmann::ordered_json delta = InputDelta(input, base);
    if (!delta.empty()) *text = delta.dump();
    return;
  }
  std::array<char, 64> digits;
  // The key is ParameterTarget::Name, written in place.
  ForEachChangedElement(input, base, [&](model::Scope scope, const model::ParameterSpec& spec,
                                         int flat_index, double value) {
    text->append(text->empty() ? "{\"" : ",\"");
    text->append(model::ScopeName(scope));
    text->push_back('.');
    AppendElementName(spec, flat_index, text);
    text->append("\":");
    text->append(JsonNumberText(value, digits));
  });
  if (!text->empty()) text->push_back('}');
}

model::CaseInput ApplyInputDelta(const model::CaseInput& base, const nlohmann::ordered_json& delta,
                                 const std::string& where) {
  model::CaseInput out = base;
  auto fail = [&](const std::string& key, const std::string& why) {
    throw input::InputError({input::Diagnostic{input::Severity::kError, {where, 0, 0}, key, why}});
  };
  if (!delta.is_object()) fail("", "the stored inputs are not a JSON object");
  for (const auto& [key, value] : delta.items()) {
    if (key == "title") {
      if (!value.is_string()) fail(key, "the title is not a string");
      out.title = value.get<std::string>();
      continue;
    }
    std::string error;
    const auto targets = ParseTargets(key, &error);
    if (!targets || targets->size() != 1) fail(key, targets ? "not one element" : error);
    if (!value.is_number()) fail(key, "the stored value is not a number");
    const ParameterTarget& t = targets->front();
    model::ScopeSet(out, t.scope).Set(*t.spec, t.flat_index, value.get<double>());
  }
  return out;
}

}  // namespace sssp::sweep

namespace sssp::sweep {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// The length of the JSON number (RFC 8259's grammar) at the start of `t`; 0
// when none is there.
size_t JsonNumberLength(std::string_view t) {
  size_t i = 0;
  auto digits = [&] {
    const size_t first = i;
    while (i < t.size() && IsDigit(t[i])) ++i;
    return i > first;
  };
  if (i < t.size() && t[i] == '-') ++i;
  if (i < t.size() && t[i] == '0') {
    ++i;
  } else if (i >= t.size() || !IsDigit(t[i]) || !digits()) {
    return 0;
  }
  if (i < t.size() && t[i] == '.' && (++i, !digits())) return 0;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (!digits()) return 0;
  }
  return i;
}

// A number token's value as nlohmann's reader gives it: an integer token
// that fits 64 bits is read as an integer and converted, any other token is
// rounded correctly (as strtod does); nullopt for one out of a double's range
// (left to nlohmann, which reads it as before).
std::optional<double> JsonNumberValue(std::string_view token) {
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (token.find_first_of(".eE") == std::string_view::npos) {
    if (token.front() == '-') {
      std::int64_t integer = 0;
      const auto [end, error] = std::from_chars(first, last, integer);
      if (error == std::errc() && end == last) return static_cast<double>(integer);
    } else {
      std::uint64_t integer = 0;
      const auto [end, error] = std::from_chars(first, last, integer);
      if (error == std::errc() && end == last) return static_cast<double>(integer);
    }
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end != last) return std::nullopt;
  return value;
}

}  // namespace

StoredDeltaApplier::StoredDeltaApplier(const model::CaseInput& base) : base_(base), input_(base) {}

const model::CaseInput& StoredDeltaApplier::Apply(std::string_view text, const std::string& where) {
  if (text.empty()) return base_;
  input_ = base_;  // the storage of the last case's copy is reused
  if (ApplyPlain(text)) return input_;
  input_ = ApplyInputDelta(base_, nlohmann::ordered_json::parse(text), where);
  return input_;
}

const ParameterTarget* StoredDeltaApplier::Target(std::string_view key) {
  for (const auto& [known, target] : targets_)
    if (known == key) return &target;
  std::string error;
  const auto targets = ParseTargets(key, &error);
  if (!targets || targets->size() != 1) return nullptr;  // ApplyInputDelta says why
  targets_.emplace_back(std::string(key), targets->front());
  return &targets_.back().second;
}

// The delta as WriteInputDelta writes it, {"scope.NAME(i)":number,...} with
// no space, escape or title, applied to input_; false (input_ half applied)
// for any other text.
bool StoredDeltaApplier::ApplyPlain(std::string_view text) {
  if (text.size() < 2 || text.front() != '{' || text.back() != '}') return false;
  std::string_view rest = text.substr(1);
  while (true) {
    if (rest.empty() || rest.front() != '"') return false;
    const size_t close = rest.find_first_of("\"\\", 1);
    if (close == std::string_view::npos || rest[close] != '"') return false;
    const std::string_view key = rest.substr(1, close - 1);
    if (key == "title" || close + 1 >= rest.size() || rest[close + 1] != ':') return false;
    rest.remove_prefix(close + 2);
    const size_t length = JsonNumberLength(rest);
    if (length == 0) return false;
    const std::optional<double> value = JsonNumberValue(rest.substr(0, length));
    const ParameterTarget* target = Target(key);
    if (!value || target == nullptr) return false;
    model::ScopeSet(input_, target->scope).Set(*target->spec, target->flat_index, *value);
    rest.remove_prefix(length);
    if (rest.empty()) return false;
    if (rest.front() == '}') return rest.size() == 1;
    if (rest.front() != ',') return false;
    rest.remove_prefix(1);
  }
}

}  // namespace sssp::sweep
