#include "sweep/study/study.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "engine/input/deck.h"
#include "engine/input/json_case.h"
#include "engine/input/json_document.h"
#include "engine/input/json_positions.h"
#include "engine/model/format.h"
#include "engine/model/parameter_registry.h"
#include "sweep/study/sampling.h"

namespace sssp::sweep {
namespace {

using json = nlohmann::ordered_json;
using input::Diagnostic;
using input::InputError;
using input::Severity;
using input::SourcePosition;

using PositionIndex = input::JsonPositionIndex;

std::optional<model::Scope> ScopeNamed(std::string_view name) {
  for (model::Scope scope : model::kAllScopes) {
    if (model::ScopeName(scope) == name) return scope;
  }
  return std::nullopt;
}

bool ParseInt(std::string_view text, int& value) {
  if (text.empty() || text.size() > 6 || text.find_first_not_of("0123456789") != text.npos)
    return false;
  value = std::stoi(std::string(text));
  return true;
}

struct Reader {
  PositionIndex index;
  std::vector<Diagnostic> errors;

  void Error(const std::string& pointer, const std::string& parameter, const std::string& message) {
    errors.push_back(index.ErrorAt(pointer, parameter, message));
  }

  bool Number(const json& value, const std::string& at, double& out) {
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
      Error(at, "", "expected a finite number");
      return false;
    }
    out = value.get<double>();
    return true;
  }

  bool Count(const json& value, const std::string& at, int minimum, int& out) {
    if (!value.is_number_integer() || value.get<std::int64_t>() < minimum ||
        value.get<std::int64_t>() > kMaxStudyCount) {
      Error(at, "",
            "expected an integer from " + input::GroupThousands(minimum) + " to " +
                input::GroupThousands(kMaxStudyCount));
      return false;
    }
    out = static_cast<int>(value.get<std::int64_t>());
    return true;
  }

  void CheckKeys(const json& object, const std::string& at,
                 std::initializer_list<const char*> allowed) {
    for (auto it = object.begin(); it != object.end(); ++it) {
      if (std::none_of(allowed.begin(), allowed.end(),
                       [&](const char* k) { return it.key() == k; })) {
        std::string list;
        for (const char* k : allowed) list += std::string(list.empty() ? "" : ", ") + k;
        Error(at + "/" + it.key(), it.key(), "unknown key (expected one of: " + list + ")");
      }
    }
  }
};

double BaseValue(const model::CaseInput& base, const ParameterTarget& target) {
  return model::ScopeSet(base, target.scope).Get(*target.spec, target.flat_index);
}

}  // namespace

std::string ParameterTarget::Name() const {
  return std::string(model::ScopeName(scope)) + "." + spec->ElementName(flat_index);
}

const char* TransformName(Transform transform) {
  return transform == Transform::kLog10 ? "log10" : "identity";
}

const char* WarmStartModeName(WarmStartMode mode) {
  return mode == WarmStartMode::kBase ? "base" : "off";
}

std::optional<WarmStartMode> ParseWarmStartMode(std::string_view text) {
  if (text == "base") return WarmStartMode::kBase;
  if (text == "off") return WarmStartMode::kOff;
  return std::nullopt;
}

void SetWarmStart(Study* study, WarmStartMode mode) {
  study->warm_start = mode;
  study->definition["warm_start"] = WarmStartModeName(mode);
}

const char* DesignTypeName(DesignType type) {
  switch (type) {
    case DesignType::kGrid:
      return "grid";
    case DesignType::kZip:
      return "zip";
    case DesignType::kOneAtATime:
      return "one_at_a_time";
    case DesignType::kLatinHypercube:
      return "latin_hypercube";
    case DesignType::kSobol:
      return "sobol";
    case DesignType::kSaltelli:
      return "saltelli";
    case DesignType::kOptimize:
      return "optimize";
  }
  return "grid";
}

const std::vector<Alias>& BuiltInAliases() {
  static const std::vector<Alias> kAliases = {
      {"staging_q_psf",
       {"trajectory.EC1(1)"},
       Transform::kLog10,
       "staging dynamic pressure, psf: GIS block 1 end condition on output 92 = log10 q"},
      {"payload_lb", {"orbiter.C(103)"}, Transform::kIdentity, "orbiter payload weight, lb"},
      {"orbiter_isp_vac_s",
       {"synthesis.IVACO(5..7)"},
       Transform::kIdentity,
       "orbiter vacuum specific impulse in its ascent sections 5-7, s"},
      {"liftoff_tw",
       {"synthesis.TWLO"},
       Transform::kIdentity,
       "sea-level liftoff thrust/weight: booster.CTHRST when the base has BOOTW = 1, "
       "synthesis.TWLO when BOOTW = 0 (which needs TWLOI > 0)"},
  };
  return kAliases;
}

