#include "sweep/analysis/sensitivity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/report/csv_writer.h"
#include "sweep/analysis/printed_table.h"

namespace sssp::sweep {
namespace {

// The value of a metric in a case, when the case converged and the value is finite.
std::optional<double> Value(const StoredCase* c, const std::string& metric) {
  if (c == nullptr || !c->converged()) return std::nullopt;
  auto it = c->metrics.find(metric);
  if (it == c->metrics.end()) return std::nullopt;
  return it->second;
}

Sensitivity Differentiate(const std::string& metric, const std::string& variable,
                          const StoredCase& base, const StoredCase* minus, const StoredCase* plus,
                          double tolerance) {
  Sensitivity s;
  s.metric = metric;
  s.variable = variable;
  auto at = [&](const StoredCase* c) {
    auto it = c->variables.find(variable);
    return it == c->variables.end() ? 0.0 : it->second;
  };
  const double v0 = at(&base);
  s.base_value = v0;
  const std::optional<double> m0 = Value(&base, metric);
  const std::optional<double> m_minus = Value(minus, metric);
  const std::optional<double> m_plus = Value(plus, metric);
  s.base_metric = m0;
  const double v_minus = minus ? at(minus) : v0;
  const double v_plus = plus ? at(plus) : v0;
  if (m0 && m_plus && v_plus != v0) s.forward = (*m_plus - *m0) / (v_plus - v0);
  if (m0 && m_minus && v_minus != v0) s.backward = (*m0 - *m_minus) / (v0 - v_minus);

  if (m_minus && m_plus && v_plus != v_minus) {
    s.derivative = (*m_plus - *m_minus) / (v_plus - v_minus);
    s.step = 0.5 * (v_plus - v_minus);
    if (s.forward && s.backward) s.second_derivative = (*s.forward - *s.backward) / s.step;
    if (!m0) {
      s.flag = DifferenceFlag::kBaseFailed;
    } else if (s.forward && s.backward &&
               std::abs(*s.forward - *s.backward) >
                   tolerance * std::max(std::abs(*s.forward), std::abs(*s.backward))) {
      s.flag = DifferenceFlag::kNonlinear;
    }
  } else if (s.forward) {
    s.derivative = s.forward;
    s.step = std::abs(v_plus - v0);
    s.flag = DifferenceFlag::kMinusFailed;
  } else if (s.backward) {
    s.derivative = s.backward;
    s.step = std::abs(v0 - v_minus);
    s.flag = DifferenceFlag::kPlusFailed;
  } else {
    s.flag = DifferenceFlag::kNoDifference;
  }
  if (s.derivative && m0 && *m0 != 0.0) s.elasticity = *s.derivative * v0 / *m0;
  return s;
}

bool RatioShown(const SensitivityFilter& filter, const std::string& metric) {
  if (std::find(filter.constrained.begin(), filter.constrained.end(), "all") !=
      filter.constrained.end()) {
    return Shown(filter.metrics, metric);
  }
  return std::find(filter.constrained.begin(), filter.constrained.end(), metric) !=
         filter.constrained.end();
}

}  // namespace

bool SensitivityOptions::IsValid(std::string* error) const {
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance)) {
    *error = "the nonlinearity tolerance must be a finite number >= 0";
    return false;
  }
  return true;
}

const char* DifferenceFlagName(DifferenceFlag flag) {
  switch (flag) {
    case DifferenceFlag::kNone:
      return "";
    case DifferenceFlag::kNonlinear:
      return "nonlinear";
    case DifferenceFlag::kMinusFailed:
      return "minus_failed";
    case DifferenceFlag::kPlusFailed:
      return "plus_failed";
    case DifferenceFlag::kBaseFailed:
      return "base_failed";
    case DifferenceFlag::kNoDifference:
      return "no_difference";
  }
  return "";
}

const Sensitivity* SensitivityTable::Find(const std::string& metric,
                                          const std::string& variable) const {
  for (const Sensitivity& s : sensitivities) {
    if (s.metric == metric && s.variable == variable) return &s;
  }
  return nullptr;
}

const ExchangeRatio* SensitivityTable::FindRatio(const std::string& metric,
                                                 const std::string& of_variable,
                                                 const std::string& per_variable) const {
  for (const ExchangeRatio& r : exchange_ratios) {
    if (r.metric == metric && r.of_variable == of_variable && r.per_variable == per_variable)
      return &r;
  }
  return nullptr;
}

