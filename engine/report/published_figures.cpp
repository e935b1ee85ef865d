#include "engine/report/published_figures.h"

#include <cmath>
#include <cstdio>
#include <iterator>
#include <stdexcept>

#include "engine/input/diagnostics.h"
#include "engine/model/text_table.h"
#include "engine/synthesis/summary_metrics.h"

namespace sssp::report {
namespace {

// "3500000" -> "3,500,000"; values below 100 keep three decimals.
std::string Grouped(double v) {
  char buffer[64];
  if (std::abs(v) < 100.0) {
    std::snprintf(buffer, sizeof buffer, "%.3f", v);
    return buffer;
  }
  std::snprintf(buffer, sizeof buffer, "%.0f", std::abs(v));
  std::string digits(buffer), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return (v < 0 ? "-" : "") + out;
}

bool KnownMetric(const std::string& name) {
  for (const auto& m : synthesis::SummaryMetrics(synthesis::SynthesisResult{})) {
    if (m.name == name) return true;
  }
  return false;
}

}  // namespace

const char* FigureRoleName(FigureRole role) {
  switch (role) {
    case FigureRole::kAnchor:
      return "anchor";
    case FigureRole::kComparison:
      return "comparison";
    case FigureRole::kInput:
      return "input";
  }
  return "unknown";
}

std::vector<PublishedFigure> ParsePublishedFigures(std::string_view csv, std::string_view file) {
  // Every fault is the user's table's: an InputError with the file, the
  // line, the column and the column's name as the parameter.
  auto error = [&](int line, int column, const std::string& parameter, const std::string& what) {
    return input::InputError({input::Diagnostic{input::Severity::kError,
                                                {std::string(file), line, column},
                                                parameter,
                                                what}});
  };
  model::TextTable table;
  try {
    table = model::ParseCsv(csv, file);
  } catch (const model::CsvError& e) {
    throw error(e.line(), 0, "", e.detail());
  }
  static constexpr const char* kColumns[] = {"design", "quantity", "metric", "value", "unit",
                                             "role",   "tolerance", "source", "url", "quote"};
  int column[std::size(kColumns)];
  for (size_t c = 0; c < std::size(kColumns); ++c) {
    column[c] = table.FindColumn(kColumns[c]);
    if (column[c] < 0) throw error(1, 0, kColumns[c], "the header has no such column");
  }
  std::vector<PublishedFigure> figures;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<std::string>& cells = table.rows[r];
    const int line = table.row_lines[r];
    auto cell = [&](int c) -> const std::string& { return cells[static_cast<size_t>(column[c])]; };
    auto fail = [&](int c, const std::string& what) {
      throw error(line, column[c] + 1, kColumns[c], what);
    };
    auto number = [&](int c) {
      size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(cell(c), &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cell(c).size() || !std::isfinite(v)) {
        fail(c, "'" + cell(c) + "' is not a finite number");
      }
      return v;
    };
    PublishedFigure f;
    f.line = line;
    f.design = cell(0);
    f.quantity = cell(1);
    f.metric = cell(2);
    if (f.design.empty() || f.quantity.empty()) fail(f.design.empty() ? 0 : 1, "empty");
    if (!KnownMetric(f.metric)) fail(2, "'" + f.metric + "' is not a summary metric");
    f.value = number(3);
    f.unit = cell(4);
    const std::string& role = cell(5);
    if (role == "anchor") {
      f.role = FigureRole::kAnchor;
    } else if (role == "comparison") {
      f.role = FigureRole::kComparison;
    } else if (role == "input") {
      f.role = FigureRole::kInput;
    } else {
      fail(5, "'" + role + "' is not anchor, comparison or input");
    }
    if (f.role == FigureRole::kAnchor) {
      f.tolerance = number(6);
      if (!(f.tolerance > 0.0 && f.tolerance < 1.0)) fail(6, "an anchor needs 0 < tolerance < 1");
    } else if (!cell(6).empty()) {
      fail(6, "only an anchor row has a tolerance");
    }
    f.source = cell(7);
    f.url = cell(8);
    f.quote = cell(9);
    if (f.source.empty()) fail(7, "every figure names its source");
    if (f.url.rfind("https://", 0) != 0 && f.url.rfind("http://", 0) != 0) {
      fail(8, "every figure gives the URL it was read from");
    }
    if (f.quote.empty()) fail(9, "every figure quotes its source");
    figures.push_back(std::move(f));
  }
  return figures;
}

bool FigureComparison::held() const {
  return figure.role != FigureRole::kAnchor || std::abs(difference) <= figure.tolerance;
}

std::vector<FigureComparison> CompareWithPublished(const synthesis::SynthesisResult& result,
                                                   const std::vector<PublishedFigure>& figures) {
  const std::vector<synthesis::Metric> metrics = synthesis::SummaryMetrics(result);
  std::vector<FigureComparison> out;
  for (const PublishedFigure& f : figures) {
    FigureComparison c;
    c.figure = f;
    for (const auto& m : metrics) {
      if (m.name == f.metric) c.model = m.value;
    }
    c.difference = f.value != 0.0 ? c.model / f.value - 1.0 : 0.0;
    out.push_back(std::move(c));
  }
  return out;
}

std::string FormatFigureComparison(const std::vector<FigureComparison>& comparisons) {
  std::string out =
      "| design | quantity | published | ours | difference | role | source |\n"
      "|---|---|---:|---:|---:|---|---|\n";
  for (const FigureComparison& c : comparisons) {
    char difference[32];
    std::snprintf(difference, sizeof difference, "%+.1f %%", 100.0 * c.difference);
    const PublishedFigure& f = c.figure;
    std::string role = FigureRoleName(f.role);
    if (f.role == FigureRole::kAnchor) {
      char held[64];
      std::snprintf(held, sizeof held, " (within %.0f %%: %s)", 100.0 * f.tolerance,
                    c.held() ? "held" : "NOT held");
      role += held;
    }
    out += "| " + f.design + " | " + f.quantity + " | " + Grouped(f.value) + " " + f.unit + " | " +
           Grouped(c.model) + " " + f.unit + " | " + difference + " | " + role + " | " + f.source +
           " |\n";
  }
  return out;
}

}  // namespace sssp::report