namespace {

// The user parameter NAME of `scope`, or nullptr with *error naming the
// nearest manual name (or the block NAME belongs to).
const model::ParameterSpec* FindUserParameter(model::Scope scope, std::string_view name,
                                              std::string* error) {
  const model::Block block = model::ScopeBlock(scope);
  const model::ParameterRegistry& registry = model::ParameterRegistry::Get();
  const model::ParameterSpec* spec = name.empty() ? nullptr : registry.Find(block, name);
  if (!spec || model::UpperCase(name) != name) {
    *error = "unknown " + std::string(model::ScopeName(scope)) + " parameter '" +
             std::string(name) + "'";
    if (auto other = registry.BlockOf(name);
        other && *other != block && model::UpperCase(name) == name) {
      *error += " (it is a $" + std::string(model::BlockName(*other)) + " parameter)";
    } else {
      *error += " (nearest manual name: " + registry.Nearest(block, name) + ")";
    }
    return nullptr;
  }
  if (spec->use == model::Use::kInternal) {
    *error = std::string(spec->name) + " is not available to the user";
    return nullptr;
  }
  return spec;
}

// The subscripts "i,j,..." between NAME's parentheses, one of which may be a
// range a..b: each one's lowest and highest. False with *error for bad text.
bool ParseSubscripts(std::string_view inner, std::vector<int>* low, std::vector<int>* high,
                     std::string* error) {
  int ranges = 0;
  while (true) {
    const size_t comma = inner.find(',');
    const std::string_view part = inner.substr(0, comma);
    const size_t dots = part.find("..");
    int a = 0, b = 0;
    const bool ok = dots == part.npos
                        ? ParseInt(part, a) && ParseInt(part, b)
                        : ParseInt(part.substr(0, dots), a) && ParseInt(part.substr(dots + 2), b);
    if (!ok || b < a) {
      *error = "bad subscript '" + std::string(part) + "': expected i or a..b with a <= b";
      return false;
    }
    ranges += dots != part.npos;
    low->push_back(a);
    high->push_back(b);
    if (comma == inner.npos) break;
    inner = inner.substr(comma + 1);
  }
  if (ranges > 1) {
    *error = "at most one subscript may be a range";
    return false;
  }
  return true;
}

// One target per element from subscripts `low` to `high` (which differ in
// one subscript at most), each a user element inside the dimension.
std::optional<std::vector<ParameterTarget>> ElementTargets(model::Scope scope,
                                                           const model::ParameterSpec* spec,
                                                           const std::vector<int>& low,
                                                           const std::vector<int>& high,
                                                           std::string* error) {
  if (static_cast<int>(low.size()) != spec->rank()) {
    *error = spec->is_scalar()
                 ? std::string(spec->name) + " is a scalar: give it without subscripts"
                 : std::string(spec->name) + " needs " + std::to_string(spec->rank()) +
                       " subscript(s) (" + spec->DeclaredName() + ")";
    return std::nullopt;
  }
  std::vector<ParameterTarget> targets;
  std::vector<int> subscripts = low;
  size_t range_at = 0;
  while (range_at < low.size() && low[range_at] == high[range_at]) ++range_at;
  const int last = range_at < low.size() ? high[range_at] : 0;
  while (true) {
    const auto flat = spec->FlatIndex(subscripts);
    if (!flat) {
      *error = "subscript outside the dimension " + spec->DeclaredName();
      return std::nullopt;
    }
    if (spec->ElementUse(*flat) == model::Use::kInternal) {
      *error = spec->ElementName(*flat) + " is not available to the user";
      return std::nullopt;
    }
    targets.push_back({scope, spec, *flat});
    if (range_at >= low.size() || subscripts[range_at] >= last) break;
    ++subscripts[range_at];
  }
  return targets;
}

}  // namespace

std::optional<std::vector<ParameterTarget>> ParseTargets(std::string_view text,
                                                         std::string* error) {
  const size_t dot = text.find('.');
  const auto scope = dot == text.npos ? std::nullopt : ScopeNamed(text.substr(0, dot));
  if (!scope) {
    *error = "expected SCOPE.NAME with SCOPE one of orbiter, booster, synthesis, trajectory";
    return std::nullopt;
  }
  const std::string_view rest = text.substr(dot + 1);
  const size_t paren = rest.find('(');
  const model::ParameterSpec* spec = FindUserParameter(*scope, rest.substr(0, paren), error);
  if (!spec) return std::nullopt;
  std::vector<int> low, high;
  if (paren != rest.npos) {
    if (rest.back() != ')') {
      *error = "expected NAME(i,...) with one-based subscripts";
      return std::nullopt;
    }
    if (!ParseSubscripts(rest.substr(paren + 1, rest.size() - paren - 2), &low, &high, error))
      return std::nullopt;
  }
  return ElementTargets(*scope, spec, low, high, error);
}

std::vector<double> Variable::Levels() const {
  std::vector<double> out(LevelCount());
  for (size_t i = 0; i < out.size(); ++i) out[i] = LevelAt(i);
  return out;
}

