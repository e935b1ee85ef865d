#include "sweep/analysis/expectations.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "engine/input/deck.h"
#include "engine/input/json_document.h"
#include "engine/input/json_positions.h"
#include "sweep/analysis/printed_table.h"

namespace sssp::sweep {
namespace {

using json = nlohmann::ordered_json;
using input::Diagnostic;
using input::InputError;
using input::Severity;

using Positions = input::JsonPositionIndex;

struct Reader {
  Positions positions;
  std::vector<Diagnostic> errors;

  void Error(const std::string& pointer, const std::string& parameter, const std::string& message) {
    errors.push_back(positions.ErrorAt(pointer, parameter, message));
  }
  bool Name(const json& object, const std::string& at, const char* key, std::string& out) {
    if (!object.contains(key)) return false;
    const json& value = object[key];
    if (!value.is_string() || value.get<std::string>().empty()) {
      Error(at + "/" + key, "", std::string(key) + " is a non-empty string");
      return false;
    }
    out = value.get<std::string>();
    return true;
  }
  bool Number(const json& object, const std::string& at, const char* key, double minimum,
              std::optional<double>& out) {
    if (!object.contains(key)) return false;
    const json& value = object[key];
    if (!value.is_number() || !std::isfinite(value.get<double>()) ||
        value.get<double>() < minimum) {
      Error(at + "/" + key, "",
            std::string(key) + " is a finite number" + (std::isinf(minimum) ? "" : " >= 0"));
      return false;
    }
    out = value.get<double>();
    return true;
  }
};

ExpectationKind KindNamed(const std::string& name, bool* ok) {
  *ok = true;
  if (name == "metric") return ExpectationKind::kMetric;
  if (name == "derivative") return ExpectationKind::kDerivative;
  if (name == "elasticity") return ExpectationKind::kElasticity;
  if (name == "second_derivative") return ExpectationKind::kSecondDerivative;
  if (name == "exchange_ratio") return ExpectationKind::kExchangeRatio;
  *ok = false;
  return ExpectationKind::kMetric;
}

std::string Band(double low, double high) {
  return "[" + FormatValue(low) + ", " + FormatValue(high) + "]";
}

}  // namespace

const char* ExpectationKindName(ExpectationKind kind) {
  switch (kind) {
    case ExpectationKind::kMetric:
      return "metric";
    case ExpectationKind::kDerivative:
      return "derivative";
    case ExpectationKind::kElasticity:
      return "elasticity";
    case ExpectationKind::kSecondDerivative:
      return "second_derivative";
    case ExpectationKind::kExchangeRatio:
      return "exchange_ratio";
  }
  return "";
}

std::string Expectation::Label() const {
  switch (kind) {
    case ExpectationKind::kMetric:
      return metric + " at the base";
    case ExpectationKind::kDerivative:
      return "d " + metric + " / d " + variable;
    case ExpectationKind::kElasticity:
      return "elasticity of " + metric + " in " + variable;
    case ExpectationKind::kSecondDerivative:
      return "d2 " + metric + " / d " + variable + "^2";
    case ExpectationKind::kExchangeRatio:
      return "d " + of_variable + " / d " + per_variable + " at fixed " + metric;
  }
  return "";
}

namespace {

// The top level: no unknown key, the study's name, the description and the
// tolerance; throws the errors so far when there is no expectations array to
// read on.
void ReadTopLevel(const json& doc, Reader& r, ExpectationSet& set) {
  if (!doc.is_object()) {
    r.Error("", "", "an expectations file is a JSON object");
    throw InputError(r.errors);
  }
  static const std::set<std::string> kTop = {"$schema", "study", "description", "tolerance",
                                             "expectations"};
  for (const auto& [key, value] : doc.items()) {
    if (!kTop.count(key)) r.Error("/" + key, "", "unknown key '" + key + "'");
  }
  if (r.Name(doc, "", "study", set.study) &&
      set.study.find_first_not_of(
          "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-") !=
          std::string::npos) {
    r.Error("/study", "", "a study name is made of [A-Za-z0-9_-]");
  }
  if (doc.contains("description") && !doc["description"].is_string())
    r.Error("/description", "", "description is a string");
  std::optional<double> tolerance;
  if (r.Number(doc, "", "tolerance", 0.0, tolerance)) set.tolerance = tolerance;
  if (!doc.contains("expectations") || !doc["expectations"].is_array() ||
      doc["expectations"].empty()) {
    r.Error(doc.contains("expectations") ? "/expectations" : "", "",
            "expectations is a non-empty array");
    throw InputError(r.errors);
  }
}

// The expectation's kind; false (with the error recorded) when it has none
// that is known.
bool ReadKind(const json& item, const std::string& at, Reader& r, Expectation& e) {
  if (!item.contains("kind") || !item["kind"].is_string()) {
    r.Error(item.contains("kind") ? at + "/kind" : at, "",
            "kind is one of metric, derivative, elasticity, second_derivative, exchange_ratio");
    return false;
  }
  bool kind_ok = false;
  e.kind = KindNamed(item["kind"].get<std::string>(), &kind_ok);
  if (!kind_ok)
    r.Error(at + "/kind", "",
            "unknown kind '" + item["kind"].get<std::string>() +
                "' (metric, derivative, elasticity, second_derivative, exchange_ratio)");
  return kind_ok;
}

// The metric and the variables the expectation names, and (when its kind is
// known) whether they are the ones its kind takes.
void ReadNames(const json& item, const std::string& at, bool kind_ok, Reader& r, Expectation& e) {
  if (!r.Name(item, at, "metric", e.metric) && !item.contains("metric"))
    r.Error(at, "", "an expectation names its metric");
  const bool has_variable = r.Name(item, at, "variable", e.variable);
  const bool has_of = r.Name(item, at, "of", e.of_variable);
  const bool has_per = r.Name(item, at, "per", e.per_variable);
  if (!kind_ok) return;
  const bool ratio = e.kind == ExpectationKind::kExchangeRatio;
  const bool by_variable = e.kind == ExpectationKind::kDerivative ||
                           e.kind == ExpectationKind::kElasticity ||
                           e.kind == ExpectationKind::kSecondDerivative;
  if (by_variable && !has_variable && !item.contains("variable"))
    r.Error(at, "", std::string("a ") + ExpectationKindName(e.kind) + " names its variable");
  if (!by_variable && item.contains("variable"))
    r.Error(at + "/variable", "",
            std::string("a ") + ExpectationKindName(e.kind) + " takes no variable" +
                (ratio ? " (it names of and per)" : ""));
  if (ratio && ((!has_of && !item.contains("of")) || (!has_per && !item.contains("per"))))
    r.Error(at, "", "an exchange_ratio names of and per");
  if (!ratio) {
    for (const char* key : {"of", "per"}) {
      if (item.contains(key))
        r.Error(at + "/" + key, "", std::string(key) + " belongs to an exchange_ratio");
    }
  }
  if (ratio && has_of && has_per && e.of_variable == e.per_variable)
    r.Error(at + "/per", "", "of and per name the same variable");
}

// The allowed band: given as [min, max], or expected with abs and/or rel.
void ReadBand(const json& item, const std::string& at, Reader& r, Expectation& e) {
  std::optional<double> expected, abs, rel;
  r.Number(item, at, "expected", -INFINITY, expected);
  r.Number(item, at, "abs", 0.0, abs);
  r.Number(item, at, "rel", 0.0, rel);
  e.expected = expected;
  if (item.contains("band")) {
    const json& band = item["band"];
    if (!band.is_array() || band.size() != 2 || !band[0].is_number() || !band[1].is_number() ||
        !std::isfinite(band[0].get<double>()) || !std::isfinite(band[1].get<double>())) {
      r.Error(at + "/band", "", "band is [min, max], two finite numbers");
    } else if (band[0].get<double>() > band[1].get<double>()) {
      r.Error(at + "/band", "", "band is [min, max] with min <= max");
    } else {
      e.low = band[0].get<double>();
      e.high = band[1].get<double>();
    }
    if (item.contains("abs") || item.contains("rel"))
      r.Error(at + "/band", "", "a band excludes abs and rel");
  } else if (!item.contains("expected")) {
    r.Error(at, "", "an expectation gives expected with abs and/or rel, or a band");
  } else if (!item.contains("abs") && !item.contains("rel")) {
    r.Error(at, "", "expected needs its tolerance: abs and/or rel (or give a band)");
  } else if (expected) {
    const double w = std::max(abs.value_or(0.0), rel.value_or(0.0) * std::abs(*expected));
    e.low = *expected - w;
    e.high = *expected + w;
  }
}

// One expectation object at JSON pointer `at`; its errors go to `r`.
Expectation ReadExpectation(const json& item, const std::string& at, Reader& r) {
  static const std::set<std::string> kKeys = {"kind",     "metric", "variable", "of",   "per",
                                              "expected", "abs",    "rel",      "band", "note"};
  Expectation e;
  e.pointer = at;
  e.position = r.positions.Locate(at);
  for (const auto& [key, value] : item.items()) {
    if (!kKeys.count(key)) r.Error(at + "/" + key, "", "unknown key '" + key + "'");
  }
  const bool kind_ok = ReadKind(item, at, r, e);
  ReadNames(item, at, kind_ok, r, e);
  ReadBand(item, at, r, e);
  if (item.contains("note")) {
    if (item["note"].is_string())
      e.note = item["note"].get<std::string>();
    else
      r.Error(at + "/note", "", "note is a string");
  }
  return e;
}

ExpectationSet ReadExpectationsUnguarded(std::string_view text, const std::filesystem::path& file) {
  const std::string file_name = file.string();
  const json doc = input::ParseJsonDocument(text, file_name);
  Reader r{Positions(text, file_name), {}};
  ExpectationSet set;
  ReadTopLevel(doc, r, set);
  const json& list = doc["expectations"];
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string at = "/expectations/" + std::to_string(i);
    const json& item = list[i];
    if (!item.is_object()) {
      r.Error(at, "", "an expectation is an object");
      continue;
    }
    const size_t errors_before = r.errors.size();
    Expectation e = ReadExpectation(item, at, r);
    if (r.errors.size() == errors_before) set.expectations.push_back(std::move(e));
  }
  if (!r.errors.empty()) throw InputError(r.errors);
  return set;
}

}  // namespace

