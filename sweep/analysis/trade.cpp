#include "sweep/analysis/trade.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/report/csv_writer.h"
#include "sweep/analysis/printed_table.h"
#include "sweep/analysis/sensitivity.h"

namespace sssp::sweep {
namespace {

std::string Number(double value) { return FormatValue(value); }

std::string Names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// A level as the messages print it: the shortest text that reads back as
// the same double, so a listed level can be typed back exactly.
std::string Exact(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

std::string LevelList(const std::vector<double>& levels) {
  std::string out;
  for (double l : levels) out += (out.empty() ? "" : ", ") + Exact(l);
  return out;
}

const char* SourceText(SliceLevel::Source source) {
  switch (source) {
    case SliceLevel::Source::kGiven:
      return "given";
    case SliceLevel::Source::kBase:
      return "base";
    case SliceLevel::Source::kMiddle:
      return "middle";
  }
  return "";
}

}  // namespace

std::optional<double> MatchLevel(const std::vector<double>& levels, const std::string& text,
                                 std::string* how, std::string* error) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last || !std::isfinite(value)) {
    *error = "'" + text + "' is not a number (levels: " + LevelList(levels) + ")";
    return std::nullopt;
  }
  for (double level : levels) {
    if (level == value) {
      *how = "exact";
      return level;
    }
  }
  // A level written by a range (1.2 + k * step) may differ from the typed
  // decimal in its last bits: accept the one level within a relative 1e-9.
  std::vector<double> near;
  for (double level : levels) {
    if (std::abs(level - value) <= 1e-9 * std::max(std::abs(level), std::abs(value)))
      near.push_back(level);
  }
  if (near.size() == 1) {
    *how = "within 1e-9 of the level " + Exact(near.front());
    return near.front();
  }
  *error = (near.empty() ? "" : "ambiguous: ") + text +
           " is not a level (levels: " + LevelList(levels) + ")";
  return std::nullopt;
}

std::optional<std::vector<SliceLevel>> ResolveSlice(const StudyHeader& header, const std::string& x,
                                                    const std::string& y,
                                                    const std::vector<std::string>& at,
                                                    std::string* error) {
  std::map<std::string, std::string> given;
  for (const std::string& text : at) {
    const size_t equals = text.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
      *error = "--at '" + text + "': expected VAR=VALUE";
      return std::nullopt;
    }
    const std::string variable = text.substr(0, equals), value = text.substr(equals + 1);
    if (!header.HasVariable(variable)) {
      *error = "--at " + text + ": study '" + header.name + "' has no variable '" + variable +
               "' (variables: " + Names(header.variables) + ")";
      return std::nullopt;
    }
    if (variable == x || variable == y) {
      *error = "--at " + text + ": '" + variable + "' is on an axis (--x/--y)";
      return std::nullopt;
    }
    if (!given.emplace(variable, value).second) {
      *error = "--at names '" + variable + "' twice";
      return std::nullopt;
    }
  }
  std::vector<SliceLevel> slice;
  for (const std::string& variable : header.variables) {
    if (variable == x || variable == y) continue;
    const auto levels = header.levels.find(variable);
    const bool has_levels = levels != header.levels.end() && !levels->second.empty();
    const auto typed = given.find(variable);
    if (!has_levels) {
      if (typed != given.end()) {
        *error = "--at " + variable + "=" + typed->second + ": '" + variable +
                 "' has no grid levels in study '" + header.name + "' (design " +
                 header.design_type + ")";
        return std::nullopt;
      }
      continue;
    }
    SliceLevel s;
    s.variable = variable;
    if (typed != given.end()) {
      std::string why;
      const std::optional<double> level = MatchLevel(levels->second, typed->second, &s.how, &why);
      if (!level) {
        *error = "--at " + variable + "=" + typed->second + ": " + why;
        return std::nullopt;
      }
      s.level = *level;
      s.source = SliceLevel::Source::kGiven;
    } else {
      const auto base = header.base_values.find(variable);
      std::string how, why;
      const std::optional<double> level =
          base == header.base_values.end()
              ? std::nullopt
              : MatchLevel(levels->second, Exact(base->second), &how, &why);
      if (level) {
        s.level = *level;
        s.source = SliceLevel::Source::kBase;
        s.how = "the base case's value";
      } else {
        // The lower of the two middles of an even count.
        s.level = levels->second[(levels->second.size() - 1) / 2];
        s.source = SliceLevel::Source::kMiddle;
        s.how = "the middle level" +
                (base == header.base_values.end()
                     ? std::string()
                     : " (the base case's value " + Exact(base->second) + " is no level)");
      }
    }
    slice.push_back(std::move(s));
  }
  return slice;
}