double Variable::LevelAt(std::size_t index) const {
  switch (source) {
    case ValueSource::kNone:
      return base_value;
    case ValueSource::kValues:
      return values[index];
    case ValueSource::kLinearRange:
    case ValueSource::kLogRange:
    case ValueSource::kRelativeSpan:
      // A range's ends are exact; between them, the i-th point of count.
      if (count == 1) return AtUnit(0.0);
      if (source != ValueSource::kRelativeSpan && index == 0) return from;
      if (source != ValueSource::kRelativeSpan && index + 1 == static_cast<size_t>(count))
        return to;
      return AtUnit(static_cast<double>(index) / (count - 1));
  }
  return base_value;
}

double Variable::AtUnit(double u) const {
  switch (source) {
    case ValueSource::kNone:
      return base_value;
    case ValueSource::kValues: {
      const size_t n = values.size();
      return values[std::min(n - 1, static_cast<size_t>(u * static_cast<double>(n)))];
    }
    case ValueSource::kLinearRange:
      return from + u * (to - from);
    case ValueSource::kLogRange:
      return from * std::pow(to / from, u);
    case ValueSource::kRelativeSpan:
      return base_value * (1.0 + relative_span * (2.0 * u - 1.0));
  }
  return base_value;
}

double Variable::ParameterValue(double value) const {
  return transform == Transform::kLog10 ? std::log10(value) : value;
}

double Variable::StepSize() const { return step_is_relative ? step * std::abs(base_value) : step; }

namespace {

// Reads one study document, one member function per part of it (name, mode,
// base, fixed, budget, design, variables); each records its errors and the
// next part still runs, so that one reading reports every error it can.
class StudyReader {
 public:
  StudyReader(std::string_view text, const std::filesystem::path& file, const StudyLimits& limits)
      : file_(file),
        file_name_(file.string()),
        limits_(limits),
        doc_(input::ParseJsonDocument(text, file_name_)),
        r_{PositionIndex(text, file_name_), {}} {}

  Study Read() {
    study_.file = file_;
    study_.definition = doc_;
    if (!doc_.is_object()) {
      r_.Error("", "", "a study is a JSON object");
      throw InputError(r_.errors);
    }
    r_.CheckKeys(doc_, "",
                 {"$schema", "name", "description", "base", "base_case", "mode", "fixed", "budget",
                  "variables", "design", "warm_start"});
    ReadName();
    ReadMode();
    ReadWarmStart();
    ReadBase();
    ReadFixed();
    ReadBudget();
    ReadDesign();
    ReadVariables();
    if (r_.errors.empty()) CheckCaseCount();
    if (!r_.errors.empty()) throw InputError(r_.errors);
    return std::move(study_);
  }

 private:
  void ReadName() {
    const json* name = Member(doc_, "name");
    if (!name || !name->is_string() || name->get<std::string>().empty() ||
        name->get<std::string>().size() > 64 ||
        name->get<std::string>().find_first_not_of(
            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") !=
            std::string::npos) {
      r_.Error("/name", "", "a study needs a name of 1-64 letters, digits, '_' or '-'");
    } else {
      study_.name = name->get<std::string>();
    }
    if (const json* description = Member(doc_, "description")) {
      if (!description->is_string())
        r_.Error("/description", "", "expected a string");
      else
        study_.description = description->get<std::string>();
    }
  }

  void ReadMode() {
    const json* mode = Member(doc_, "mode");
    if (!mode) return;
    if (*mode == "synthesis") {
      study_.mode = synthesis::EvaluationMode::kSynthesis;
    } else if (*mode == "trajectory") {
      study_.mode = synthesis::EvaluationMode::kTrajectory;
    } else {
      r_.Error("/mode", "", "mode is \"synthesis\" or \"trajectory\"");
    }
  }

  void ReadWarmStart() {
    const json* warm = Member(doc_, "warm_start");
    if (!warm) return;
    std::optional<WarmStartMode> mode;
    if (warm->is_string()) mode = ParseWarmStartMode(warm->get<std::string>());
    if (mode) {
      study_.warm_start = *mode;
    } else {
      r_.Error("/warm_start", "warm_start",
               "warm_start is \"base\" (seed every case with the base case's converged "
               "state) or \"off\" (every case starts cold, the default)");
    }
  }

  void ReadBase() {
    const json* base = Member(doc_, "base");
    if (!base) {
      r_.Error("/base", "",
               "a study needs a base case: a deck or JSON case path, or a case object");
    } else if (base->is_string()) {
      ReadBaseFile(base->get<std::string>());
    } else if (base->is_object()) {
      ReadInlineBase(*base);
    } else {
      r_.Error("/base", "", "expected a path (string) or an inline case (object)");
    }
  }

  void ReadBaseFile(const std::filesystem::path& given) {
    const std::filesystem::path path = given.is_relative() ? file_.parent_path() / given : given;
    int which = 1;
    if (const json* base_case = Member(doc_, "base_case"))
      r_.Count(*base_case, "/base_case", 1, which);
    try {
      // Read only as far as the case used: a base of 10,000 cases costs one.
      std::size_t count = 0;
      std::optional<model::CaseInput> base = input::ReadCaseOfFile(
          path, static_cast<std::size_t>(std::max(which, 1)), &count, limits_.max_file_bytes);
      if (!base) {
        r_.Error("/base_case", "", path.string() + " holds " + std::to_string(count) + " case(s)");
      } else {
        study_.base = std::move(*base);
      }
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.errors()) r_.errors.push_back(d);
      r_.Error("/base", "", "the base case " + path.string() + " does not read");
    }
  }

