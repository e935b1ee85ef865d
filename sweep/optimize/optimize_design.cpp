#include "sweep/optimize/optimize_design.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "engine/input/diagnostics.h"
#include "engine/input/json_positions.h"
#include "engine/model/format.h"

namespace sssp::sweep {
namespace {

using json = nlohmann::ordered_json;

constexpr OptimizeAlgorithm kAlgorithms[] = {OptimizeAlgorithm::kCobyla, OptimizeAlgorithm::kBobyqa,
                                             OptimizeAlgorithm::kSbplx, OptimizeAlgorithm::kDirectL,
                                             OptimizeAlgorithm::kIsres};

// Collects the faults of one design, each at its JSON path.
class DesignReader {
 public:
  DesignReader(const Study& study, std::string_view text)
      : study_(study),
        owned_text_(text.empty() ? study.definition.dump(2) : std::string(text)),
        positions_(owned_text_, study.file.string()) {}

  OptimizeDesign Read() {
    const json& design = study_.definition.at("design");
    static const std::set<std::string> kKeys = {
        "type",   "minimize",        "maximize",    "constraints", "algorithm",
        "starts", "max_evaluations", "x_tolerance", "f_tolerance", "active_tolerance",
        "seed"};
    for (const auto& [key, value] : design.items()) {
      if (!kKeys.count(key))
        Error("/design/" + key, "", "unknown key '" + key + "' of an optimize design");
    }
    ReadObjective(design);
    ReadConstraints(design);
    ReadAlgorithm(design);
    ReadCount(design, "starts", 1, kMaxOptimizeStarts, out_.starts);
    ReadCount(design, "max_evaluations", 2, kMaxOptimizeEvaluations, out_.max_evaluations);
    ReadPositive(design, "x_tolerance", out_.x_tolerance);
    ReadPositive(design, "f_tolerance", out_.f_tolerance);
    ReadPositive(design, "active_tolerance", out_.active_tolerance);
    if (const json* seed = Member(design, "seed")) {
      if (!seed->is_number_unsigned())
        Error("/design/seed", "", "expected an integer >= 0");
      else
        out_.seed = seed->get<std::uint64_t>();
    }
    CheckVariables();
    if (!errors_.empty()) throw input::InputError(errors_);
    return out_;
  }

 private:
  void Error(const std::string& pointer, const std::string& parameter, const std::string& why) {
    errors_.push_back(positions_.ErrorAt(pointer, parameter, why));
  }