std::string TradeCell::Text() const {
  switch (state) {
    case State::kValue:
      return Number(value);
    case State::kFailed:
      return failure_code.empty() ? "failed" : failure_code;
    case State::kPending:
      return "pending";
    case State::kMissing:
      return "missing";
    case State::kEmpty:
      break;
  }
  return "";
}

namespace {

std::optional<TradeTable> PivotCases(const StudyHeader& study, const std::vector<StoredCase>& cases,
                                     const std::string& x, const std::string& y,
                                     const std::string& metric,
                                     const std::vector<SliceLevel>& slice, std::string* error) {
  for (const std::string& v : {x, y}) {
    if (std::find(study.variables.begin(), study.variables.end(), v) == study.variables.end()) {
      *error = "study '" + study.name + "' has no variable '" + v +
               "' (variables: " + Names(study.variables) + ")";
      return std::nullopt;
    }
  }
  if (x == y) {
    *error = "--x and --y name the same variable '" + x + "'";
    return std::nullopt;
  }
  if (std::find(study.metrics.begin(), study.metrics.end(), metric) == study.metrics.end()) {
    *error = "study '" + study.name + "' has no metric '" + metric + "'" +
             (study.metrics.empty() ? std::string(" (no case has finished)")
                                    : " (metrics: " + Names(study.metrics) + ")");
    return std::nullopt;
  }
  TradeTable table;
  table.study = study.name;
  table.x = x;
  table.y = y;
  table.metric = metric;
  table.slice = slice;
  for (const StoredCase& c : cases) {
    auto xi = c.variables.find(x), yi = c.variables.find(y);
    if (xi == c.variables.end() || yi == c.variables.end()) continue;
    table.x_values.push_back(xi->second);
    table.y_values.push_back(yi->second);
  }
  for (auto* values : {&table.x_values, &table.y_values}) {
    std::sort(values->begin(), values->end());
    values->erase(std::unique(values->begin(), values->end()), values->end());
  }
  table.cells.assign(table.y_values.size(), std::vector<TradeCell>(table.x_values.size()));
  auto index = [](const std::vector<double>& values, double v) {
    return static_cast<size_t>(std::lower_bound(values.begin(), values.end(), v) - values.begin());
  };
  for (const StoredCase& c : cases) {
    auto xi = c.variables.find(x), yi = c.variables.find(y);
    if (xi == c.variables.end() || yi == c.variables.end()) continue;
    TradeCell& cell =
        table.cells[index(table.y_values, yi->second)][index(table.x_values, xi->second)];
    if (cell.state != TradeCell::State::kEmpty) {
      *error = "more than one case at " + x + " = " + Number(xi->second) + ", " + y + " = " +
               Number(yi->second) + ": study '" + study.name +
               "' moves other variables too: trade needs a two-variable grid, or a slice of"
               " a grid (--at VAR=VALUE)";
      return std::nullopt;
    }
    if (c.failed()) {
      cell.state = TradeCell::State::kFailed;
      cell.failure_code = c.failure_code;
      ++table.failed;
    } else if (!c.converged()) {
      cell.state = TradeCell::State::kPending;
    } else {
      auto m = c.metrics.find(metric);
      if (m == c.metrics.end() || !m->second) {
        cell.state = TradeCell::State::kMissing;
      } else {
        cell.state = TradeCell::State::kValue;
        cell.value = *m->second;
      }
    }
  }
  return table;
}

}  // namespace

std::optional<TradeTable> PivotTrade(const StoredStudy& study, const std::string& x,
                                     const std::string& y, const std::string& metric,
                                     std::string* error) {
  return PivotCases(study, study.cases, x, y, metric, {}, error);
}