  void ReadInlineBase(const json& base) {
    try {
      auto cases = input::ReadJsonCases(base.dump(), file_name_);
      if (cases.cases.size() != 1) {
        r_.Error("/base", "", "an inline base is one case object");
      } else {
        study_.base = cases.cases.front();
      }
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.errors()) {
        std::string message = d.message;
        // The inline case's own paths are relative to /base.
        if (auto p = message.rfind("(at /"); p != message.npos) message.insert(p + 4, "/base");
        r_.errors.push_back({Severity::kError, r_.index.Locate("/base"), d.parameter, message});
      }
    }
  }

  // fixed: parameter values applied to the base before anything varies.
  void ReadFixed() {
    const json* fixed = Member(doc_, "fixed");
    if (!fixed) return;
    if (!fixed->is_object()) {
      r_.Error("/fixed", "", "expected an object of SCOPE.NAME: number");
      return;
    }
    for (auto it = fixed->begin(); it != fixed->end(); ++it) {
      const std::string at = "/fixed/" + it.key();
      std::string why;
      auto targets = ParseTargets(it.key(), &why);
      double value = 0;
      if (!targets) {
        r_.Error(at, it.key(), why);
      } else if (r_.Number(it.value(), at, value)) {
        for (const ParameterTarget& t : *targets)
          model::ScopeSet(study_.base, t.scope).Set(*t.spec, t.flat_index, value);
      }
    }
  }

