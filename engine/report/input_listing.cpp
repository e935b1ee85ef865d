#include "engine/report/input_listing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "engine/model/parameter_registry.h"

namespace sssp::report {
namespace {

std::string G(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%13.6g", v);
  return buf;
}

bool IsAtmosphere(const model::ParameterSpec& spec) {
  return spec.name == "ALT" || spec.name == "PRS" || spec.name == "VLS";
}

}  // namespace

InputPrintParts InputPrintFor(double YOUT, bool first_case) {
  // Table 4-1a: (tables first, tables later, atmosphere first, atmosphere later).
  static constexpr bool kTable[6][4] = {{true, true, true, true},     {true, true, true, false},
                                        {true, false, true, false},   {true, true, false, false},
                                        {false, false, false, false}, {true, false, false, false}};
  int row = static_cast<int>(std::lround(YOUT));
  if (row < 0 || row > 5) row = 0;
  return {kTable[row][first_case ? 0 : 1], kTable[row][first_case ? 2 : 3]};
}

std::string FormatTrajectoryInput(const model::ParameterSet& data1, const InputPrintParts& parts) {
  const auto& registry = model::ParameterRegistry::Get();
  const auto specs = registry.Parameters(model::Block::kData1);
  std::string out;
  auto line = [&out](const std::string& text) { out += text + "\n"; };
  if (parts.tables) {
    line("1$DATA1 INPUT: INITIAL CONDITIONS AND CONSTANTS");
    std::string row;
    int in_row = 0;
    for (const auto& spec : specs) {
      if (!spec.is_scalar() || spec.use == model::Use::kInternal) continue;
      char cell[48];
      std::snprintf(cell, sizeof cell, " %-7.*s=%s", static_cast<int>(spec.name.size()),
                    spec.name.data(), G(data1.Get(spec, 0)).c_str());
      row += cell;
      if (++in_row == 4) {
        line(row);
        row.clear();
        in_row = 0;
      }
    }
    if (!row.empty()) line(row);
    const int sections = std::clamp(static_cast<int>(std::lround(data1.Get("SEC"))), 1, 15);
    for (const auto& [letter, title, columns] :
         {std::tuple{"K", "SIMULATION SECTION DATA (K = section)", sections},
          std::tuple{"M", "GENERAL ITERATION BLOCK DATA (M = block)", 4}}) {
      line("0" + std::string(title));
      std::string header = "        ";
      for (int k = 1; k <= columns; ++k) {
        char cell[16];
        std::snprintf(cell, sizeof cell, "%13d", k);
        header += cell;
      }
      line(header);
      for (const auto& spec : specs) {
        if (spec.rank() != 1 || spec.subscripts != letter || IsAtmosphere(spec)) continue;
        char name[16];
        std::snprintf(name, sizeof name, " %-7.*s", static_cast<int>(spec.name.size()),
                      spec.name.data());
        std::string text = name;
        for (int k = 0; k < std::min(columns, spec.extents[0]); ++k) text += G(data1.Get(spec, k));
        line(text);
      }
    }
    line("0OTHER INPUT TABLES (elements that differ from their compiled values)");
    for (const auto& spec : specs) {
      const bool sectioned = spec.rank() == 1 && (spec.subscripts == "K" || spec.subscripts == "M");
      if (spec.is_scalar() || sectioned || IsAtmosphere(spec)) continue;
      std::string text;
      int in_row = 0;
      for (int i = 0; i < spec.element_count(); ++i) {
        if (data1.IsDefault(spec, i)) continue;
        char cell[48];
        std::snprintf(cell, sizeof cell, " %-12s=%s", spec.ElementName(i).c_str(),
                      G(data1.Get(spec, i)).c_str());
        text += cell;
        if (++in_row == 3) {
          line(text);
          text.clear();
          in_row = 0;
        }
      }
      if (!text.empty()) line(text);
    }
  }
  if (parts.atmosphere) {
    const int points = std::clamp(static_cast<int>(std::lround(data1.Get("XKA0"))), 0, 200);
    line("0ATMOSPHERE TABLE (" + std::to_string(points) + " points)");
    line("          ALT (FT)     PRS (PSIA)     VLS (FT/S)");
    for (int i = 1; i <= points; ++i) {
      line(" " + G(data1.Get("ALT", {i})) + "  " + G(data1.Get("PRS", {i})) + "  " +
           G(data1.Get("VLS", {i})));
    }
  }
  return out;
}

namespace {

// One value of a NAMELIST write, 25 columns: |x| in [0.1, 1e17) (or zero) as
// an F field of 17 significant digits right-aligned in 20 and 5 blanks where
// an exponent would stand, otherwise an E field with a 3-digit exponent.
std::string NamelistReal(double x) {
  char digits[64];
  const double a = std::fabs(x);
  if (x == 0.0 || (a >= 0.1 && a < 1e17)) {
    const int exponent = x == 0.0 ? 0 : static_cast<int>(std::floor(std::log10(a)));
    std::snprintf(digits, sizeof digits, "%.*f", std::max(0, 16 - exponent), x);
    char field[96];
    std::snprintf(field, sizeof field, "%20s     ", digits);
    return field;
  }
  std::snprintf(digits, sizeof digits, "%.16E", x);
  std::string text = digits;
  const size_t e = text.find('E');
  std::string mantissa = text.substr(0, e + 2);  // through the exponent's sign
  std::string power = text.substr(e + 2);
  while (power.size() < 3) power.insert(power.begin(), '0');
  char field[96];
  std::snprintf(field, sizeof field, "%25s", (mantissa + power).c_str());
  return field;
}

std::string NamelistInteger(double x) {
  char field[64];
  std::snprintf(field, sizeof field, "%-20lld", static_cast<long long>(std::llround(x)));
  return field;
}

std::string LeftTrimmed(const std::string& s) {
  const size_t first = s.find_first_not_of(' ');
  return first == std::string::npos ? std::string() : s.substr(first);
}

std::string FormatNamelist(const model::ParameterSet& set, const char* group,
                           const std::vector<std::string>& skip,
                           const std::vector<std::string>& integers) {
  constexpr size_t kLineWidth = 130;
  std::string out = std::string("&") + group + "\n";
  for (const model::ParameterSpec& spec : model::ParameterRegistry::Get().Parameters(set.block())) {
    if (spec.use == model::Use::kInternal) continue;
    if (std::find(skip.begin(), skip.end(), spec.name) != skip.end()) continue;
    const bool integer = std::find(integers.begin(), integers.end(), spec.name) != integers.end();
    const auto values = set.Values(spec);
    std::vector<std::string> items;
    for (size_t i = 0; i < values.size();) {
      size_t run = 1;
      while (i + run < values.size() && values[i + run] == values[i]) ++run;
      const std::string field = integer ? NamelistInteger(values[i]) : NamelistReal(values[i]);
      if (run > 1) {
        std::string item = " " + std::to_string(run) + "*" + LeftTrimmed(field);
        const size_t width = field.size() + std::to_string(run).size() + 2;
        if (item.size() < width) item.append(width - item.size(), ' ');
        items.push_back(item);
      } else {
        items.push_back(field);
      }
      i += run;
    }
    std::string line = " " + std::string(spec.name) + "=";
    for (const std::string& item : items) {
      if (line.size() + item.size() + 1 > kLineWidth && line.size() > spec.name.size() + 2) {
        out += line + "\n";
        line = " ";
      }
      line += item + ",";
    }
    out += line + "\n";
  }
  return out + " /\n";
}

}  // namespace

std::string FormatStageInput(const model::ParameterSet& stage) {
  return FormatNamelist(stage, "PRNTX", {"DEF"}, {"ITPS", "NLISTO", "NWL"});
}

std::string FormatSynthesisInput(const model::ParameterSet& data2) {
  return FormatNamelist(data2, "DATA2", {}, {});
}

}  // namespace sssp::report
