#include "engine/model/text_table.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace sssp::model {

int TextTable::FindColumn(std::string_view name) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

int TextTable::Column(std::string_view name) const {
  const int column = FindColumn(name);
  if (column < 0) throw std::runtime_error("table has no column '" + std::string(name) + "'");
  return column;
}

CsvError::CsvError(std::string_view source, int line, std::string detail)
    : std::runtime_error(std::string(source) + ":" + std::to_string(line) + ": " + detail),
      line_(line),
      detail_(std::move(detail)) {}

TextTable ParseCsv(std::string_view text, std::string_view source) {
  TextTable table;
  const auto lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  table.rows.reserve(lines);
  table.row_lines.reserve(lines);
  size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    ++line;
    const int row_line = line;
    std::vector<std::string> cells;
    cells.reserve(table.header.empty() ? 16 : table.header.size());
    std::string cell;
    bool quoted = false;
    bool any = false;
    for (; pos < text.size(); ++pos) {
      char c = text[pos];
      if (quoted) {
        if (c == '"') {
          if (pos + 1 < text.size() && text[pos + 1] == '"') {
            cell += '"';
            ++pos;
          } else {
            quoted = false;
          }
        } else {
          const size_t end = text.find('"', pos);
          const size_t stop = end == std::string_view::npos ? text.size() : end;
          const std::string_view run = text.substr(pos, stop - pos);
          for (char r : run) line += r == '\n' ? 1 : 0;
          cell += run;
          pos = stop - 1;
        }
        continue;
      }
      if (c != '"' && c != ',' && c != '\n' && c != '\r') {
        // A run of plain characters is appended at once (the tables are
        // read at every start, so this loop is the program's start-up).
        size_t stop = pos + 1;
        while (stop < text.size() && text[stop] != ',' && text[stop] != '\n' &&
               text[stop] != '\r' && text[stop] != '"')
          ++stop;
        cell.append(text.data() + pos, stop - pos);
        pos = stop - 1;
        any = true;
      } else if (c == '"') {
        quoted = true;
        any = true;
      } else if (c == ',') {
        cells.push_back(std::move(cell));
        cell.clear();
        any = true;
      } else if (c == '\n') {
        ++pos;
        break;
      }
    }
    if (quoted) {
      throw CsvError(source, line, "unterminated quoted field");
    }
    if (!any) continue;
    cells.push_back(std::move(cell));
    if (!cells.empty() && !cells[0].empty() && cells[0][0] == '#') continue;
    if (table.header.empty()) {
      table.header = std::move(cells);
      continue;
    }
    if (cells.size() != table.header.size()) {
      throw CsvError(source, row_line,
                     std::to_string(cells.size()) + " cells, header has " +
                     std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(cells));
    table.row_lines.push_back(row_line);
  }
  return table;
}

}  // namespace sssp::model