ExpectationSet ReadExpectations(std::string_view text, const std::filesystem::path& file) {
  return input::GuardReader(file.string(), [&] { return ReadExpectationsUnguarded(text, file); });
}

ExpectationSet ReadExpectationsFile(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  return ReadExpectations(input::ReadTextFile(path, max_bytes), path);
}

std::vector<Diagnostic> CheckNames(const ExpectationSet& set, const StoredStudy& study) {
  return CheckNames(set, study.name, study.variables, &study.metrics);
}

std::vector<Diagnostic> CheckNames(const ExpectationSet& set, const std::string& study_name,
                                   const std::vector<std::string>& variables,
                                   const std::vector<std::string>* metrics) {
  std::vector<Diagnostic> errors;
  auto has = [](const std::vector<std::string>& names, const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  auto list = [](const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  };
  if (!set.study.empty() && set.study != study_name) {
    errors.push_back({Severity::kError,
                      {},
                      "",
                      "the expectations are for study '" + set.study + "', not '" + study_name +
                          "' (at /study)"});
  }
  for (const Expectation& e : set.expectations) {
    if (metrics != nullptr && !has(*metrics, e.metric)) {
      errors.push_back({Severity::kError, e.position, e.metric,
                        "study '" + study_name + "' has no metric '" + e.metric + "' (at " +
                            e.pointer + "/metric)"});
    }
    const std::vector<std::pair<const char*, const std::string*>> names = {
        {"variable", &e.variable}, {"of", &e.of_variable}, {"per", &e.per_variable}};
    for (const auto& [key, name] : names) {
      if (name->empty() || has(variables, *name)) continue;
      errors.push_back({Severity::kError, e.position, *name,
                        "study '" + study_name + "' has no variable '" + *name + "' (variables: " +
                            list(variables) + ") (at " + e.pointer + "/" + key + ")"});
    }
  }
  return errors;
}

std::vector<ExpectationOutcome> EvaluateExpectations(const ExpectationSet& set,
                                                     const SensitivityTable& table) {
  std::vector<ExpectationOutcome> outcomes;
  for (const Expectation& e : set.expectations) {
    ExpectationOutcome o;
    o.expectation = &e;
    bool degraded = false;
    if (e.kind == ExpectationKind::kExchangeRatio) {
      const ExchangeRatio* r = table.FindRatio(e.metric, e.of_variable, e.per_variable);
      if (r) {
        o.measured = r->ratio;
        o.flag = r->flag;
        degraded = r->degraded;
      }
    } else if (e.kind == ExpectationKind::kMetric) {
      const Sensitivity* s =
          table.variables.empty() ? nullptr : table.Find(e.metric, table.variables[0]);
      if (s) o.measured = s->base_metric;
      if (table.base_status != "converged") o.flag = "base " + table.base_status;
    } else {
      const Sensitivity* s = table.Find(e.metric, e.variable);
      if (s) {
        o.measured = e.kind == ExpectationKind::kDerivative   ? s->derivative
                     : e.kind == ExpectationKind::kElasticity ? s->elasticity
                                                              : s->second_derivative;
        o.flag = DifferenceFlagName(s->flag);
        degraded = s->degraded();
      }
    }
    if (!o.measured) {
      o.reason = "no value" + (o.flag.empty() ? std::string() : " (" + o.flag + ")");
    } else if (degraded) {
      o.reason = "from a degraded difference (" + o.flag + ")";
    } else if (!(*o.measured >= e.low && *o.measured <= e.high)) {
      o.reason = *o.measured < e.low ? "below the band" : "above the band";
    } else {
      o.passed = true;
    }
    outcomes.push_back(std::move(o));
  }
  return outcomes;
}

std::string FormatOutcomes(const std::vector<ExpectationOutcome>& outcomes) {
  PrintedTable table({"", "expectation", "measured", "expected", "allowed", "flag", "reason"});
  int failed = 0;
  for (const ExpectationOutcome& o : outcomes) {
    const Expectation& e = *o.expectation;
    failed += o.passed ? 0 : 1;
    table.Add({o.passed ? "pass" : "FAIL", e.Label(), FormatValue(o.measured),
               FormatValue(e.expected), Band(e.low, e.high), o.flag, o.reason});
  }
  std::ostringstream out;
  out << table.Format() << outcomes.size() - failed << " of " << outcomes.size()
      << " expectations hold";
  if (failed > 0) out << "; " << failed << " fail";
  out << '\n';
  return out.str();
}

}  // namespace sssp::sweep
