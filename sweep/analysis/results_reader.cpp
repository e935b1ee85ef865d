#include "sweep/analysis/results_reader.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace sssp::sweep {

std::string ResolveStudyName(ResultsStore& store, const std::string& name, std::string* error) {
  const std::vector<std::string> names = store.StudyNames();
  if (!name.empty()) {
    for (const std::string& n : names) {
      if (n == name) return n;
    }
    *error = "no study named '" + name + "'";
  } else if (names.size() == 1) {
    return names.front();
  } else if (names.empty()) {
    *error = "the database holds no study";
  } else {
    *error = "the database holds " + std::to_string(names.size()) + " studies (";
    for (size_t i = 0; i < names.size(); ++i) *error += (i ? ", " : "") + names[i];
    *error += "): name one with --study";
  }
  if (!name.empty() && !names.empty()) {
    *error += " (stored:";
    for (const std::string& n : names) *error += " " + n;
    *error += ")";
  }
  return "";
}

std::optional<StoredStudy> LoadStudy(ResultsStore& store, const std::string& name,
                                     std::string* error, const StudySelection& selection) {
  using json = nlohmann::json;
  const std::optional<StudyInfo> info = store.Info(name);
  if (!info) {
    *error = "no study named '" + name + "'";
    return std::nullopt;
  }
  StoredStudy study;
  study.study_id = info->study_id;
  study.name = info->name;
  study.mode = info->mode;
  study.status = info->status;
  study.variables = info->variables;
  for (const auto& [metric, column] : info->metric_columns) study.metrics.push_back(metric);
  const json definition = json::parse(info->definition, nullptr, false);
  if (definition.is_object() && definition.contains("design") &&
      definition["design"].is_object() && definition["design"].contains("type") &&
      definition["design"]["type"].is_string()) {
    study.design_type = definition["design"]["type"].get<std::string>();
  }
  auto wanted = [](const std::vector<std::string>& only, const std::string& name) {
    return only.empty() || std::find(only.begin(), only.end(), name) != only.end();
  };
  std::vector<std::string> variables;
  for (const std::string& v : info->variables) {
    if (wanted(selection.variables, v)) variables.push_back(v);
  }
  std::vector<std::pair<std::string, std::string>> metrics;
  for (const auto& mc : info->metric_columns) {
    if (wanted(selection.metrics, mc.first)) metrics.push_back(mc);
  }
  std::string sql =
      "SELECT identity, case_index, COALESCE(role, ''), COALESCE(role_variable, ''), status,"
      " COALESCE(failure_code, '')";
  for (const std::string& v : variables) sql += ", " + QuotedIdentifier(v);
  for (const auto& [metric, column] : metrics) sql += ", " + QuotedIdentifier(column);
  sql += " FROM " + QuotedIdentifier(info->table);
  if (selection.roles_only) sql += " WHERE role IS NOT NULL";
  sql += " ORDER BY case_index";
  Statement select(store.connection(), sql);
  while (select.Step()) {
    StoredCase c;
    c.identity = select.Text(0);
    c.case_index = select.Int(1);
    c.role = select.Text(2);
    c.role_variable = select.Text(3);
    c.status = select.Text(4);
    c.failure_code = select.Text(5);
    int column = 6;
    for (const std::string& v : variables) {
      if (!select.IsNull(column)) c.variables[v] = select.Double(column);
      ++column;
    }
    for (const auto& mc : metrics) {
      if (c.status != "pending") c.metrics[mc.first] = select.OptionalDouble(column);
      ++column;
    }
    study.cases.push_back(std::move(c));
  }
  return study;
}

}  // namespace sssp::sweep