  void ReadBudget() {
    const json* budget = Member(doc_, "budget");
    if (!budget) return;
    if (!budget->is_object()) {
      r_.Error("/budget", "", "expected an object");
      return;
    }
    r_.CheckKeys(*budget, "/budget",
                 {"max_integration_steps", "max_rhs_evaluations", "max_wall_s"});
    auto count = [&](const char* key, std::int64_t& out) {
      const json* v = Member(*budget, key);
      if (!v) return;
      // An unsigned JSON integer above the int64 range would wrap negative.
      if (!v->is_number_integer() || v->get<std::int64_t>() < 1 ||
          (v->is_number_unsigned() &&
           v->get<std::uint64_t>() >
               static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())))
        r_.Error(std::string("/budget/") + key, "",
                 "expected an integer from 1 to " +
                     input::GroupThousands(std::numeric_limits<std::int64_t>::max()));
      else
        out = v->get<std::int64_t>();
    };
    count("max_integration_steps", study_.budget.max_integration_steps);
    count("max_rhs_evaluations", study_.budget.max_rhs_evaluations);
    if (const json* wall = Member(*budget, "max_wall_s")) {
      if (r_.Number(*wall, "/budget/max_wall_s", study_.budget.max_wall_s) &&
          study_.budget.max_wall_s < 0) {
        r_.Error("/budget/max_wall_s", "max_wall_s",
                 "expected wall-clock seconds >= 0 (0: no limit), not " + wall->dump());
      }
    }
  }

  void ReadDesign() {
    const json* design = Member(doc_, "design");
    const json* type = design && design->is_object() ? Member(*design, "type") : nullptr;
    if (!type) {
      r_.Error("/design", "", "a study needs a design: {\"type\": \"grid\"|\"zip\"|...}");
      return;
    }
    bool known = false;
    for (DesignType t : {DesignType::kGrid, DesignType::kZip, DesignType::kOneAtATime,
                         DesignType::kLatinHypercube, DesignType::kSobol,
                         DesignType::kSaltelli, DesignType::kOptimize}) {
      if (*type == DesignTypeName(t)) {
        study_.design.type = t;
        known = true;
      }
    }
    if (!known) {
      r_.Error("/design/type", "",
               "design type is grid, zip, one_at_a_time, latin_hypercube, sobol, saltelli or "
               "optimize");
    }
    // The rest of an optimize design is read by sweep/optimize (ReadOptimizeDesign).
    if (study_.design.type == DesignType::kOptimize) return;
    if (!IsSampling()) {
      r_.CheckKeys(*design, "/design", {"type"});
      return;
    }
    r_.CheckKeys(*design, "/design", {"type", "samples", "seed"});
    if (const json* samples = Member(*design, "samples"))
      r_.Count(*samples, "/design/samples", 1, study_.design.samples);
    else
      r_.Error("/design", "", "a sampling design needs \"samples\"");
    if (const json* seed = Member(*design, "seed")) {
      if (!seed->is_number_unsigned())
        r_.Error("/design/seed", "", "expected an integer >= 0");
      else
        study_.design.seed = seed->get<std::uint64_t>();
    }
  }

  void ReadVariables() {
    const json* variables = Member(doc_, "variables");
    if (!variables || !variables->is_array() || variables->empty()) {
      r_.Error("/variables", "", "a study needs a non-empty array of variables");
      return;
    }
    std::set<std::string> names;
    for (size_t i = 0; i < variables->size(); ++i) {
      const std::string at = "/variables/" + std::to_string(i);
      if (auto var = ReadVariable((*variables)[i], at, names)) {
        study_.variables.push_back(std::move(*var));
        variable_pointers_.push_back(at);
      }
    }
    if (study_.design.type == DesignType::kSaltelli &&
        2 * study_.variables.size() > static_cast<size_t>(SobolSequence::kMaxDimensions)) {
      r_.Error("/variables", "",
               "a saltelli design takes at most " +
                   std::to_string(SobolSequence::kMaxDimensions / 2) +
                   " variables (A and B are one Sobol sequence of twice as many dimensions)");
    }
    if (study_.design.type == DesignType::kSobol &&
        study_.variables.size() > static_cast<size_t>(SobolSequence::kMaxDimensions)) {
      r_.Error("/variables", "",
               "a sobol design takes at most " + std::to_string(SobolSequence::kMaxDimensions) +
                   " variables (the direction numbers built in cover " +
                   std::to_string(SobolSequence::kMaxDimensions) + " dimensions); this one has " +
                   std::to_string(study_.variables.size()) +
                   " (use a latin_hypercube design for more)");
    }
    if (study_.design.type == DesignType::kLatinHypercube &&
        static_cast<std::uint64_t>(study_.design.samples) * study_.variables.size() >
            LatinHypercubeDesign::kMaxStrata) {
      r_.Error("/design/samples", "",
               "a latin_hypercube design keeps a permutation of its samples per variable: " +
                   input::GroupThousands(static_cast<std::size_t>(study_.design.samples)) +
                   " samples x " + std::to_string(study_.variables.size()) +
                   " variables is more than the " +
                   input::GroupThousands(LatinHypercubeDesign::kMaxStrata) +
                   " it may hold (fewer samples or variables, or a sobol design)");
    }
    CheckTargetsDisjoint();
    if (study_.design.type == DesignType::kZip && r_.errors.empty()) CheckZipLengths();
  }

  // Two variables on one parameter element would each claim the case's
  // value, and the case would store one of them under both names.
  void CheckTargetsDisjoint() {
    std::map<std::tuple<model::Scope, const model::ParameterSpec*, int>, size_t> owner;
    for (size_t i = 0; i < study_.variables.size(); ++i) {
      const Variable& var = study_.variables[i];
      for (const ParameterTarget& t : var.targets) {
        const auto [it, inserted] = owner.try_emplace({t.scope, t.spec, t.flat_index}, i);
        if (inserted || it->second == i) continue;
        const Variable& first = study_.variables[it->second];
        r_.Error(variable_pointers_[i], t.Name(),
                 "variables '" + first.name + "' and '" + var.name + "' both set " + t.Name() +
                     "; a parameter element may belong to one variable only");
        break;
      }
    }
  }

  // One variable; nullopt when an error makes the rest of it unreadable.
  std::optional<Variable> ReadVariable(const json& v, const std::string& at,
                                       std::set<std::string>& names) {
    if (!v.is_object()) {
      r_.Error(at, "", "a variable is an object");
      return std::nullopt;
    }
    r_.CheckKeys(v, at,
                 {"name", "parameter", "alias", "transform", "values", "range", "span", "step"});
    Variable var;
    if (!ReadVariableTargets(v, at, var)) return std::nullopt;
    if (const json* name = Member(v, "name")) {
      if (!name->is_string() || name->get<std::string>().empty()) {
        r_.Error(at + "/name", "", "expected a non-empty string");
        return std::nullopt;
      }
      var.name = name->get<std::string>();
    }
    if (!names.insert(var.name).second) {
      r_.Error(at + "/name", var.name, "two variables are named '" + var.name + "'");
      return std::nullopt;
    }
    if (const json* transform = Member(v, "transform")) {
      if (*transform == "log10")
        var.transform = Transform::kLog10;
      else if (*transform == "identity")
        var.transform = Transform::kIdentity;
      else
        r_.Error(at + "/transform", "", "transform is \"identity\" or \"log10\"");
    }
    const double parameter_base = BaseValue(study_.base, var.targets.front());
    var.base_value =
        var.transform == Transform::kLog10 ? std::pow(10.0, parameter_base) : parameter_base;
    if (!ReadVariableValues(v, at, var) || !ReadVariableStep(v, at, var)) return std::nullopt;
    CheckVariable(at, var);
    return var;
  }

  // "alias" or "parameter": the variable's name, transform and targets.
  bool ReadVariableTargets(const json& v, const std::string& at, Variable& var) {
    const json* alias_name = Member(v, "alias");
    const json* parameter = Member(v, "parameter");
    if (!alias_name == !parameter) {
      r_.Error(at, "", "a variable has either \"parameter\" or \"alias\"");
      return false;
    }
    std::vector<std::string> parameters;
    if (alias_name) {
      const auto& aliases = BuiltInAliases();
      auto alias = std::find_if(aliases.begin(), aliases.end(),
                                [&](const Alias& a) { return *alias_name == a.name; });
      if (alias == aliases.end()) {
        std::string list;
        for (const Alias& a : aliases) list += (list.empty() ? "" : ", ") + a.name;
        r_.Error(at + "/alias", "", "unknown alias (known: " + list + ")");
        return false;
      }
      var.name = alias->name;
      var.transform = alias->transform;
      parameters = alias->parameters;
      if (alias->name == "liftoff_tw") {
        // The liftoff T/W is an input of whichever propulsion option the base
        // case uses (manual §4.3.1): BOOTW = 1, the booster CTHRST (sea-level
        // liftoff T/W); BOOTW = 0, TWLO, which acts only with TWLOI > 0.
        const model::ParameterSet& synthesis = study_.base.synthesis;
        if (synthesis.Get("BOOTW") > 0.5) {
          parameters = {"booster.CTHRST"};
        } else if (synthesis.Get("TWLOI") <= 0.0) {
          r_.Error(at + "/alias", "TWLO",
                   "liftoff_tw: with BOOTW = 0 the liftoff T/W is TWLO, which acts only when "
                   "TWLOI > 0 (the TWLO iteration); set synthesis.TWLOI in \"fixed\" or in "
                   "the base case");
          return false;
        }
      }
    } else if (parameter->is_string()) {
      parameters.push_back(parameter->get<std::string>());
      var.name = parameters.front();
    } else if (parameter->is_array() && !parameter->empty() &&
               std::all_of(parameter->begin(), parameter->end(),
                           [](const json& e) { return e.is_string(); })) {
      for (const json& e : *parameter) parameters.push_back(e.get<std::string>());
      var.name = parameters.front();
    } else {
      r_.Error(at + "/parameter", "", "expected SCOPE.NAME or an array of them");
      return false;
    }
    bool targets_ok = true;
    for (size_t k = 0; k < parameters.size(); ++k) {
      std::string why;
      const std::string p_at = alias_name              ? at + "/alias"
                               : parameter->is_array() ? at + "/parameter/" + std::to_string(k)
                                                       : at + "/parameter";
      auto targets = ParseTargets(parameters[k], &why);
      if (!targets) {
        r_.Error(p_at, parameters[k], why);
        targets_ok = false;
        continue;
      }
      var.targets.insert(var.targets.end(), targets->begin(), targets->end());
    }
    return targets_ok;
  }

  // "values", "range" or "span".
  bool ReadVariableValues(const json& v, const std::string& at, Variable& var) {
    const json* values = Member(v, "values");
    const json* range = Member(v, "range");
    const json* span = Member(v, "span");
    if ((values != nullptr) + (range != nullptr) + (span != nullptr) > 1) {
      r_.Error(at, var.name, "give one of \"values\", \"range\" or \"span\"");
      return false;
    }
    if (values) {
      if (!values->is_array() || values->empty()) {
        r_.Error(at + "/values", var.name, "expected a non-empty array of numbers");
        return false;
      }
      var.source = ValueSource::kValues;
      for (size_t k = 0; k < values->size(); ++k) {
        double x = 0;
        if (r_.Number((*values)[k], at + "/values/" + std::to_string(k), x))
          var.values.push_back(x);
      }
    } else if (range) {
      const std::string r_at = at + "/range";
      const json* from = range->is_object() ? Member(*range, "from") : nullptr;
      const json* to = range->is_object() ? Member(*range, "to") : nullptr;
      const json* count = range->is_object() ? Member(*range, "count") : nullptr;
      // An optimizer's bounds are the ends of the range: it takes no count.
      if (!from || !to || (!count && study_.design.type != DesignType::kOptimize)) {
        r_.Error(r_at, var.name, "a range is {\"from\": a, \"to\": b, \"count\": n}");
        return false;
      }
      r_.CheckKeys(*range, r_at, {"from", "to", "count", "scale"});
      r_.Number(*from, r_at + "/from", var.from);
      r_.Number(*to, r_at + "/to", var.to);
      if (count) r_.Count(*count, r_at + "/count", 1, var.count);
      var.source = ValueSource::kLinearRange;
      if (const json* scale = Member(*range, "scale")) {
        if (*scale == "log")
          var.source = ValueSource::kLogRange;
        else if (*scale != "linear")
          r_.Error(r_at + "/scale", var.name, "scale is \"linear\" or \"log\"");
      }
      if (var.source == ValueSource::kLogRange && (var.from <= 0 || var.to <= 0))
        r_.Error(r_at, var.name, "a log range needs from > 0 and to > 0");
    } else if (span) {
      const std::string s_at = at + "/span";
      const json* relative = span->is_object() ? Member(*span, "relative") : nullptr;
      const json* count = span->is_object() ? Member(*span, "count") : nullptr;
      if (!relative || !count) {
        r_.Error(s_at, var.name,
                 "a span is {\"relative\": r, \"count\": n}: base*(1-r)..base*(1+r)");
        return false;
      }
      r_.CheckKeys(*span, s_at, {"relative", "count"});
      if (r_.Number(*relative, s_at + "/relative", var.relative_span) && var.relative_span <= 0)
        r_.Error(s_at + "/relative", var.name, "expected r > 0");
      r_.Count(*count, s_at + "/count", 1, var.count);
      var.source = ValueSource::kRelativeSpan;
      if (var.base_value == 0.0)
        r_.Error(s_at, var.name, "the base value is 0: a relative span is empty; give a range");
    }
    return true;
  }

  // "step": the one-at-a-time half-width.
  bool ReadVariableStep(const json& v, const std::string& at, Variable& var) {
    const json* step = Member(v, "step");
    if (!step) return true;
    const std::string s_at = at + "/step";
    if (!step->is_object() || step->size() != 1 ||
        !(step->contains("relative") || step->contains("absolute"))) {
      r_.Error(s_at, var.name, "a step is {\"relative\": r} or {\"absolute\": h}");
      return false;
    }
    var.step_is_relative = step->contains("relative");
    if (r_.Number(step->begin().value(), s_at + "/" + step->begin().key(), var.step) &&
        var.step <= 0)
      r_.Error(s_at, var.name, "the step must be > 0");
    return true;
  }

  // What the variable's parts allow only together.
  void CheckVariable(const std::string& at, const Variable& var) {
    if (study_.design.type == DesignType::kOneAtATime && var.StepSize() == 0.0) {
      r_.Error(at, var.name, "the base value is 0: give an absolute step");
    }
    if (study_.design.type != DesignType::kOneAtATime && var.source == ValueSource::kNone) {
      r_.Error(at, var.name, "give \"values\", \"range\" or \"span\"");
    }
    if (study_.design.type == DesignType::kSaltelli && var.source == ValueSource::kValues) {
      // A_B^i must differ from A in variable i alone; explicit levels
      // make rows coincide, and coinciding cases collapse to one.
      r_.Error(at + "/values", var.name,
               "a saltelli design samples continuous variables: give a \"range\" or \"span\"");
    }
    if (var.transform == Transform::kLog10) {
      // Every level lies between the ends of its range or span, so the ends
      // decide (without listing up to 10 million levels).
      bool positive = var.base_value > 0;
      for (double x : var.values) positive = positive && x > 0;
      if (var.source == ValueSource::kLinearRange || var.source == ValueSource::kLogRange)
        positive = positive && var.from > 0 && var.to > 0;
      if (var.source == ValueSource::kRelativeSpan)
        positive = positive && var.base_value * (1.0 - var.relative_span) > 0;
      if (study_.design.type == DesignType::kOneAtATime)
        positive = positive && var.base_value - var.StepSize() > 0;
      if (!positive) r_.Error(at, var.name, "a log10 transform needs values > 0");
    }
    CheckLevelsFinite(at, var);
  }

  // Every value a variable takes, and its parameter value, must be finite:
  // an infinite level cannot be stored, compared or reported. Levels are
  // monotone in the unit coordinate between the ends of a range or span, so
  // the ends (and the ratio or difference they are spread by) decide.
  void CheckLevelsFinite(const std::string& at, const Variable& var) {
    std::vector<double> probes;
    std::string spread_problem;
    if (study_.design.type == DesignType::kOneAtATime) {
      probes = {var.base_value, var.base_value - var.StepSize(), var.base_value + var.StepSize()};
    } else {
      switch (var.source) {
        case ValueSource::kNone:
          probes = {var.base_value};
          break;
        case ValueSource::kValues:
          probes = var.values;
          break;
        case ValueSource::kLinearRange:
          if (!std::isfinite(var.to - var.from)) spread_problem = "to - from overflows";
          probes = {var.from, var.to, var.AtUnit(0.0), var.AtUnit(1.0)};
          break;
        case ValueSource::kLogRange:
          if (!std::isfinite(var.to / var.from) || var.to / var.from == 0.0)
            spread_problem = "to / from is outside the range of a double";
          probes = {var.from, var.to, var.AtUnit(0.0), var.AtUnit(1.0)};
          break;
        case ValueSource::kRelativeSpan:
          probes = {var.base_value, var.AtUnit(0.0), var.AtUnit(1.0)};
          break;
      }
    }
    if (spread_problem.empty()) {
      for (double level : probes) {
        const double parameter = var.ParameterValue(level);
        if (std::isfinite(level) && std::isfinite(parameter)) continue;
        spread_problem = std::isfinite(level)
                             ? "the parameter value " + std::string(TransformName(var.transform)) +
                                   "(" + model::FormatNumber(level) +
                                   ") = " + model::FormatNumber(parameter) + " is not finite"
                             : "a level is " + model::FormatNumber(level);
        if (!std::isfinite(var.base_value) &&
            (study_.design.type == DesignType::kOneAtATime ||
             var.source == ValueSource::kRelativeSpan || var.source == ValueSource::kNone)) {
          spread_problem += " (the base value, " + std::string(TransformName(var.transform)) +
                            " inverse of the base case's " + var.targets.front().Name() + ", is " +
                            model::FormatNumber(var.base_value) + ")";
        }
        break;
      }
    }
    if (!spread_problem.empty()) {
      r_.Error(at, var.name,
               "variable '" + var.name + "': " + spread_problem +
                   "; every level and parameter value must be a finite number");
    }
  }

  void CheckZipLengths() {
    const std::size_t first = study_.variables[0].LevelCount();
    for (size_t i = 1; i < study_.variables.size(); ++i) {
      if (study_.variables[i].LevelCount() != first) {
        r_.Error("/variables/" + std::to_string(i), study_.variables[i].name,
                 "a zip design needs the same number of values for every variable (" +
                     std::to_string(first) + " for " + study_.variables[0].name + ")");
      }
    }
  }

  // The bound on the study's size, before anything is expanded.
  void CheckCaseCount() {
    const std::uint64_t cases = CaseCount(study_);
    if (cases <= limits_.max_cases) return;
    const std::string count = cases == std::numeric_limits<std::uint64_t>::max()
                                  ? "more than " + input::GroupThousands(SIZE_MAX)
                                  : input::GroupThousands(cases);
    r_.Error(IsSampling() ? "/design/samples" : "/variables", "",
             "the study has " + count + " cases, more than --max-cases " +
                 input::GroupThousands(limits_.max_cases) +
                 " (split the study, or raise --max-cases)");
  }

  bool IsSampling() const {
    return study_.design.type == DesignType::kLatinHypercube ||
           study_.design.type == DesignType::kSobol || study_.design.type == DesignType::kSaltelli;
  }

  // The member `key` of an object, or null when absent.
  static const json* Member(const json& object, const char* key) {
    auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  std::filesystem::path file_;
  std::string file_name_;
  StudyLimits limits_;
  json doc_;
  Reader r_;
  Study study_;
  std::vector<std::string> variable_pointers_;  ///< per study_.variables: its JSON pointer
};

}  // namespace