std::optional<TradeTable> PivotTrade(StudyReader& reader, const std::string& x,
                                     const std::string& y, const std::string& metric,
                                     const std::vector<SliceLevel>& slice, std::string* error) {
  // Only the slice's cases are kept: memory follows the slice, not the study.
  std::vector<StoredCase> cases;
  StoredCase c;
  while (reader.Next(c)) {
    const bool on_slice = std::all_of(slice.begin(), slice.end(), [&](const SliceLevel& s) {
      const auto v = c.variables.find(s.variable);
      return v != c.variables.end() && v->second == s.level;
    });
    if (on_slice) cases.push_back(c);
  }
  return PivotCases(reader.header(), cases, x, y, metric, slice, error);
}

std::string FormatTradeTable(const TradeTable& table) {
  std::ostringstream out;
  out << "study " << table.study << ": " << table.metric << " (rows " << table.y << ", columns "
      << table.x << ")";
  if (table.failed > 0) out << "; " << table.failed << " failed cells show their failure code";
  out << "\n";
  for (const SliceLevel& s : table.slice)
    out << "  at " << s.variable << " = " << Exact(s.level) << " (" << SourceText(s.source) << ": "
        << s.how << ")\n";
  out << "\n";
  std::vector<std::string> header = {table.y + " \\ " + table.x};
  for (double x : table.x_values) header.push_back(Number(x));
  PrintedTable text(header);
  for (size_t j = 0; j < table.y_values.size(); ++j) {
    std::vector<std::string> row = {Number(table.y_values[j])};
    for (const TradeCell& cell : table.cells[j]) row.push_back(cell.Text());
    text.Add(row);
  }
  out << text.Format();
  return out.str();
}

std::string FormatTradeCsv(const TradeTable& table) {
  // Tidy: one record per case of the grid, y then x ascending. The metric column
  // holds numbers only; a failed case's is empty and its code is in failure_code.
  std::ostringstream out;
  report::CsvWriter csv(out);
  csv.Text(table.y).Text(table.x);
  for (const SliceLevel& s : table.slice) csv.Text(s.variable);
  csv.Text(table.metric).Text("status").Text("failure_code");
  csv.EndRecord();
  for (size_t j = 0; j < table.y_values.size(); ++j) {
    for (size_t i = 0; i < table.x_values.size(); ++i) {
      const TradeCell& cell = table.cells[j][i];
      if (cell.state == TradeCell::State::kEmpty) continue;
      csv.Number(table.y_values[j]).Number(table.x_values[i]);
      for (const SliceLevel& s : table.slice) csv.Number(s.level);
      if (cell.state == TradeCell::State::kValue)
        csv.Number(cell.value);
      else
        csv.Empty();
      csv.Text(cell.state == TradeCell::State::kFailed    ? "failed"
               : cell.state == TradeCell::State::kPending ? "pending"
                                                          : "converged");
      csv.Text(cell.state == TradeCell::State::kFailed ? cell.failure_code : "");
      csv.EndRecord();
    }
  }
  return out.str();
}

std::string FormatTradeJson(const TradeTable& table) {
  using json = nlohmann::ordered_json;
  json doc = {{"study", table.study},
              {"metric", table.metric},
              {"x", {{"variable", table.x}, {"values", table.x_values}}},
              {"y", {{"variable", table.y}, {"values", table.y_values}}},
              {"cells", json::array()}};
  if (!table.slice.empty()) {
    json at = json::array();
    for (const SliceLevel& s : table.slice) {
      at.push_back({{"variable", s.variable},
                    {"value", s.level},
                    {"source", SourceText(s.source)},
                    {"how", s.how}});
    }
    doc["at"] = at;
  }
  for (const auto& row : table.cells) {
    json cells = json::array();
    for (const TradeCell& cell : row) {
      switch (cell.state) {
        case TradeCell::State::kValue:
          cells.push_back(cell.value);
          break;
        case TradeCell::State::kFailed:
          cells.push_back({{"status", "failed"}, {"failure_code", cell.failure_code}});
          break;
        case TradeCell::State::kPending:
          cells.push_back({{"status", "pending"}});
          break;
        case TradeCell::State::kMissing:
          cells.push_back({{"status", "converged"}, {"value", nullptr}});
          break;
        case TradeCell::State::kEmpty:
          cells.push_back(nullptr);
          break;
      }
    }
    doc["cells"].push_back(cells);
  }
  return doc.dump(2) + "\n";
}

}  // namespace sssp::sweep