std::optional<SensitivityTable> ComputeSensitivities(const StoredStudy& study,
                                                     const SensitivityOptions& options,
                                                     std::string* error) {
  if (!options.IsValid(error)) return std::nullopt;
  const StoredCase* base = nullptr;
  std::map<std::string, const StoredCase*> minus, plus;
  for (const StoredCase& c : study.cases) {
    if (c.role == CaseRole::kBase && base == nullptr) base = &c;
    if (c.role == CaseRole::kMinus) minus.emplace(c.role_variable, &c);
    if (c.role == CaseRole::kPlus) plus.emplace(c.role_variable, &c);
  }
  if (base == nullptr) {
    *error =
        "study '" + study.name + "' has no base case" +
        (study.design_type.empty() ? std::string() : " (its design is " + study.design_type + ")") +
        ": sensitivities need a one_at_a_time study";
    return std::nullopt;
  }
  SensitivityTable table;
  table.study = study.name;
  table.study_id = study.study_id;
  table.tolerance = options.tolerance;
  table.base_status = std::string(StatusText(base->status));
  table.variables = study.variables;
  table.metrics = study.metrics;
  auto find = [](const std::map<std::string, const StoredCase*>& cases, const std::string& v) {
    auto it = cases.find(v);
    return it == cases.end() ? nullptr : it->second;
  };
  for (const std::string& metric : study.metrics) {
    for (const std::string& variable : study.variables) {
      table.sensitivities.push_back(Differentiate(metric, variable, *base, find(minus, variable),
                                                  find(plus, variable), options.tolerance));
    }
  }
  const size_t n = study.variables.size();
  for (size_t m = 0; m < study.metrics.size(); ++m) {
    for (size_t per = 0; per < n; ++per) {
      for (size_t of = 0; of < n; ++of) {
        if (per == of) continue;
        const Sensitivity& d_per = table.sensitivities[m * n + per];
        const Sensitivity& d_of = table.sensitivities[m * n + of];
        ExchangeRatio r;
        r.metric = study.metrics[m];
        r.of_variable = study.variables[of];
        r.per_variable = study.variables[per];
        for (const Sensitivity* s : {&d_per, &d_of}) {
          if (s->flag == DifferenceFlag::kNone) continue;
          if (!r.flag.empty()) r.flag += ',';
          r.flag += s->variable + ":" + DifferenceFlagName(s->flag);
          r.degraded = r.degraded || s->degraded();
        }
        if (d_per.derivative && d_of.derivative) {
          if (*d_of.derivative != 0.0) {
            r.ratio = -*d_per.derivative / *d_of.derivative;
          } else {
            r.flag += std::string(r.flag.empty() ? "" : ",") + "zero_denominator";
          }
        }
        r.degraded = r.degraded || !r.ratio;
        table.exchange_ratios.push_back(std::move(r));
      }
    }
  }
  return table;
}

void StoreSensitivities(ResultsStore& store, const SensitivityTable& table) {
  // The tables are schemas/results.sql's (schema 3), made when the store opened.
  Connection& db = store.connection();
  Transaction transaction(db);
  {
    Statement clear_s(db, "DELETE FROM sensitivities WHERE study_id = ?1");
    clear_s.Bind(1, table.study_id).Run();
    Statement clear_r(db, "DELETE FROM exchange_ratios WHERE study_id = ?1");
    clear_r.Bind(1, table.study_id).Run();
    Statement insert_s(db,
                       "INSERT INTO sensitivities (study_id, study, metric, variable,"
                       " base_value, step, base_metric, derivative, elasticity, forward,"
                       " backward, second_derivative, flag, tolerance) VALUES"
                       " (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14)");
    for (const Sensitivity& s : table.sensitivities) {
      insert_s.Bind(1, table.study_id)
          .Bind(2, table.study)
          .Bind(3, s.metric)
          .Bind(4, s.variable)
          .Bind(5, s.base_value)
          .Bind(6, s.step)
          .Bind(7, s.base_metric)
          .Bind(8, s.derivative)
          .Bind(9, s.elasticity)
          .Bind(10, s.forward)
          .Bind(11, s.backward)
          .Bind(12, s.second_derivative)
          .Bind(13, std::string_view(DifferenceFlagName(s.flag)))
          .Bind(14, table.tolerance);
      insert_s.Run();
    }
    Statement insert_r(db,
                       "INSERT INTO exchange_ratios (study_id, study, metric, of_variable,"
                       " per_variable, ratio, flag) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    for (const ExchangeRatio& r : table.exchange_ratios) {
      insert_r.Bind(1, table.study_id)
          .Bind(2, table.study)
          .Bind(3, r.metric)
          .Bind(4, r.of_variable)
          .Bind(5, r.per_variable)
          .Bind(6, r.ratio)
          .Bind(7, r.flag);
      insert_r.Run();
    }
  }
  transaction.Commit();
}

