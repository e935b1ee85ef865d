#include "engine/model/validation.h"

#include <cmath>
#include <functional>

#include "engine/model/format.h"

namespace sssp::model {
namespace {

bool IsWhole(double v) { return std::isfinite(v) && v == std::floor(v); }

// A rule on every element of one parameter; returns "" when the value is fine.
struct ElementRule {
  Scope scope;
  const char* name;
  std::function<std::string(double value, const std::vector<int>& subscripts)> check;
};

std::function<std::string(double, const std::vector<int>&)> OneOf(std::vector<int> allowed,
                                                                  std::string meaning) {
  return [allowed, meaning](double v, const std::vector<int>&) -> std::string {
    if (IsWhole(v)) {
      for (int a : allowed) {
        if (v == a) return "";
      }
    }
    return "value " + model::FormatNumber(v) + " is not one of the allowed values (" + meaning +
           ")";
  };
}

std::function<std::string(double, const std::vector<int>&)> WholeIn(int lo, int hi,
                                                                    std::string meaning) {
  return [lo, hi, meaning](double v, const std::vector<int>&) -> std::string {
    if (IsWhole(v) && v >= lo && v <= hi) return "";
    return "value " + model::FormatNumber(v) + " must be a whole number from " +
           std::to_string(lo) + " to " + std::to_string(hi) + " (" + meaning + ")";
  };
}

std::string CheckAlpc(double v, const std::vector<int>&) {
  if (!IsWhole(v) || v < 1 || v > 31) {
    return "value " + model::FormatNumber(v) +
           " must be a whole number from 1 to 31 (manual Table 4-6)";
  }
  const int code = static_cast<int>(v);
  if (code == 16 || code == 22 || code == 30) {
    return "ALPC=" + std::to_string(code) + " is not available to user (manual Table 4-6)";
  }
  if (code == 17 || code == 23 || code == 31) {
    return "ALPC=" + std::to_string(code) + " should not be input (manual Table 4-6)";
  }
  return "";
}

std::string CheckTwc(double v, const std::vector<int>&) {
  // TWC = 10A + B (manual §4.2.3.6, Tables 4-8 and 4-9).
  if (!IsWhole(v) || v < 0 || v > 102) {
    return "value " + model::FormatNumber(v) +
           " is not a propulsion option 10A+B (Tables 4-8, 4-9)";
  }
  const int a = static_cast<int>(v) / 10, b = static_cast<int>(v) % 10;
  if (a == 0) return "";            // SIMPO option B alone, 0..9
  if (b == 1 || b == 2) return "";  // SIMPO option A with thrust-time table B
  return "TWC=" + model::FormatNumber(v) + ": with a thrust-time table (A=" + std::to_string(a) +
         ") B must name table 1 or 2 (Table 4-9)";
}

std::string CheckCrgf(double v, const std::vector<int>&) {
  if (v == 3) return "CRGF=3 is not available to user (manual §4.2.3.3: do not attempt to input)";
  if (IsWhole(v) && (v == 0 || v == 1 || v == 2 || v == 4)) return "";
  return "value " + model::FormatNumber(v) + " is not a targeting option (0, 1, 2 or 4)";
}

const std::vector<ElementRule>& Rules() {
  static const std::vector<ElementRule> rules = {
      {Scope::kSynthesis, "FIRE", OneOf({1, 2}, "1 simultaneous, 2 sequential burns")},
      {Scope::kSynthesis, "BOOTW", OneOf({0, 1}, "0 common engines, 1 non-common engines")},
      {Scope::kSynthesis, "FLYBCK", WholeIn(1, 5, "flyback range method")},
      {Scope::kSynthesis, "FBFUEL", WholeIn(1, 3, "cruise fuel method")},
      {Scope::kSynthesis, "SLVOUT", WholeIn(0, 3, "0 none, 2 final iteration, 3 every iteration")},
      {Scope::kSynthesis, "SYNIT", WholeIn(1, 1000, "number of synthesis iterations")},
      {Scope::kSynthesis, "IDVEL",
       [](double v, const std::vector<int>&) -> std::string {
         if (v > 0 && std::isfinite(v)) return "";
         return "IDVEL has no compiled value and must be input in $DATA2 (a positive velocity, "
                "ft/s)";
       }},
      {Scope::kSynthesis, "TOLMU",
       [](double v, const std::vector<int>&) -> std::string {
         return v > 0 ? "" : "value " + model::FormatNumber(v) + " must be positive";
       }},
      {Scope::kTrajectory, "SEC",
       WholeIn(1, 15, "sections flown; the synthesis flies at least the 7 ascent sections")},
      {Scope::kTrajectory, "ALTF", OneOf({0, 1}, "0 compute RAD from ALT0, 1 ALT0 from RAD")},
      {Scope::kTrajectory, "PSIF", OneOf({0, 1}, "0 compute PSI from ALP, 1 ALP from PSI")},
      {Scope::kTrajectory, "AZMF", WholeIn(0, 8, "azimuth predictor")},
      {Scope::kTrajectory, "PRNT", WholeIn(0, 2, "iteration print option")},
      {Scope::kTrajectory, "YOUT", WholeIn(0, 5, "input table print, Table 4-1a")},
      {Scope::kTrajectory, "GIS", WholeIn(0, 8, "0 none, 1-3 one variable, 4-8 two variables")},
      {Scope::kTrajectory, "CRGF", CheckCrgf},
      {Scope::kTrajectory, "ATMC", WholeIn(0, 2, "0 no atmosphere, 1 atmosphere, 2 with GIMAC")},
      {Scope::kTrajectory, "SIGC", WholeIn(1, 3, "roll angle control, Table 4-3")},
      {Scope::kTrajectory, "LAMC", WholeIn(1, 4, "yaw angle control, Table 4-7")},
      {Scope::kTrajectory, "ALPC", CheckAlpc},
      {Scope::kTrajectory, "TWC", CheckTwc},
      {Scope::kTrajectory, "XKA0", WholeIn(2, 200, "number of atmosphere table points")},
      {Scope::kTrajectory, "XKPT", WholeIn(0, 25, "points in a pitch-rate or alpha table")},
      {Scope::kTrajectory, "TWD5", WholeIn(0, 25, "points in a thrust-time table")},
      {Scope::kTrajectory, "XKA2",
       [](double v, const std::vector<int>& s) -> std::string {
         return s[0] == 1 ? WholeIn(0, 25, "Mach points of an axial-force table")(v, s)
                          : WholeIn(0, 12, "angle-of-attack points of an axial-force table")(v, s);
       }},
      {Scope::kTrajectory, "XKA3",
       [](double v, const std::vector<int>& s) -> std::string {
         return s[0] == 1 ? WholeIn(0, 25, "Mach points of a normal-force table")(v, s)
                          : WholeIn(0, 12, "angle-of-attack points of a normal-force table")(v, s);
       }},
  };
  return rules;
}

// Table arguments must increase over the points in use (linear look-up).
void CheckIncreasing(const CaseInput& input, const char* name, int points, int column,
                     std::vector<ValueProblem>& out) {
  const ParameterSpec* spec = ParameterRegistry::Get().Find(Block::kData1, name);
  const auto values = input.trajectory.Values(*spec);
  const int rows = spec->extents[0];
  for (int i = 1; i < points && i < rows; ++i) {
    const int flat = column * rows + i;
    if (!(values[static_cast<size_t>(flat)] > values[static_cast<size_t>(flat - 1)])) {
      out.push_back({Scope::kTrajectory, spec, flat,
                     "table argument " + spec->ElementName(flat) + " = " +
                         model::FormatNumber(values[static_cast<size_t>(flat)]) +
                         " does not increase from the point before it (" +
                         model::FormatNumber(values[static_cast<size_t>(flat - 1)]) + ")"});
      return;
    }
  }
}

}  // namespace

std::string InputAdvice(const ParameterSpec& spec, int flat_index, Scope scope) {
  std::string advice;
  switch (spec.ElementUse(flat_index)) {
    case Use::kOrbiterOnly:
      if (scope == Scope::kBooster) advice = "an orbiter input in the booster $DATA3 block";
      break;
    case Use::kBoosterOnly:
      if (scope == Scope::kOrbiter) advice = "a booster input in the orbiter $DATA3 block";
      break;
    case Use::kSynthesis:
      // $DATA1 inputs the ascent profile sets are real inputs of a trajectory flown
      // alone; the synthesis says so when it overwrites one.
      if (scope != Scope::kTrajectory) advice = "set by the synthesis, which overwrites this input";
      break;
    case Use::kUnused:
      advice = "not used by the program";
      break;
    default:
      break;
  }
  if (advice.empty()) return advice;
  const ElementNote* note = spec.Note(flat_index);
  return advice + " (manual: " + std::string(note ? note->description : spec.description) + ")";
}

std::vector<ValueProblem> ValidateCase(const CaseInput& input) {
  std::vector<ValueProblem> problems;
  const ParameterRegistry& registry = ParameterRegistry::Get();
  for (const ElementRule& rule : Rules()) {
    const ParameterSpec* spec = registry.Find(ScopeBlock(rule.scope), rule.name);
    if (!spec) continue;
    const auto values = ScopeSet(input, rule.scope).Values(*spec);
    for (int i = 0; i < spec->element_count(); ++i) {
      std::vector<int> subs = spec->Subscripts(i);
      std::string message = rule.check(values[static_cast<size_t>(i)], subs);
      if (!message.empty()) problems.push_back({rule.scope, spec, i, std::move(message)});
    }
  }
  for (Scope scope : kAllScopes) {
    const ParameterSet& set = ScopeSet(input, scope);
    for (const ParameterSpec& spec : registry.Parameters(set.block())) {
      const auto values = set.Values(spec);
      for (int i = 0; i < spec.element_count(); ++i) {
        if (!std::isfinite(values[static_cast<size_t>(i)])) {
          problems.push_back({scope, &spec, i, "value is not a finite number"});
        }
      }
    }
  }
  // Table arguments: atmosphere, aerodynamic Mach and alpha, pitch and thrust times.
  if (problems.empty()) {
    const ParameterSet& t = input.trajectory;
    CheckIncreasing(input, "ALT", static_cast<int>(t.Get("XKA0")), 0, problems);
    for (int set = 1; set <= 5; ++set) {
      CheckIncreasing(input, "XM2", static_cast<int>(t.Get("XKA2", {1, set})), set - 1, problems);
      CheckIncreasing(input, "A2", static_cast<int>(t.Get("XKA2", {2, set})), set - 1, problems);
      // The normal-force tables are read with the axial tables' sizes (AERO3, 6194-6195).
      CheckIncreasing(input, "XM3", static_cast<int>(t.Get("XKA2", {1, set})), set - 1, problems);
      CheckIncreasing(input, "A3", static_cast<int>(t.Get("XKA2", {2, set})), set - 1, problems);
    }
    for (int table = 1; table <= 4; ++table) {
      CheckIncreasing(input, "PT", static_cast<int>(t.Get("XKPT", {table})), table - 1, problems);
    }
    for (int table = 1; table <= 2; ++table) {
      CheckIncreasing(input, "TWD7", static_cast<int>(t.Get("TWD5", {table})), table - 1, problems);
    }
  }
  return problems;
}

bool IsValid(const CaseInput& input, std::string* error) {
  std::vector<ValueProblem> problems = ValidateCase(input);
  if (problems.empty()) return true;
  if (error) {
    const ValueProblem& p = problems.front();
    *error = std::string(ScopeName(p.scope)) + "." + p.spec->ElementName(p.flat_index) + ": " +
             p.message;
  }
  return false;
}

}  // namespace sssp::model
