// What the analysis tables are printed with: a plain-text table for a
// terminal (left-aligned columns two spaces apart, a header and a rule), the
// --metric filter, and a measure that may be missing, as text and as JSON. (Not to be
// confused with engine/model/text_table.h, a CSV file read into memory.)
#pragma once

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace sssp::sweep {

/// Whether `name` passes a --metric filter (`names` empty: every name does).
inline bool Shown(const std::vector<std::string>& names, const std::string& name) {
  return names.empty() || std::find(names.begin(), names.end(), name) != names.end();
}

/// A computed measure: nothing where the arithmetic gave NaN or an infinity
/// (a correlation of a constant, a margin of a failed case).
inline std::optional<double> FiniteMeasure(double value) {
  return std::isfinite(value) ? std::optional<double>(value) : std::nullopt;
}

/// A measure (or any value a database may hold as NULL) as JSON: its value,
/// or null where it could not be computed or is not stored.
template <typename Value>
nlohmann::ordered_json JsonMeasure(const std::optional<Value>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

/// A table printed for a terminal: the header, a rule of dashes, then the
/// rows, each column as wide as its widest cell.
class PrintedTable {
 public:
  explicit PrintedTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void Add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  size_t rows() const { return rows_.size(); }

  std::string Format() const {
    std::vector<size_t> width(header_.size(), 0);
    auto measure = [&](const std::vector<std::string>& row) {
      for (size_t i = 0; i < row.size() && i < width.size(); ++i)
        width[i] = std::max(width[i], row[i].size());
    };
    measure(header_);
    for (const auto& row : rows_) measure(row);
    std::string out;
    auto line = [&](const std::vector<std::string>& row) {
      std::string text;
      for (size_t i = 0; i < width.size(); ++i) {
        const std::string cell = i < row.size() ? row[i] : "";
        text += cell;
        if (i + 1 < width.size()) text += std::string(width[i] - cell.size() + 2, ' ');
      }
      while (!text.empty() && text.back() == ' ') text.pop_back();
      out += text + '\n';
    };
    line(header_);
    std::vector<std::string> rule;
    for (size_t w : width) rule.push_back(std::string(w, '-'));
    line(rule);
    for (const auto& row : rows_) line(row);
    return out;
  }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace sssp::sweep