std::string FormatValue(std::optional<double> value) {
  if (!value) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", *value);
  return text;
}

std::string FormatSensitivityTable(const SensitivityTable& table, const SensitivityFilter& filter) {
  std::ostringstream out;
  out << "study " << table.study << ": base case " << table.base_status
      << "; nonlinear when |forward - backward| > " << FormatValue(table.tolerance)
      << " * max(|forward|, |backward|)\n\n";
  PrintedTable derivatives({"metric", "variable", "base", "step", "metric at base",
                            "d metric/d var", "elasticity", "forward", "backward",
                            "d2 metric/d var2", "flag"});
  for (const Sensitivity& s : table.sensitivities) {
    if (!Shown(filter.metrics, s.metric)) continue;
    derivatives.Add({s.metric, s.variable, FormatValue(s.base_value), FormatValue(s.step),
                     FormatValue(s.base_metric), FormatValue(s.derivative),
                     FormatValue(s.elasticity), FormatValue(s.forward), FormatValue(s.backward),
                     FormatValue(s.second_derivative), DifferenceFlagName(s.flag)});
  }
  out << derivatives.Format();
  PrintedTable ratios({"at fixed", "of", "per", "d of/d per", "flag"});
  for (const ExchangeRatio& r : table.exchange_ratios) {
    if (!RatioShown(filter, r.metric)) continue;
    ratios.Add({r.metric, r.of_variable, r.per_variable, FormatValue(r.ratio), r.flag});
  }
  if (ratios.rows() > 0) out << "\nexchange ratios: -(dm/d per)/(dm/d of)\n" << ratios.Format();
  return out.str();
}

std::string FormatSensitivityCsv(const SensitivityTable& table, const SensitivityFilter& filter) {
  std::ostringstream out;
  report::CsvWriter csv(out);
  for (const char* name :
       {"kind", "study", "metric", "variable", "per_variable", "base_value", "step", "base_metric",
        "value", "elasticity", "forward", "backward", "second_derivative", "flag"}) {
    csv.Text(name);
  }
  csv.EndRecord();
  for (const Sensitivity& s : table.sensitivities) {
    if (!Shown(filter.metrics, s.metric)) continue;
    csv.Text("derivative").Text(table.study).Text(s.metric).Text(s.variable).Empty();
    csv.Number(s.base_value).Number(s.step).Number(s.base_metric).Number(s.derivative);
    csv.Number(s.elasticity).Number(s.forward).Number(s.backward).Number(s.second_derivative);
    csv.Text(DifferenceFlagName(s.flag));
    csv.EndRecord();
  }
  for (const ExchangeRatio& r : table.exchange_ratios) {
    if (!RatioShown(filter, r.metric)) continue;
    csv.Text("exchange_ratio").Text(table.study).Text(r.metric).Text(r.of_variable);
    csv.Text(r.per_variable).Empty().Empty().Empty().Number(r.ratio);
    csv.Empty().Empty().Empty().Empty().Text(r.flag);
    csv.EndRecord();
  }
  return out.str();
}

std::string FormatSensitivityJson(const SensitivityTable& table, const SensitivityFilter& filter) {
  using json = nlohmann::ordered_json;
  json doc = {{"study", table.study},           {"base_status", table.base_status},
              {"tolerance", table.tolerance},   {"variables", table.variables},
              {"sensitivities", json::array()}, {"exchange_ratios", json::array()}};
  for (const Sensitivity& s : table.sensitivities) {
    if (!Shown(filter.metrics, s.metric)) continue;
    doc["sensitivities"].push_back({{"metric", s.metric},
                                    {"variable", s.variable},
                                    {"base_value", s.base_value},
                                    {"step", s.step},
                                    {"base_metric", JsonMeasure(s.base_metric)},
                                    {"derivative", JsonMeasure(s.derivative)},
                                    {"elasticity", JsonMeasure(s.elasticity)},
                                    {"forward", JsonMeasure(s.forward)},
                                    {"backward", JsonMeasure(s.backward)},
                                    {"second_derivative", JsonMeasure(s.second_derivative)},
                                    {"flag", DifferenceFlagName(s.flag)}});
  }
  for (const ExchangeRatio& r : table.exchange_ratios) {
    if (!RatioShown(filter, r.metric)) continue;
    doc["exchange_ratios"].push_back({{"metric", r.metric},
                                      {"of", r.of_variable},
                                      {"per", r.per_variable},
                                      {"ratio", JsonMeasure(r.ratio)},
                                      {"flag", r.flag}});
  }
  return doc.dump(2) + "\n";
}

}  // namespace sssp::sweep