  static const json* Member(const json& object, const char* key) {
    auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  void ReadObjective(const json& design) {
    const json* minimize = Member(design, "minimize");
    const json* maximize = Member(design, "maximize");
    if ((minimize != nullptr) == (maximize != nullptr)) {
      Error("/design", "",
            "an optimize design names one objective: \"minimize\": METRIC or "
            "\"maximize\": METRIC");
      return;
    }
    const json& metric = minimize ? *minimize : *maximize;
    const std::string at = minimize ? "/design/minimize" : "/design/maximize";
    if (!metric.is_string() || metric.get<std::string>().empty()) {
      Error(at, "", "expected the name of a stored metric, e.g. \"glow_lb\"");
      return;
    }
    out_.objective = metric.get<std::string>();
    out_.sense = minimize ? Sense::kMinimize : Sense::kMaximize;
  }

  void ReadConstraints(const json& design) {
    const json* constraints = Member(design, "constraints");
    if (!constraints) return;
    if (!constraints->is_array()) {
      Error("/design/constraints", "",
            "expected an array of {\"metric\": M, \"max\": x} or "
            "{\"metric\": M, \"min\": x}");
      return;
    }
    for (size_t i = 0; i < constraints->size(); ++i) {
      const json& c = (*constraints)[i];
      const std::string at = "/design/constraints/" + std::to_string(i);
      const json* metric = c.is_object() ? Member(c, "metric") : nullptr;
      const json* max = c.is_object() ? Member(c, "max") : nullptr;
      const json* min = c.is_object() ? Member(c, "min") : nullptr;
      if (!metric || !metric->is_string() || (max != nullptr) == (min != nullptr) ||
          c.size() != 2) {
        Error(at, "", "a constraint is {\"metric\": M, \"max\": x} or {\"metric\": M, \"min\": x}");
        continue;
      }
      const json& limit = max ? *max : *min;
      if (!limit.is_number() || !std::isfinite(limit.get<double>())) {
        Error(at + (max ? "/max" : "/min"), metric->get<std::string>(), "expected a finite number");
        continue;
      }
      MetricConstraint constraint;
      constraint.metric = metric->get<std::string>();
      constraint.kind = max ? BoundKind::kAtMost : BoundKind::kAtLeast;
      constraint.limit = limit.get<double>();
      constraint.text =
          constraint.metric + (max ? "<=" : ">=") + model::FormatNumber(constraint.limit);
      out_.constraints.push_back(std::move(constraint));
    }
  }

  void ReadAlgorithm(const json& design) {
    out_.algorithm =
        out_.constraints.empty() ? OptimizeAlgorithm::kBobyqa : OptimizeAlgorithm::kCobyla;
    const json* algorithm = Member(design, "algorithm");
    if (!algorithm) return;
    bool known = false;
    for (OptimizeAlgorithm a : kAlgorithms) {
      if (*algorithm == OptimizeAlgorithmName(a)) {
        out_.algorithm = a;
        known = true;
      }
    }
    if (!known) {
      Error("/design/algorithm", "",
            "algorithm is cobyla, bobyqa, sbplx, direct_l or isres, not " + algorithm->dump());
      return;
    }
    if (!out_.constraints.empty() && !TakesConstraints(out_.algorithm)) {
      Error("/design/algorithm", "",
            std::string(OptimizeAlgorithmName(out_.algorithm)) +
                " takes bounds only, and this design has constraints: use cobyla (local) or "
                "isres (global)");
    }
  }

  void ReadCount(const json& design, const char* key, int min, int max, int& out) {
    const json* v = Member(design, key);
    if (!v) return;
    if (!v->is_number_integer() || v->get<std::int64_t>() < min || v->get<std::int64_t>() > max) {
      Error(std::string("/design/") + key, "",
            "expected an integer from " + std::to_string(min) + " to " + std::to_string(max));
      return;
    }
    out = static_cast<int>(v->get<std::int64_t>());
  }

  void ReadPositive(const json& design, const char* key, double& out) {
    const json* v = Member(design, key);
    if (!v) return;
    if (!v->is_number() || !(v->get<double>() > 0.0) || !(v->get<double>() < 1.0)) {
      Error(std::string("/design/") + key, "", "expected a number > 0 and < 1");
      return;
    }
    out = v->get<double>();
  }

  // The bounds are the ends of each variable's range or span.
  void CheckVariables() {
    for (size_t k = 0; k < study_.variables.size(); ++k) {
      const Variable& v = study_.variables[k];
      if (v.source == ValueSource::kLinearRange || v.source == ValueSource::kLogRange ||
          v.source == ValueSource::kRelativeSpan) {
        if (v.AtUnit(0.0) == v.AtUnit(1.0))
          Error("/variables/" + std::to_string(k), v.name,
                "the range is one point: an optimizer needs from != to");
        continue;
      }
      Error("/variables/" + std::to_string(k), v.name,
            "an optimize design moves each variable between bounds: give a \"range\" "
            "{\"from\": a, \"to\": b} or a \"span\"");
    }
  }

  const Study& study_;
  std::string owned_text_;
  input::JsonPositionIndex positions_;
  std::vector<input::Diagnostic> errors_;
  OptimizeDesign out_;
};

}  // namespace

const char* OptimizeAlgorithmName(OptimizeAlgorithm algorithm) {
  switch (algorithm) {
    case OptimizeAlgorithm::kCobyla:
      return "cobyla";
    case OptimizeAlgorithm::kBobyqa:
      return "bobyqa";
    case OptimizeAlgorithm::kSbplx:
      return "sbplx";
    case OptimizeAlgorithm::kDirectL:
      return "direct_l";
    case OptimizeAlgorithm::kIsres:
      return "isres";
  }
  return "cobyla";
}

bool TakesConstraints(OptimizeAlgorithm algorithm) {
  return algorithm == OptimizeAlgorithm::kCobyla || algorithm == OptimizeAlgorithm::kIsres;
}

bool IsGlobal(OptimizeAlgorithm algorithm) {
  return algorithm == OptimizeAlgorithm::kDirectL || algorithm == OptimizeAlgorithm::kIsres;
}

OptimizeBounds BoundsOf(const Study& study) {
  OptimizeBounds out;
  for (const Variable& v : study.variables) {
    const double a = v.AtUnit(0.0), b = v.AtUnit(1.0);
    out.lower.push_back(std::min(a, b));
    out.upper.push_back(std::max(a, b));
  }
  return out;
}

OptimizeDesign ReadOptimizeDesign(const Study& study, std::string_view text) {
  return DesignReader(study, text).Read();
}

}  // namespace sssp::sweep