std::size_t Variable::LevelCount() const {
  switch (source) {
    case ValueSource::kNone:
      return 1;
    case ValueSource::kValues:
      return values.size();
    case ValueSource::kLinearRange:
    case ValueSource::kLogRange:
    case ValueSource::kRelativeSpan:
      return static_cast<std::size_t>(std::max(count, 0));
  }
  return 1;
}

std::uint64_t CaseCount(const Study& study) {
  constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();
  switch (study.design.type) {
    case DesignType::kGrid: {
      std::uint64_t product = 1;
      for (const Variable& v : study.variables) {
        const std::uint64_t levels = v.LevelCount();
        if (levels != 0 && product > kSaturated / levels) return kSaturated;
        product *= levels;
      }
      return product;
    }
    case DesignType::kZip:
      return study.variables.empty() ? 0 : study.variables.front().LevelCount();
    case DesignType::kOneAtATime:
      return 1 + 2 * static_cast<std::uint64_t>(study.variables.size());
    case DesignType::kLatinHypercube:
    case DesignType::kSobol:
      return static_cast<std::uint64_t>(std::max(study.design.samples, 0));
    case DesignType::kSaltelli:
      return static_cast<std::uint64_t>(std::max(study.design.samples, 0)) *
             (study.variables.size() + 2);
    case DesignType::kOptimize:
      return 0;  // its cases are stored as the optimizer makes them
  }
  return 0;
}

namespace {

// Refuses a document of more than kMaxStudyJsonValues values before it is
// parsed: the parsed document and its position index take far more memory
// than its text (an 8-million-number list would take over a gigabyte). Every
// value but the first of an array or object follows a comma outside a string.
void CheckJsonValueCount(std::string_view text, const std::string& file) {
  std::size_t commas = 0;
  int line = 1;
  std::size_t line_start = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '\n') {
      ++line;
      line_start = i + 1;
    } else if (c == ',' && ++commas >= kMaxStudyJsonValues) {
      throw InputError({{Severity::kError,
                         {file, line, static_cast<int>(i - line_start + 1)},
                         "",
                         "the study holds more than " + input::GroupThousands(kMaxStudyJsonValues) +
                             " JSON values, the most a study may hold (explicit \"values\" lists "
                             "included): give long lists as a \"range\", or split the study"}});
    }
  }
}

}  // namespace

Study ReadStudy(std::string_view text, const std::filesystem::path& file,
                const StudyLimits& limits) {
  return input::GuardReader(file.string(), [&] {
    CheckJsonValueCount(text, file.string());
    return StudyReader(text, file, limits).Read();
  });
}

Study ReadStudyFile(const std::filesystem::path& path, const StudyLimits& limits) {
  return ReadStudy(input::ReadTextFile(path, limits.max_file_bytes), path, limits);
}

}  // namespace sssp::sweep
