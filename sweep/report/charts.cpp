#include "sweep/report/charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include "sweep/report/label_placement.h"

namespace sssp::sweep {
namespace {

constexpr const char* kConverged = "converged";
// Outcome colours: converged in grey, failures in a categorical scheme.
const std::vector<std::string> kFailureColours = {"#d62728", "#ff7f0e", "#9467bd", "#8c564b",
                                                  "#e377c2", "#bcbd22", "#17becf", "#1f77b4"};
constexpr const char* kConstantA = "#1f4e9c";  // lines of constant a: dark blue
constexpr const char* kConstantB = "#c0392b";  // lines of constant b: dark red

// Name suffix -> unit, longest first where one ends another.
const std::vector<std::pair<std::string, std::string>> kUnitSuffixes = {
    {"_lb_s", "lb/s"}, {"_ft3", "ft³"},   {"_ft2", "ft²"},   {"_fps", "ft/s"},
    {"_psf", "psf"},   {"_psia", "psia"}, {"_nmi", "n.mi."}, {"_deg", "deg"},
    {"_lb", "lb"},     {"_ft", "ft"},     {"_s", "s"}};
// Words that read better spelled out or capitalised in a label.
const std::map<std::string, std::string> kWords = {
    {"glow", "GLOW"}, {"tw", "T/W"},     {"isp", "Isp"},    {"vac", "vacuum"}, {"q", "q"},
    {"fpr", "FPR"},   {"gis1", "GIS 1"}, {"gis2", "GIS 2"}, {"rhs", "RHS"}};

std::string Number(double value) {
  char text[32];
  if (std::abs(value) >= 1e4 && std::abs(value) < 1e9 && value == std::round(value)) {
    std::snprintf(text, sizeof text, "%.0f", value);
  } else {
    std::snprintf(text, sizeof text, "%.4g", value);
  }
  return text;
}

// Thousands separators for large round values, else 4 significant digits.
std::string CellLabel(double value) {
  if (std::abs(value) < 1e4) return Number(value);
  const long long n = std::llround(value);
  std::string digits = std::to_string(std::llabs(n));
  for (int k = static_cast<int>(digits.size()) - 3; k > 0; k -= 3) digits.insert(k, ",");
  return (n < 0 ? "-" : "") + digits;
}

// "orbiter vacuum Isp (s)" at 440 -> "orbiter vacuum Isp = 440 s"; a
// dimensionless "(-)" drops its unit.
std::string LevelLabel(const std::string& axis_label, double value) {
  const size_t open = axis_label.rfind(" (");
  if (open == std::string::npos || axis_label.back() != ')')
    return axis_label + " = " + Number(value);
  const std::string unit = axis_label.substr(open + 2, axis_label.size() - open - 3);
  return axis_label.substr(0, open) + " = " + Number(value) + (unit == "-" ? "" : " " + unit);
}

Json OutcomeScale(const std::vector<std::string>& outcomes) {
  Json domain = Json::array({kConverged});
  Json range = Json::array({"#c7c7c7"});
  size_t k = 0;
  for (const std::string& o : outcomes) {
    if (o == kConverged) continue;
    domain.push_back(o);
    range.push_back(kFailureColours[k++ % kFailureColours.size()]);
  }
  return {{"domain", domain}, {"range", range}};
}

std::vector<std::string> Outcomes(const std::vector<PlotPoint>& points) {
  std::set<std::string> seen;
  for (const PlotPoint& p : points) seen.insert(p.outcome);
  return {seen.begin(), seen.end()};
}

// Designs shaded by the constraints: feasible green, infeasible grey-blue,
// failed red; "converged" (no constraints given) blue.
const std::vector<std::pair<std::string, std::string>> kFeasibilityColours = {
    {"feasible", "#2ca02c"},
    {"infeasible", "#9fb3c8"},
    {"converged", "#1f4e9c"},
    {"failed", "#d62728"}};

// The colour by design group. With `drawn` given, the scale (and so the
// legend) holds only those groups, in the order above.
Json FeasibilityColour(const std::string& title = "design",
                       const std::optional<std::set<std::string>>& drawn = std::nullopt) {
  Json domain = Json::array(), range = Json::array();
  for (const auto& [group, colour] : kFeasibilityColours) {
    if (drawn && !drawn->count(group)) continue;
    domain.push_back(group);
    range.push_back(colour);
  }
  return {{"field", "group"},
          {"type", "nominal"},
          {"title", title},
          {"scale", {{"domain", domain}, {"range", range}}}};
}

Json Base(const std::string& title) {
  return {{"title", {{"text", title}, {"anchor", "start"}, {"fontSize", 14}}},
          {"config",
           {{"axis", {{"labelFontSize", 11}, {"titleFontSize", 12}}},
            {"legend", {{"labelFontSize", 11}, {"titleFontSize", 12}}},
            {"view", {{"stroke", "#ddd"}}}}}};
}

// A corner of a carpet cell: its place on the page and each constraint's margin.
struct CarpetVertex {
  double x = 0.0, y = 0.0;
  std::vector<double> margins;
};

CarpetVertex Between(const CarpetVertex& p, const CarpetVertex& q, double t) {
  CarpetVertex r{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), {}};
  for (size_t c = 0; c < p.margins.size(); ++c)
    r.margins.push_back(p.margins[c] + t * (q.margins[c] - p.margins[c]));
  return r;
}

// Sutherland-Hodgman: the part of a convex polygon where constraint c's
// margin, linear along each edge, is at least zero.
std::vector<CarpetVertex> ClipToMet(const std::vector<CarpetVertex>& polygon, size_t c) {
  std::vector<CarpetVertex> out;
  for (size_t k = 0; k < polygon.size(); ++k) {
    const CarpetVertex& p = polygon[k];
    const CarpetVertex& q = polygon[(k + 1) % polygon.size()];
    const bool p_in = p.margins[c] >= 0, q_in = q.margins[c] >= 0;
    if (p_in) out.push_back(p);
    if (p_in != q_in) out.push_back(Between(p, q, p.margins[c] / (p.margins[c] - q.margins[c])));
  }
  return out;
}

// The shaded feasible part of each carpet cell as area rows (a convex
// polygon as its lower and upper edges at each vertex's abscissa), and each
// constraint's contour as segments through the cells.
template <typename Abscissa>
std::pair<Json, Json> CarpetFeasibility(const GridData& g, const CarpetConstraints& constraints,
                                        const Abscissa& abscissa) {
  Json shade = Json::array(), contours = Json::array();
  const size_t nc = constraints.texts.size();
  int cell_id = 0;
  for (size_t i = 0; i + 1 < g.a.size(); ++i) {
    for (size_t j = 0; j + 1 < g.b.size(); ++j) {
      const std::pair<size_t, size_t> corners[4] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
      std::vector<CarpetVertex> polygon;
      bool whole = true;
      for (const auto& [ci, cj] : corners) {
        if (!g.m[ci][cj]) whole = false;
        CarpetVertex v{abscissa(ci, cj), g.m[ci][cj].value_or(0.0), {}};
        for (size_t c = 0; c < nc; ++c) {
          const double margin = constraints.margins[c][ci][cj];
          if (!std::isfinite(margin)) whole = false;
          v.margins.push_back(margin);
        }
        polygon.push_back(std::move(v));
      }
      if (!whole) continue;  // a failed corner: no shading, no contour across it
      for (size_t c = 0; c < nc; ++c) {
        std::vector<CarpetVertex> crossings;
        for (size_t k = 0; k < 4; ++k) {
          const CarpetVertex& p = polygon[k];
          const CarpetVertex& q = polygon[(k + 1) % 4];
          if ((p.margins[c] >= 0) != (q.margins[c] >= 0))
            crossings.push_back(Between(p, q, p.margins[c] / (p.margins[c] - q.margins[c])));
        }
        if (crossings.size() == 2) {
          contours.push_back({{"x", crossings[0].x},
                              {"y", crossings[0].y},
                              {"x2", crossings[1].x},
                              {"y2", crossings[1].y},
                              {"constraint", constraints.texts[c]}});
        }
      }
      std::vector<CarpetVertex> met = polygon;
      for (size_t c = 0; c < nc && met.size() >= 3; ++c) met = ClipToMet(met, c);
      if (met.size() < 3) continue;
      std::vector<double> xs;
      for (const CarpetVertex& v : met) xs.push_back(v.x);
      std::sort(xs.begin(), xs.end());
      for (double x : xs) {
        double lo = INFINITY, hi = -INFINITY;
        for (size_t k = 0; k < met.size(); ++k) {
          const CarpetVertex& p = met[k];
          const CarpetVertex& q = met[(k + 1) % met.size()];
          const double x0 = std::min(p.x, q.x), x1 = std::max(p.x, q.x);
          if (x < x0 - 1e-12 || x > x1 + 1e-12) continue;
          const double y = x1 - x0 < 1e-12 ? p.y : p.y + (q.y - p.y) * (x - p.x) / (q.x - p.x);
          const double y_other = x1 - x0 < 1e-12 ? q.y : y;
          lo = std::min({lo, y, y_other});
          hi = std::max({hi, y, y_other});
        }
        if (lo <= hi) shade.push_back({{"cell", cell_id}, {"x", x}, {"lo", lo}, {"hi", hi}});
      }
      ++cell_id;
    }
  }
  return {shade, contours};
}

}  // namespace

std::string AxisLabel(const std::string& name, const std::string& unit) {
  std::string stem = name, found;
  for (const auto& [suffix, u] : kUnitSuffixes) {
    if (stem.size() > suffix.size() &&
        stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) {
      stem.resize(stem.size() - suffix.size());
      found = u;
      break;
    }
  }
  if (!unit.empty()) found = unit;
  if (found.empty()) found = name.find('.') != std::string::npos ? "as input" : "-";
  if (name.find('.') != std::string::npos) return name + " (" + found + ")";  // a manual parameter
  std::string label;
  size_t start = 0;
  while (start <= stem.size()) {
    size_t end = stem.find('_', start);
    if (end == std::string::npos) end = stem.size();
    const std::string word = stem.substr(start, end - start);
    auto it = kWords.find(word);
    if (!label.empty()) label += ' ';
    label += it == kWords.end() ? word : it->second;
    start = end + 1;
  }
  return label + " (" + found + ")";
}

std::vector<Bin> MakeBins(const std::vector<double>& values, int bins) {
  std::vector<Bin> out;
  if (values.empty()) return out;
  const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  const double lo = *lo_it, hi = *hi_it;
  const bool integers =
      std::all_of(values.begin(), values.end(), [](double v) { return v == std::round(v); });
  if (integers) {
    // Integer quantities (passes, trajectories, RHS evaluations) get bins of
    // a whole number of integers, each centred on its integers: a bin never
    // splits an integer, and one value is one bar on its own integer.
    const double span = hi - lo + 1.0;
    const double width = std::max(1.0, std::ceil(span / bins));
    const auto count = static_cast<size_t>(std::ceil(span / width));
    for (size_t k = 0; k < count; ++k)
      out.push_back({lo - 0.5 + k * width, lo - 0.5 + (k + 1) * width, 0});
    for (double v : values) ++out[std::min(count - 1, static_cast<size_t>((v - lo) / width))].count;
    return out;
  }
  const double width = hi > lo ? (hi - lo) / bins : 1.0;
  for (int k = 0; k < bins; ++k) out.push_back({lo + k * width, lo + (k + 1) * width, 0});
  for (double v : values) {
    const int k = std::clamp(static_cast<int>((v - lo) / width), 0, bins - 1);
    ++out[k].count;
  }
  return out;
}

Json HistogramSpec(const std::string& title, const std::string& x_label,
                   const std::vector<Bin>& bins) {
  Json values = Json::array();
  for (const Bin& b : bins)
    values.push_back({{"low", b.low}, {"high", b.high}, {"cases", b.count}});
  Json spec = Base(title);
  spec["width"] = 260;
  spec["height"] = 160;
  spec["data"] = {{"values", values}};
  // An empty bin draws nothing (a zero-height bar is no bar); its count
  // stays in the data for the tooltip of its neighbours' range.
  spec["transform"] = Json::array({{{"filter", "datum.cases > 0"}}});
  spec["mark"] = {{"type", "bar"}, {"color", "#4c78a8"}, {"binSpacing", 1}};
  spec["encoding"] = {{"x",
                       {{"field", "low"},
                        {"type", "quantitative"},
                        {"title", x_label},
                        {"scale", {{"zero", false}}}}},
                      {"x2", {{"field", "high"}}},
                      // y2 at zero: with x and x2 both given, a bar without y2 is a ranged
                      // bar along x, drawn as a thin dash at the height of its count.
                      {"y",
                       {{"field", "cases"},
                        {"type", "quantitative"},
                        {"title", "cases"},
                        {"scale", {{"zero", true}}}}},
                      {"y2", {{"datum", 0}}},
                      {"tooltip", Json::array({{{"field", "low"}, {"title", "from"}},
                                               {{"field", "high"}, {"title", "to"}},
                                               {{"field", "cases"}}})}};
  return spec;
}

Json LinePlotSpec(const std::string& title, const std::string& x_label, const std::string& y_label,
                  const std::vector<PlotPoint>& points) {
  Json ok = Json::array(), failed = Json::array();
  double y_min = 0.0;
  bool any = false;
  for (const PlotPoint& p : points) {
    if (p.y) {
      y_min = any ? std::min(y_min, *p.y) : *p.y;
      any = true;
    }
  }
  for (const PlotPoint& p : points) {
    if (p.y && p.outcome == kConverged) {
      ok.push_back({{"x", p.x[0]}, {"y", *p.y}, {"case", p.case_index}});
    } else {
      failed.push_back(
          {{"x", p.x[0]}, {"y", y_min}, {"outcome", p.outcome}, {"case", p.case_index}});
    }
  }
  Json spec = Base(title);
  spec["width"] = 420;
  spec["height"] = 260;
  const Json x = {
      {"field", "x"}, {"type", "quantitative"}, {"title", x_label}, {"scale", {{"zero", false}}}};
  const Json y = {
      {"field", "y"}, {"type", "quantitative"}, {"title", y_label}, {"scale", {{"zero", false}}}};
  Json layers = Json::array();
  layers.push_back({{"data", {{"values", ok}}},
                    {"mark", {{"type", "line"}, {"point", true}, {"color", kConstantA}}},
                    {"encoding",
                     {{"x", x},
                      {"y", y},
                      {"tooltip", Json::array({{{"field", "case"}},
                                               {{"field", "x"}, {"title", x_label}},
                                               {{"field", "y"}, {"title", y_label}}})}}}});
  if (!failed.empty()) {
    std::vector<std::string> outcomes = Outcomes(points);
    layers.push_back(
        {{"data", {{"values", failed}}},
         {"mark", {{"type", "point"}, {"shape", "cross"}, {"size", 120}, {"filled", true}}},
         {"encoding",
          {{"x", x},
           {"y", y},
           {"color",
            {{"field", "outcome"},
             {"type", "nominal"},
             {"title", "failed (on the lower edge)"},
             {"scale", OutcomeScale(outcomes)}}},
           {"tooltip", Json::array({{{"field", "case"}},
                                    {{"field", "outcome"}},
                                    {{"field", "x"}, {"title", x_label}}})}}}});
  }
  spec["layer"] = layers;
  return spec;
}

namespace {

// The cheater abscissa: a moves a node right by up to 1, b by up to K; K
// below 1 keeps the two families at distinct slants.
constexpr double kCarpetShear = 0.6;
struct CarpetAbscissa {
  size_t na = 0, nb = 0;
  double operator()(size_t i, size_t j) const {
    return (na > 1 ? static_cast<double>(i) / (na - 1) : 0.0) +
           kCarpetShear * (nb > 1 ? static_cast<double>(j) / (nb - 1) : 0.0);
  }
};

// A labelled end of a line: its end node, the node next to it on the line
// (none on a line of one node) and the level the line holds.
struct LineEnd {
  double x = 0.0, y = 0.0;
  std::optional<std::pair<double, double>> before;
  double value = 0.0;
};
// Both ends of a line: its first node and its last.
struct LineEnds {
  LineEnd first, last;
};
// The carpet's data: the line vertices of both families, the nodes and the
// ends of each line, where its label goes.
struct CarpetMarks {
  Json lines = Json::array(), nodes = Json::array();
  std::vector<LineEnds> a_ends, b_ends;
};

// One line of a family (a fixed, along b; or b fixed, along a), split where
// a node failed, so no line crosses a gap.
void AddCarpetLine(const GridData& g, const CarpetAbscissa& abscissa, const std::string& family,
                   size_t fixed, bool along_b, CarpetMarks& marks) {
  const size_t n = along_b ? abscissa.nb : abscissa.na;
  int segment = 0;
  bool open = false;
  std::vector<std::pair<double, double>> drawn;  // every node of the line, in order
  for (size_t k = 0; k < n; ++k) {
    const size_t i = along_b ? fixed : k, j = along_b ? k : fixed;
    if (!g.m[i][j]) {
      if (open) ++segment;
      open = false;
      continue;
    }
    open = true;
    const std::string id = family + std::to_string(fixed) + "-" + std::to_string(segment);
    marks.lines.push_back(
        {{"x", abscissa(i, j)}, {"y", *g.m[i][j]}, {"line", id}, {"family", family}});
    drawn.push_back({abscissa(i, j), *g.m[i][j]});
  }
  if (drawn.empty()) return;
  // Each end and its neighbour: the direction the line leaves the carpet there.
  const double value = along_b ? g.a[fixed] : g.b[fixed];
  LineEnds ends{{drawn.front().first, drawn.front().second, std::nullopt, value},
                {drawn.back().first, drawn.back().second, std::nullopt, value}};
  if (drawn.size() > 1) {
    ends.first.before = drawn[1];
    ends.last.before = drawn[drawn.size() - 2];
  }
  (along_b ? marks.a_ends : marks.b_ends).push_back(ends);
}

CarpetMarks MakeCarpetMarks(const GridData& g, const CarpetAbscissa& abscissa) {
  CarpetMarks marks;
  for (size_t i = 0; i < abscissa.na; ++i) AddCarpetLine(g, abscissa, "a", i, true, marks);
  for (size_t j = 0; j < abscissa.nb; ++j) AddCarpetLine(g, abscissa, "b", j, false, marks);
  for (size_t i = 0; i < abscissa.na; ++i) {
    for (size_t j = 0; j < abscissa.nb; ++j) {
      if (!g.m[i][j]) continue;
      marks.nodes.push_back({{"x", abscissa(i, j)},
                             {"y", *g.m[i][j]},
                             {"a", g.a[i]},
                             {"b", g.b[j]},
                             {"value", CellLabel(*g.m[i][j])}});
    }
  }
  return marks;
}

const Json& FamilyColour() {
  static const Json colour = {
      {"field", "family"},
      {"type", "nominal"},
      {"legend", nullptr},
      {"scale",
       {{"domain", Json::array({"a", "b"})}, {"range", Json::array({kConstantA, kConstantB})}}}};
  return colour;
}

// The two families' lines and the nodes.
Json CarpetLineLayers(const GridData& g, const CarpetMarks& marks, const Json& x, const Json& y) {
  Json layers = Json::array();
  layers.push_back(
      {{"data", {{"values", marks.lines}}},
       {"mark", {{"type", "line"}, {"strokeWidth", 2}}},
       {"encoding",
        {{"x", x}, {"y", y}, {"detail", {{"field", "line"}}}, {"color", FamilyColour()}}}});
  layers.push_back(
      {{"data", {{"values", marks.nodes}}},
       {"mark", {{"type", "point"}, {"filled", true}, {"size", 30}, {"color", "#222"}}},
       {"encoding",
        {{"x", x},
         {"y", y},
         {"tooltip", Json::array({{{"field", "a"}, {"title", g.a_label}},
                                  {{"field", "b"}, {"title", g.b_label}},
                                  {{"field", "value"}, {"title", g.metric_label}}})}}}});
  return layers;
}

// The feasible shading (under everything) and the dashed contours (over the
// lines) of the constraints, from CarpetFeasibility.
void AddCarpetConstraintLayers(const GridData& g, const Json& shade, const Json& contours,
                               const Json& x, Json& layers) {
  Json shading = {{"data", {{"values", shade}}},
                  {"mark", {{"type", "area"}, {"color", "#2ca02c"}, {"opacity", 0.22}}},
                  {"encoding",
                   {{"x", x},
                    {"y", {{"field", "lo"}, {"type", "quantitative"}, {"title", g.metric_label}}},
                    {"y2", {{"field", "hi"}}},
                    {"detail", {{"field", "cell"}}}}}};
  if (!shade.empty()) layers.insert(layers.begin(), shading);
  if (contours.empty()) return;
  layers.push_back({{"data", {{"values", contours}}},
                    {"mark",
                     {{"type", "rule"},
                      {"strokeDash", Json::array({6, 3})},
                      {"strokeWidth", 2.5},
                      {"color", "#111"}}},
                    {"encoding",
                     {{"x", x},
                      {"y", {{"field", "y"}, {"type", "quantitative"}, {"title", g.metric_label}}},
                      {"x2", {{"field", "x2"}}},
                      {"y2", {{"field", "y2"}}},
                      {"tooltip", {{"field", "constraint"}}}}}});
}

// d3's nice() of a linear domain with 10 ticks, as Vega's "nice": true: the
// y extent the carpet is drawn on, for placing its labels in pixels.
std::pair<double, double> NiceDomain(double lo, double hi) {
  double previous = 0.0;
  for (int pass = 0; pass < 10 && hi > lo; ++pass) {
    const double step = (hi - lo) / 10, power = std::floor(std::log10(step));
    const double error = step / std::pow(10.0, power);
    const double factor = error >= std::sqrt(50.0)   ? 10
                          : error >= std::sqrt(10.0) ? 5
                          : error >= std::sqrt(2.0)  ? 2
                                                     : 1;
    const double increment =
        power >= 0 ? factor * std::pow(10.0, power) : -std::pow(10.0, -power) / factor;
    if (increment == previous) break;
    if (increment > 0) {
      lo = std::floor(lo / increment) * increment;
      hi = std::ceil(hi / increment) * increment;
    } else {
      lo = std::ceil(lo * increment) / increment;
      hi = std::floor(hi * increment) / increment;
    }
    previous = increment;
  }
  return {lo, hi};
}

// The carpet's plot area in pixels (y down) over its x and y domains.
constexpr double kCarpetWidthPx = 640, kCarpetHeightPx = 380;
constexpr double kCarpetXLow = -0.3, kCarpetXHigh = 1.0 + kCarpetShear + 0.55;
struct CarpetFrame {
  double y_low = 0.0, y_high = 1.0;
  PixelPoint At(double x, double y) const {
    return {(x - kCarpetXLow) / (kCarpetXHigh - kCarpetXLow) * kCarpetWidthPx,
            kCarpetHeightPx - (y - y_low) / (y_high - y_low) * kCarpetHeightPx};
  }
};

CarpetFrame MakeCarpetFrame(const CarpetMarks& marks) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Json& p : marks.nodes) {
    lo = std::min(lo, p["y"].get<double>());
    hi = std::max(hi, p["y"].get<double>());
  }
  if (!(hi > lo)) return {lo - 1.0, lo + 1.0};  // one value (or none): any frame will do
  const auto [nice_lo, nice_hi] = NiceDomain(lo, hi);
  return {nice_lo, nice_hi};
}

// Every drawn line of the carpet in pixels: both families and the contours.
std::vector<PixelSegment> CarpetSegments(const CarpetFrame& frame, const CarpetMarks& marks,
                                         const Json& contours) {
  std::vector<PixelSegment> segments;
  for (size_t k = 1; k < marks.lines.size(); ++k) {
    const Json &p = marks.lines[k - 1], &q = marks.lines[k];
    if (p["line"] != q["line"]) continue;
    segments.push_back({frame.At(p["x"], p["y"]), frame.At(q["x"], q["y"])});
  }
  for (const Json& c : contours)
    segments.push_back({frame.At(c["x"], c["y"]), frame.At(c["x2"], c["y2"])});
  return segments;
}

// A label datum: anchored at the data point (x, y) and drawn centred on
// `box`, dx and dy being the pixels from the point to the box's centre.
Json PlacedLabel(const CarpetFrame& frame, double x, double y, const LabelBox& box,
                 const std::string& text, const std::string& family) {
  const PixelPoint anchor = frame.At(x, y), centre = box.Centre();
  return {
      {"x", x},       {"y", y},          {"dx", centre.x - anchor.x}, {"dy", centre.y - anchor.y},
      {"text", text}, {"family", family}};
}

// The labels' font and their gaps: a line's end to its label, a row of
// values to their variable's name.
constexpr double kLabelFontPx = 11, kLabelGapPx = 6, kNameGapPx = 3;

// The direction a line leaves the carpet at its labelled end, in pixels;
// a line of one node leaves along `alone`.
PixelPoint Outward(const CarpetFrame& frame, const LineEnd& end, PixelPoint alone) {
  if (!end.before) return alone;
  const PixelPoint at = frame.At(end.x, end.y);
  const PixelPoint before = frame.At(end.before->first, end.before->second);
  return {at.x - before.x, at.y - before.y};
}

// A label beyond the end of every line of one family; the values alone
// (with their variable's name once, see below) where `values_only`.
Json FamilyEndLabels(const CarpetFrame& frame, LabelPlacer& placer,
                     const std::vector<LineEnd>& ends, const std::string& axis_label,
                     const std::string& family, bool values_only, PixelPoint alone,
                     std::vector<LabelBox>* boxes) {
  Json labels = Json::array();
  for (const LineEnd& end : ends) {
    const std::string text = values_only ? Number(end.value) : LevelLabel(axis_label, end.value);
    const LabelBox box =
        placer.PlaceBeyond(frame.At(end.x, end.y), Outward(frame, end, alone),
                           EstimateTextSize(text, kLabelFontPx, true), kLabelGapPx);
    boxes->push_back(box);
    labels.push_back(PlacedLabel(frame, end.x, end.y, box, text, family));
  }
  return labels;
}

// "liftoff T/W (-)" -> "liftoff T/W"; "orbiter vacuum Isp (s)" keeps its unit.
std::string FamilyName(const std::string& axis_label) {
  const std::string dimensionless = " (-)";
  const bool plain = axis_label.size() > dimensionless.size() &&
                     axis_label.compare(axis_label.size() - dimensionless.size(),
                                        dimensionless.size(), dimensionless) == 0;
  return plain ? axis_label.substr(0, axis_label.size() - dimensionless.size()) : axis_label;
}

// The box around every value label of a family.
LabelBox Around(const std::vector<LabelBox>& boxes) {
  LabelBox all = boxes.front();
  for (const LabelBox& b : boxes) {
    all = {std::min(all.left, b.left), std::min(all.top, b.top), std::max(all.right, b.right),
           std::max(all.bottom, b.bottom)};
  }
  return all;
}

// The name of the lines labelled by their values alone, said once: before
// the first value, continuing the row of value labels outward ("liftoff
// T/W: 1.2 1.3 ..."); else as a title line beside the row, on the side the
// lines leave the carpet; else after the last value (the far end).
Json FamilyNameLabel(const CarpetFrame& frame, LabelPlacer& placer,
                     const std::vector<LineEnd>& ends, const std::vector<LabelBox>& boxes,
                     const std::string& axis_label, const std::string& family) {
  const PixelPoint first = boxes.front().Centre(), second = boxes[1].Centre();
  const PixelPoint last = boxes.back().Centre(), next_to_last = boxes[boxes.size() - 2].Centre();
  const PixelPoint back{first.x - second.x, first.y - second.y};
  const PixelPoint on{last.x - next_to_last.x, last.y - next_to_last.y};
  // The title line: beyond the row's box, across the row towards its lines' outward side.
  PixelPoint outward{0, 0};
  for (const LineEnd& end : ends) {
    const PixelPoint o = Outward(frame, end, {0, 1});
    const double length = std::hypot(o.x, o.y);
    if (length > 0) outward = {outward.x + o.x / length, outward.y + o.y / length};
  }
  const PixelPoint across = std::abs(outward.y) >= std::abs(outward.x)
                                ? PixelPoint{0, outward.y < 0 ? -1.0 : 1.0}
                                : PixelPoint{outward.x < 0 ? -1.0 : 1.0, 0};
  const LabelBox row = Around(boxes);
  const PixelPoint row_centre = row.Centre();
  const PixelPoint row_edge{row_centre.x + across.x * 0.5 * (row.right - row.left),
                            row_centre.y + across.y * 0.5 * (row.bottom - row.top)};
  // Before the first value and after the last, the name starts past half of
  // that value's own box along the row.
  const auto past = [](PixelPoint centre, PixelPoint along, const LabelBox& value) {
    const double length = std::hypot(along.x, along.y);
    const double half = 0.5 *
                        (std::abs(along.x) * (value.right - value.left) +
                         std::abs(along.y) * (value.bottom - value.top)) /
                        std::max(length, 1e-9);
    return PixelPoint{centre.x + along.x / std::max(length, 1e-9) * half,
                      centre.y + along.y / std::max(length, 1e-9) * half};
  };
  const std::string text = FamilyName(axis_label);
  const LabelBox box =
      placer.PlaceBeyondAny({{past(first, back, boxes.front()), back},
                             {row_edge, across},
                             {past(last, on, boxes.back()), on}},
                            EstimateTextSize(text + ":", kLabelFontPx, true), kNameGapPx);
  const PixelPoint c = box.Centre();
  const bool before_first = std::hypot(c.x - first.x, c.y - first.y) <
                            std::min(std::hypot(c.x - last.x, c.y - last.y),
                                     std::hypot(c.x - row_edge.x, c.y - row_edge.y));
  const LineEnd& at = before_first ? ends.front() : ends.back();
  return PlacedLabel(frame, at.x, at.y, box, before_first ? text + ":" : text, family);
}

// Each constraint's name beyond the top end of its contour, or its bottom end.
Json ContourNames(const CarpetFrame& frame, LabelPlacer& placer, const Json& contours) {
  std::map<std::string, std::pair<Json, Json>> ends;  // name -> top and bottom segment
  for (const Json& c : contours) {
    const std::string name = c["constraint"].get<std::string>();
    const double high = std::max(c["y"].get<double>(), c["y2"].get<double>());
    const double low = std::min(c["y"].get<double>(), c["y2"].get<double>());
    auto [it, fresh] = ends.try_emplace(name, c, c);
    if (fresh) continue;
    const Json& top = it->second.first;
    if (high > std::max(top["y"].get<double>(), top["y2"].get<double>())) it->second.first = c;
    const Json& bottom = it->second.second;
    if (low < std::min(bottom["y"].get<double>(), bottom["y2"].get<double>()))
      it->second.second = c;
  }
  // The end of segment c that is higher (or lower) and the way out through it.
  auto end_of = [&frame](const Json& c, bool upper) {
    const bool second = (c["y2"].get<double>() > c["y"].get<double>()) == upper;
    const PixelPoint p = frame.At(c["x"], c["y"]), q = frame.At(c["x2"], c["y2"]);
    return second ? std::pair{q, PixelPoint{q.x - p.x, q.y - p.y}}
                  : std::pair{p, PixelPoint{p.x - q.x, p.y - q.y}};
  };
  Json names = Json::array();
  for (const auto& [name, top_bottom] : ends) {
    const std::string text = name + " (met where shaded)";
    const auto top = end_of(top_bottom.first, true), bottom = end_of(top_bottom.second, false);
    const LabelBox box = placer.PlaceBeyondAny(
        {top, bottom}, EstimateTextSize(text, kLabelFontPx, false), kLabelGapPx);
    const Json& c = top_bottom.first;
    const bool second = c["y2"].get<double>() > c["y"].get<double>();
    names.push_back(
        PlacedLabel(frame, second ? c["x2"] : c["x"], second ? c["y2"] : c["y"], box, text, ""));
  }
  return names;
}

// A text layer of placed labels, centred on their boxes, with its halo.
void AddLabelLayer(const Json& labels, const Json& x, const Json& y, const Json& mark_extra,
                   const Json& colour, Json& layers) {
  if (labels.empty()) return;
  Json mark = {{"type", "text"},
               {"align", "center"},
               {"baseline", "middle"},
               {"dx", {{"expr", "datum.dx"}}},
               {"dy", {{"expr", "datum.dy"}}},
               {"fontSize", kLabelFontPx}};
  mark.update(mark_extra);
  Json encoding = {{"x", x}, {"y", y}, {"text", {{"field", "text"}}}};
  if (!colour.is_null()) encoding["color"] = colour;
  AddHaloedText(layers, {{"data", {{"values", labels}}}, {"mark", mark}, {"encoding", encoding}});
}

// One way to label a family: at the lines' last ends (else their first),
// each with its variable, or with its value alone and the name once.
struct FamilyLayout {
  bool at_last = false, values_only = false;
};

Json LabelFamily(const CarpetFrame& frame, LabelPlacer& placer, const std::vector<LineEnds>& lines,
                 const std::string& axis_label, const std::string& family, FamilyLayout layout,
                 PixelPoint alone) {
  std::vector<LineEnd> ends;
  for (const LineEnds& line : lines) ends.push_back(layout.at_last ? line.last : line.first);
  std::vector<LabelBox> boxes;
  Json labels =
      FamilyEndLabels(frame, placer, ends, axis_label, family, layout.values_only, alone, &boxes);
  if (layout.values_only)
    labels.push_back(FamilyNameLabel(frame, placer, ends, boxes, axis_label, family));
  return labels;
}

// A family's labels in the first of `layouts` that runs into the fewest
// lines, labels and plot edges; `placer` then holds them. `alone` is the
// way out of a line of one node at its last end.
Json BestFamilyLabels(const CarpetFrame& frame, LabelPlacer& placer,
                      const std::vector<LineEnds>& lines, const std::string& axis_label,
                      const std::string& family, const std::vector<FamilyLayout>& layouts,
                      PixelPoint alone) {
  std::optional<LabelPlacer> best;
  Json best_labels;
  for (FamilyLayout layout : layouts) {
    if (layout.values_only && lines.size() < 2) continue;  // one line: its label says all
    LabelPlacer trial = placer;
    const PixelPoint way = layout.at_last ? alone : PixelPoint{-alone.x, -alone.y};
    Json labels = LabelFamily(frame, trial, lines, axis_label, family, layout, way);
    if (!best || trial.PlacedCollisions() < best->PlacedCollisions()) {
      best = std::move(trial);
      best_labels = std::move(labels);
    }
  }
  if (best) placer = std::move(*best);
  return best_labels.is_null() ? Json::array() : best_labels;
}

// Every label of the carpet placed clear of its lines, over everything else.
// Lines of constant a are labelled at their last node (the right-hand
// edge), each with its variable and value, lines of constant b at their
// first (the lower edge) with their values and the variable's name once (they
// sit close together); each family turns to its other end, or to values
// alone, where that runs into less.
void AddCarpetLabels(const GridData& g, const CarpetMarks& marks, const Json& contours,
                     const Json& x, const Json& y, Json& layers) {
  const CarpetFrame frame = MakeCarpetFrame(marks);
  LabelPlacer placer(kCarpetWidthPx, kCarpetHeightPx, CarpetSegments(frame, marks, contours));
  Json lines =
      BestFamilyLabels(frame, placer, marks.a_ends, g.a_label, "a",
                       {{true, false}, {true, true}, {false, false}, {false, true}}, {1, 0});
  const Json values = BestFamilyLabels(frame, placer, marks.b_ends, g.b_label, "b",
                                       {{false, true}, {true, true}}, {0, -1});
  for (const Json& v : values) lines.push_back(v);
  const Json names = contours.empty() ? Json::array() : ContourNames(frame, placer, contours);
  AddLabelLayer(lines, x, y, {{"fontWeight", "bold"}}, FamilyColour(), layers);
  AddLabelLayer(names, x, {{"field", "y"}, {"type", "quantitative"}}, {{"color", "#111"}}, nullptr,
                layers);
}

}  // namespace

Json CarpetSpec(const std::string& title, const GridData& g, const CarpetConstraints& constraints) {
  const CarpetAbscissa abscissa{g.a.size(), g.b.size()};
  const CarpetMarks marks = MakeCarpetMarks(g, abscissa);
  Json spec = Base(title);
  spec["width"] = kCarpetWidthPx;
  spec["height"] = kCarpetHeightPx;
  const Json x = {
      {"field", "x"},
      {"type", "quantitative"},
      {"title", "carpet abscissa, no scale: read values along the labelled lines"},
      {"axis", {{"labels", false}, {"ticks", false}, {"grid", false}, {"domain", true}}},
      // Room for the labels: the constant-b ones below-left of their lowest
      // node, the constant-a ones right of their last.
      {"scale", {{"domain", Json::array({kCarpetXLow, kCarpetXHigh})}}}};
  const Json y = {{"field", "y"},
                  {"type", "quantitative"},
                  {"title", g.metric_label},
                  {"scale", {{"zero", false}, {"nice", true}}}};
  Json layers = CarpetLineLayers(g, marks, x, y);
  Json shade = Json::array(), contours = Json::array();
  if (!constraints.texts.empty())
    std::tie(shade, contours) = CarpetFeasibility(g, constraints, abscissa);
  AddCarpetConstraintLayers(g, shade, contours, x, layers);
  AddCarpetLabels(g, marks, contours, x, y, layers);
  spec["layer"] = layers;
  return spec;
}

Json HeatMapSpec(const std::string& title, const GridData& g) {
  Json values = Json::array();
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (size_t i = 0; i < g.a.size(); ++i) {
    for (size_t j = 0; j < g.b.size(); ++j) {
      if (!g.m[i][j]) continue;
      lo = any ? std::min(lo, *g.m[i][j]) : *g.m[i][j];
      hi = any ? std::max(hi, *g.m[i][j]) : *g.m[i][j];
      any = true;
    }
  }
  const double middle = 0.5 * (lo + hi);
  for (size_t i = 0; i < g.a.size(); ++i) {
    for (size_t j = 0; j < g.b.size(); ++j) {
      Json cell = {{"a", Number(g.a[i])}, {"b", Number(g.b[j])}, {"ai", i}, {"bj", j}};
      if (g.m[i][j]) {
        cell["m"] = *g.m[i][j];
        cell["label"] = CellLabel(*g.m[i][j]);
        cell["dark"] = *g.m[i][j] < middle;
      } else {
        cell["label"] = g.outcome[i][j];
      }
      values.push_back(cell);
    }
  }
  const bool small = g.a.size() <= 12 && g.b.size() <= 12;
  Json spec = Base(title);
  spec["width"] = std::min<int>(560, 70 * static_cast<int>(g.a.size()) + 40);
  spec["height"] = std::min<int>(400, 34 * static_cast<int>(g.b.size()) + 20);
  spec["data"] = {{"values", values}};
  const Json x = {{"field", "a"},
                  {"type", "ordinal"},
                  {"title", g.a_label},
                  {"sort", {{"field", "ai"}}},
                  {"axis", {{"labelAngle", 0}}}};
  const Json y = {{"field", "b"},
                  {"type", "ordinal"},
                  {"title", g.b_label},
                  {"sort", {{"field", "bj"}, {"order", "descending"}}}};
  Json layers = Json::array();
  layers.push_back(
      {{"mark", {{"type", "rect"}}},
       {"encoding",
        {{"x", x},
         {"y", y},
         {"color",
          {{"field", "m"},
           {"type", "quantitative"},
           {"title", g.metric_label},
           {"scale", {{"scheme", "viridis"}}}}},
         {"tooltip", Json::array({{{"field", "a"}, {"title", g.a_label}},
                                  {{"field", "b"}, {"title", g.b_label}},
                                  {{"field", "label"}, {"title", g.metric_label}}})}}}});
  if (small) {
    layers.push_back(
        {{"mark", {{"type", "text"}, {"fontSize", 10}}},
         {"encoding",
          {{"x", x},
           {"y", y},
           {"text", {{"field", "label"}}},
           {"color",
            {{"condition", {{"test", "datum.dark"}, {"value", "white"}}}, {"value", "black"}}}}}});
  }
  spec["layer"] = layers;
  return spec;
}

Json GridFailureMapSpec(const std::string& title, const GridData& g) {
  Json values = Json::array();
  std::set<std::string> outcomes;
  for (size_t i = 0; i < g.a.size(); ++i) {
    for (size_t j = 0; j < g.b.size(); ++j) {
      outcomes.insert(g.outcome[i][j]);
      values.push_back({{"a", Number(g.a[i])},
                        {"b", Number(g.b[j])},
                        {"ai", i},
                        {"bj", j},
                        {"outcome", g.outcome[i][j]}});
    }
  }
  Json spec = Base(title);
  spec["width"] = std::min<int>(560, 40 * static_cast<int>(g.a.size()) + 40);
  spec["height"] = std::min<int>(400, 26 * static_cast<int>(g.b.size()) + 20);
  spec["data"] = {{"values", values}};
  spec["mark"] = {{"type", "rect"}, {"stroke", "white"}, {"strokeWidth", 1}};
  spec["encoding"] = {{"x",
                       {{"field", "a"},
                        {"type", "ordinal"},
                        {"title", g.a_label},
                        {"sort", {{"field", "ai"}}},
                        {"axis", {{"labelAngle", 0}}}}},
                      {"y",
                       {{"field", "b"},
                        {"type", "ordinal"},
                        {"title", g.b_label},
                        {"sort", {{"field", "bj"}, {"order", "descending"}}}}},
                      {"color",
                       {{"field", "outcome"},
                        {"type", "nominal"},
                        {"title", "outcome"},
                        {"scale", OutcomeScale({outcomes.begin(), outcomes.end()})}}},
                      {"tooltip", Json::array({{{"field", "a"}, {"title", g.a_label}},
                                               {{"field", "b"}, {"title", g.b_label}},
                                               {{"field", "outcome"}}})}};
  return spec;
}

Json PointFailureMapSpec(const std::string& title, const std::vector<std::string>& labels,
                         const std::vector<PlotPoint>& points) {
  Json values = Json::array();
  for (const PlotPoint& p : points) {
    Json v = {{"x", p.x[0]}, {"outcome", p.outcome}, {"case", p.case_index}};
    v["y"] = p.x.size() > 1 ? p.x[1] : 0.0;
    values.push_back(v);
  }
  Json spec = Base(title);
  spec["width"] = 420;
  spec["height"] = labels.size() > 1 ? 300 : 60;
  spec["data"] = {{"values", values}};
  spec["mark"] = {{"type", "point"}, {"filled", true}, {"size", 40}, {"opacity", 0.85}};
  Json y = {{"field", "y"}, {"type", "quantitative"}, {"scale", {{"zero", false}}}};
  if (labels.size() > 1) {
    y["title"] = labels[1];
  } else {
    y["axis"] = nullptr;
  }
  spec["encoding"] = {{"x",
                       {{"field", "x"},
                        {"type", "quantitative"},
                        {"title", labels[0]},
                        {"scale", {{"zero", false}}}}},
                      {"y", y},
                      {"color",
                       {{"field", "outcome"},
                        {"type", "nominal"},
                        {"title", "outcome"},
                        {"scale", OutcomeScale(Outcomes(points))}}},
                      {"tooltip", Json::array({{{"field", "case"}}, {{"field", "outcome"}}})}};
  return spec;
}

Json MainEffectsSpec(const std::string& title, const std::string& metric_label,
                     const std::vector<EffectPoint>& effects) {
  Json values = Json::array();
  std::vector<std::string> order;
  for (const EffectPoint& e : effects) {
    if (std::find(order.begin(), order.end(), e.variable) == order.end())
      order.push_back(e.variable);
    Json row = {{"variable", e.variable},
                {"level", e.level},
                {"n", e.converged},
                {"cases", e.cases},
                {"count", std::to_string(e.converged) +
                              (e.converged == e.cases ? "" : "/" + std::to_string(e.cases))}};
    if (e.converged > 0) {
      row["mean"] = e.mean;
      row["min"] = e.min;
      row["max"] = e.max;
    }
    values.push_back(row);
  }
  const Json x = {{"field", "level"},
                  {"type", "quantitative"},
                  {"title", nullptr},
                  {"scale", {{"zero", false}, {"padding", 12}}},
                  {"axis", {{"tickCount", 5}}}};
  const Json y = {{"field", "mean"},
                  {"type", "quantitative"},
                  {"title", metric_label},
                  {"scale", {{"zero", false}}},
                  {"axis", {{"format", "~s"}}}};
  Json spec = Base(title);
  spec["data"] = {{"values", values}};
  spec["facet"] = {{"column",
                    {{"field", "variable"},
                     {"type", "nominal"},
                     {"title", nullptr},
                     {"sort", order},
                     {"header", {{"labelFontSize", 11}}}}}};
  spec["resolve"] = {{"scale", {{"x", "independent"}}}};
  spec["spec"] = {
      {"width", 170},
      {"height", 170},
      {"layer",
       Json::array({{{"mark", {{"type", "rule"}, {"color", "#9fb3c8"}, {"strokeWidth", 2}}},
                     {"encoding",
                      {{"x", x},
                       {"y", {{"field", "min"}, {"type", "quantitative"}, {"title", metric_label}}},
                       {"y2", {{"field", "max"}}}}}},
                    {{"mark", {{"type", "line"}, {"color", kConstantA}, {"point", true}}},
                     {"encoding",
                      {{"x", x},
                       {"y", y},
                       {"tooltip", Json::array({{{"field", "level"}},
                                                {{"field", "mean"}, {"format", ",.6~g"}},
                                                {{"field", "min"}, {"format", ",.6~g"}},
                                                {{"field", "max"}, {"format", ",.6~g"}},
                                                {{"field", "n"}, {"title", "converged"}},
                                                {{"field", "cases"}}})}}}},
                    {{"mark", {{"type", "text"}, {"dy", -8}, {"fontSize", 9}, {"color", "#555"}}},
                     {"encoding",
                      {{"x", x},
                       {"y", {{"field", "max"}, {"type", "quantitative"}}},
                       {"text", {{"field", "count"}}}}}}})}};
  return spec;
}

Json InteractionMatrixSpec(const std::string& title, const std::string& metric_label,
                           const std::vector<InteractionPanel>& panels) {
  std::map<size_t, Json> rows;
  for (const InteractionPanel& p : panels) {
    Json values = Json::array();
    for (size_t i = 0; i < p.a.size(); ++i) {
      for (size_t j = 0; j < p.b.size(); ++j) {
        if (!p.mean[i][j]) continue;
        values.push_back({{"a", p.a[i]}, {"b", Number(p.b[j])}, {"bj", j}, {"m", *p.mean[i][j]}});
      }
    }
    std::string heading = p.a_label + " x " + p.b_label;
    std::string share =
        "interaction share " + (p.share ? Number(100.0 * *p.share) + " %" : std::string("n/a"));
    rows[p.row].push_back(
        {{"title", {{"text", heading}, {"subtitle", share}, {"fontSize", 11}, {"anchor", "start"}}},
         {"width", 170},
         {"height", 130},
         {"data", {{"values", values}}},
         {"mark", {{"type", "line"}, {"point", true}}},
         {"encoding",
          {{"x",
            {{"field", "a"},
             {"type", "quantitative"},
             {"title", p.a_label},
             {"scale", {{"zero", false}}}}},
           {"y",
            {{"field", "m"},
             {"type", "quantitative"},
             {"title", metric_label},
             {"scale", {{"zero", false}}},
             {"axis", {{"format", "~s"}}}}},
           {"color",
            {{"field", "b"},
             {"type", "ordinal"},
             {"title", p.b_label},
             {"sort", {{"field", "bj"}}},
             {"scale", {{"scheme", "viridis"}}}}},
           {"tooltip",
            Json::array({{{"field", "a"}, {"title", p.a_label}},
                         {{"field", "b"}, {"title", p.b_label}},
                         {{"field", "m"}, {"title", metric_label}, {"format", ",.6~g"}}})}}}});
  }
  Json vconcat = Json::array();
  for (auto& [row, panels_of_row] : rows)
    vconcat.push_back(
        {{"hconcat", panels_of_row}, {"resolve", {{"scale", {{"color", "independent"}}}}}});
  Json spec = Base(title);
  spec["vconcat"] = vconcat;
  spec["resolve"] = {{"scale", {{"color", "independent"}}}, {"legend", {{"color", "independent"}}}};
  return spec;
}

namespace {

// The facet rows and columns of a slice over c and d (none where the label is empty).
Json Facets(const FacetLabels& l) {
  Json facet = Json::object();
  const Json header = {{"labelFontSize", 10}, {"titleFontSize", 11}, {"format", ".4~g"}};
  if (!l.c.empty())
    facet["row"] = {{"field", "c"}, {"type", "ordinal"}, {"title", l.c}, {"header", header}};
  if (!l.d.empty())
    facet["column"] = {{"field", "d"}, {"type", "ordinal"}, {"title", l.d}, {"header", header}};
  return facet;
}

Json FacetRow(const FacetPoint& p) {
  Json row = {{"a", p.a}, {"b", p.b}, {"outcome", p.outcome}};
  if (std::isfinite(p.c)) row["c"] = p.c;
  if (std::isfinite(p.d)) row["d"] = p.d;
  if (p.m) row["m"] = *p.m;
  if (!p.feasibility.empty()) row["group"] = p.feasibility;
  return row;
}

}  // namespace

Json FamilyOfCurvesSpec(const std::string& title, const FacetLabels& labels,
                        const std::vector<FacetPoint>& points) {
  Json values = Json::array();
  bool groups = false;
  for (const FacetPoint& p : points) {
    if (!p.m) continue;
    values.push_back(FacetRow(p));
    groups = groups || !p.feasibility.empty();
  }
  const Json x = {{"field", "a"},
                  {"type", "quantitative"},
                  {"title", labels.a},
                  {"scale", {{"zero", false}}},
                  {"axis", {{"tickCount", 4}}}};
  const Json y = {{"field", "m"},
                  {"type", "quantitative"},
                  {"title", labels.metric},
                  {"scale", {{"zero", false}}},
                  {"axis", {{"format", "~s"}}}};
  const Json colour = {
      {"field", "b"}, {"type", "ordinal"}, {"title", labels.b}, {"scale", {{"scheme", "viridis"}}}};
  Json layers = Json::array();
  layers.push_back({{"mark", {{"type", "line"}, {"strokeWidth", 1.5}}},
                    {"encoding", {{"x", x}, {"y", y}, {"color", colour}}}});
  Json point_encoding = {
      {"x", x},
      {"y", y},
      {"color", colour},
      {"tooltip", Json::array({{{"field", "a"}, {"title", labels.a}},
                               {{"field", "b"}, {"title", labels.b}},
                               {{"field", "m"}, {"title", labels.metric}, {"format", ",.6~g"}}})}};
  if (groups) {
    // Feasible designs filled, infeasible ones hollow.
    point_encoding["fillOpacity"] = {
        {"field", "group"},
        {"type", "nominal"},
        {"title", "constraints"},
        {"scale",
         {{"domain", Json::array({"feasible", "infeasible"})}, {"range", Json::array({1, 0})}}}};
  }
  layers.push_back(
      {{"mark", {{"type", "point"}, {"filled", false}, {"size", 28}, {"fill", "#2ca02c"}}},
       {"encoding", point_encoding}});
  Json spec = Base(title);
  spec["data"] = {{"values", values}};
  spec["facet"] = Facets(labels);
  spec["spec"] = {{"width", 140}, {"height", 105}, {"layer", layers}};
  return spec;
}

Json FacetFailureMapSpec(const std::string& title, const FacetLabels& labels,
                         const std::vector<FacetPoint>& points) {
  Json values = Json::array();
  std::set<std::string> outcomes;
  for (const FacetPoint& p : points) {
    values.push_back(FacetRow(p));
    outcomes.insert(p.outcome);
  }
  Json spec = Base(title);
  spec["data"] = {{"values", values}};
  spec["facet"] = Facets(labels);
  spec["spec"] = {{"width", {{"step", 14}}},
                  {"height", {{"step", 14}}},
                  {"mark", {{"type", "rect"}, {"stroke", "white"}, {"strokeWidth", 1}}},
                  {"encoding",
                   {{"x",
                     {{"field", "a"},
                      {"type", "ordinal"},
                      {"title", labels.a},
                      {"axis", {{"labelAngle", -45}, {"format", "~g"}}}}},
                    // The panel's own y title would sit on the facet row's header: the
                    // figure's title names b.
                    {"y",
                     {{"field", "b"},
                      {"type", "ordinal"},
                      {"title", nullptr},
                      {"sort", "descending"},
                      {"axis", {{"format", "~g"}}}}},
                    {"color",
                     {{"field", "outcome"},
                      {"type", "nominal"},
                      {"title", "outcome"},
                      {"scale", OutcomeScale({outcomes.begin(), outcomes.end()})}}},
                    {"tooltip", Json::array({{{"field", "a"}, {"title", labels.a}},
                                             {{"field", "b"}, {"title", labels.b}},
                                             {{"field", "outcome"}}})}}}};
  return spec;
}

namespace {

// A failed case's value sits on a band below the axes' [0, 1].
constexpr double kFailedBand = -0.1;

// The lines folded: one row per (design, axis), y in [0, 1] on the axis, a
// failed value on the failed band; `groups` collects the colour groups met.
Json FoldParallelLines(const std::vector<ParallelAxis>& axes,
                       const std::vector<ParallelLine>& lines, std::set<std::string>* groups) {
  Json values = Json::array();
  for (const ParallelLine& line : lines) {
    groups->insert(line.group);
    for (size_t k = 0; k < axes.size() && k < line.values.size(); ++k) {
      const double v = line.values[k];
      const double span = axes[k].max - axes[k].min;
      const double y = !std::isfinite(v) ? kFailedBand : span > 0 ? (v - axes[k].min) / span : 0.5;
      Json row = {{"c", line.case_index}, {"k", k}, {"y", y}, {"s", line.group}};
      if (std::isfinite(v)) row["v"] = v;
      values.push_back(row);
    }
  }
  return values;
}

// The colour of each group (the known ones fixed, failure codes from the
// categorical scheme), then "not selected" in light grey.
Json ParallelColourScale(const std::set<std::string>& groups) {
  Json domain = Json::array(), range = Json::array();
  const std::map<std::string, std::string> known = {
      {"feasible", "#2ca02c"}, {"infeasible", "#6b8fb5"}, {"converged", "#1f4e9c"}};
  size_t failure_colour = 0;
  for (const std::string& g : groups) {
    domain.push_back(g);
    auto it = known.find(g);
    range.push_back(it != known.end() ? it->second
                                      : kFailureColours[failure_colour++ % kFailureColours.size()]);
  }
  domain.push_back("not selected");
  range.push_back("#e3e3e3");
  return {{"domain", domain}, {"range", range}};
}

// The axis index (k) as x, each axis labelled at the top and gridded.
Json ParallelX(const std::vector<ParallelAxis>& axes) {
  Json labels = Json::array(), ticks = Json::array();
  for (size_t k = 0; k < axes.size(); ++k) {
    labels.push_back(axes[k].label);
    ticks.push_back(k);
  }
  return {{"field", "k"},
          {"type", "quantitative"},
          {"title", nullptr},
          {"scale",
           {{"domain", Json::array({-0.15, static_cast<double>(axes.size()) - 0.85})},
            {"nice", false},
            {"zero", false}}},
          {"axis",
           {{"values", ticks},
            {"labelExpr", "(" + labels.dump() + ")[datum.value]"},
            {"labelAngle", 0},
            {"labelLimit", 120},
            {"grid", true},
            {"gridColor", "#555"},
            {"orient", "top"},
            {"domain", false},
            {"labelFontSize", 10},
            {"labelBaseline", "bottom"}}}};
}

// The brush of axis k, a selection parameter of its own.
std::string AxisBrush(size_t k) { return "brush" + std::to_string(k); }

// True for a folded row on axis k that lies outside axis k's active brush
// (its interval on y; a brush's extent along x only shows where it was drawn).
std::string OutsideAxisBrush(size_t k) {
  const std::string b = AxisBrush(k);
  return "(datum.k == " + std::to_string(k) + " && isValid(" + b + ") && isValid(" + b +
         ".y) && !(datum.y >= min(" + b + ".y[0], " + b + ".y[1]) && datum.y <= max(" + b +
         ".y[0], " + b + ".y[1])))";
}

// The design lines, each coloured by its group or grey when a brush leaves
// it out: a design is selected when each of its rows lies inside its axis's
// brush, wherever that axis has one (no brush: every design).
Json ParallelLinesLayer(size_t axes, const Json& x, const Json& y, const Json& colours) {
  std::string outside;
  for (size_t k = 0; k < axes; ++k) outside += (k == 0 ? "" : " || ") + OutsideAxisBrush(k);
  if (outside.empty()) outside = "false";
  return {{"transform",
           Json::array(
               {{{"calculate", "(" + outside + ") ? 1 : 0"}, {"as", "outside"}},
                {{"joinaggregate",
                  Json::array({{{"op", "sum"}, {"field", "outside"}, {"as", "n_outside"}}})},
                 {"groupby", Json::array({"c"})}},
                {{"calculate", "datum.n_outside == 0 ? datum.s : 'not selected'"}, {"as", "shown"}},
                {{"calculate", "datum.shown == 'not selected' ? 0 : 1"}, {"as", "front"}}})},
          {"mark", {{"type", "line"}, {"strokeWidth", 1}, {"opacity", 0.55}}},
          {"encoding",
           {{"x", x},
            {"y", y},
            {"detail", {{"field", "c"}}},
            {"order", {{"field", "k"}}},
            {"color",
             {{"field", "shown"},
              {"type", "nominal"},
              {"title", "design"},
              {"scale", {{"domain", colours["domain"]}, {"range", colours["range"]}}}}},
            {"tooltip", Json::array({{{"field", "c"}, {"title", "case"}},
                                     {{"field", "s"}, {"title", "design"}}})}}}};
}

// One interval brush per axis. A drag that starts within 0.4 of an axis's
// spacing from axis k (the x scale's own units, so the page's pixel layout
// does not matter) draws or redraws axis k's brush; a brush is moved by
// dragging it, and a double click clears them all.
Json ParallelBrushLayer(size_t axes, const Json& x, const Json& y) {
  Json params = Json::array();
  for (size_t k = 0; k < axes; ++k) {
    const std::string near = "abs(invert('x', x()) - " + std::to_string(k) + ") < 0.4";
    params.push_back(
        {{"name", AxisBrush(k)},
         {"select",
          {{"type", "interval"},
           {"encodings", Json::array({"x", "y"})},
           {"on", "[pointerdown[" + near + "], window:pointerup] > window:pointermove!"},
           {"zoom", false},
           {"clear", "dblclick"},
           {"mark", {{"fill", "#333"}, {"fillOpacity", 0.12}, {"stroke", "#333"}}}}}});
  }
  return {{"params", params},
          {"mark", {{"type", "tick"}, {"orient", "horizontal"}, {"size", 8}, {"opacity", 0.0}}},
          {"encoding", {{"x", x}, {"y", y}}}};
}

// Each axis's printed max at its top and min at its foot, and the failed
// band's name left of the first axis.
void AddParallelEndLayers(const std::vector<ParallelAxis>& axes, const Json& x, const Json& y,
                          Json& layers) {
  Json ends = Json::array();
  for (size_t k = 0; k < axes.size(); ++k) {
    ends.push_back({{"k", k}, {"y", 1.0}, {"t", CellLabel(axes[k].max)}, {"dy", -7}});
    ends.push_back({{"k", k}, {"y", 0.0}, {"t", CellLabel(axes[k].min)}, {"dy", 9}});
  }
  layers.push_back(
      {{"data", {{"values", ends}}},
       {"mark", {{"type", "text"}, {"fontSize", 9}, {"color", "#333"}}},
       {"encoding",
        {{"x", x},
         {"y", y},
         {"text", {{"field", "t"}}},
         {"yOffset", {{"field", "dy"}, {"type", "quantitative"}, {"scale", nullptr}}}}}});
  layers.push_back({{"data", {{"values", Json::array({{{"k", 0}, {"y", kFailedBand}}})}}},
                    {"mark",
                     {{"type", "text"},
                      {"align", "right"},
                      {"dx", -10},
                      {"fontSize", 9},
                      {"color", "#d62728"},
                      {"text", "failed"}}},
                    {"encoding", {{"x", x}, {"y", y}}}});
}

}  // namespace

Json ParallelCoordinatesSpec(const std::string& title, const std::vector<ParallelAxis>& axes,
                             const std::vector<ParallelLine>& lines) {
  std::set<std::string> groups;
  Json values = FoldParallelLines(axes, lines, &groups);
  const Json x = ParallelX(axes);
  const Json y = {{"field", "y"},
                  {"type", "quantitative"},
                  {"axis", nullptr},
                  {"scale", {{"domain", Json::array({-0.16, 1.05})}, {"nice", false}}}};
  Json layers = Json::array();
  layers.push_back(ParallelLinesLayer(axes.size(), x, y, ParallelColourScale(groups)));
  layers.push_back(ParallelBrushLayer(axes.size(), x, y));
  AddParallelEndLayers(axes, x, y, layers);
  Json spec = Base(title);
  spec["width"] = std::max<int>(520, 110 * static_cast<int>(axes.size()));
  spec["height"] = 300;
  spec["data"] = {{"values", values}};
  spec["layer"] = layers;
  return spec;
}

Json ParetoSpec(const std::string& title, const std::string& x_label, const std::string& y_label,
                const std::vector<ParetoPoint>& points, const std::vector<ParetoPoint>& front) {
  Json all = Json::array(), best = Json::array();
  std::set<std::string> groups;
  for (const ParetoPoint& p : points) {
    all.push_back({{"x", p.x}, {"y", p.y}, {"case", p.case_index}, {"group", p.group}});
    groups.insert(p.group);
  }
  for (size_t k = 0; k < front.size(); ++k)
    best.push_back(
        {{"x", front[k].x}, {"y", front[k].y}, {"case", front[k].case_index}, {"rank", k}});
  const Json x = {{"field", "x"},
                  {"type", "quantitative"},
                  {"title", x_label},
                  {"scale", {{"zero", false}}},
                  {"axis", {{"format", "~s"}}}};
  const Json y = {{"field", "y"},
                  {"type", "quantitative"},
                  {"title", y_label},
                  {"scale", {{"zero", false}}},
                  {"axis", {{"format", "~s"}}}};
  Json spec = Base(title);
  spec["width"] = 460;
  spec["height"] = 320;
  spec["layer"] = Json::array(
      {{{"data", {{"values", all}}},
        {"mark", {{"type", "point"}, {"filled", true}, {"size", 14}, {"opacity", 0.55}}},
        {"encoding",
         {{"x", x},
          {"y", y},
          {"color", FeasibilityColour("design", groups)},
          {"tooltip", Json::array({{{"field", "case"}},
                                   {{"field", "x"}, {"title", x_label}},
                                   {{"field", "y"}, {"title", y_label}}})}}}},
       {{"data", {{"values", best}}},
        {"mark",
         {{"type", "line"},
          {"color", "#d62728"},
          {"strokeWidth", 2},
          {"point", {{"color", "#d62728"}, {"size", 40}}}}},
        {"encoding",
         {{"x", x},
          {"y", y},
          {"order", {{"field", "rank"}}},
          {"tooltip", Json::array({{{"field", "case"}},
                                   {{"field", "x"}, {"title", x_label}},
                                   {{"field", "y"}, {"title", y_label}}})}}}}});
  return spec;
}

Json TornadoSpec(const std::string& title, const std::string& x_label, std::vector<Bar> bars) {
  std::stable_sort(bars.begin(), bars.end(), [](const Bar& a, const Bar& b) {
    return std::abs(a.value) > std::abs(b.value);
  });
  Json values = Json::array();
  for (size_t k = 0; k < bars.size(); ++k) {
    values.push_back({{"variable", bars[k].label},
                      {"value", bars[k].value},
                      {"rank", k},
                      {"sign", bars[k].value >= 0 ? "increases" : "decreases"},
                      {"text", Number(bars[k].value)}});
  }
  Json spec = Base(title);
  spec["width"] = 420;
  spec["height"] = {{"step", 30}};
  spec["data"] = {{"values", values}};
  const Json y = {{"field", "variable"},
                  {"type", "nominal"},
                  {"title", nullptr},
                  {"sort", {{"field", "rank"}}}};
  // Room beyond the longest bars for their values.
  double lo = 0.0, hi = 0.0;
  for (const Bar& b : bars) {
    lo = std::min(lo, b.value);
    hi = std::max(hi, b.value);
  }
  const double pad = 0.25 * std::max(hi - lo, 1e-12);
  const Json x = {
      {"field", "value"},
      {"type", "quantitative"},
      {"title", x_label},
      {"scale", {{"domain", Json::array({lo < 0 ? lo - pad : 0.0, hi > 0 ? hi + pad : 0.0})}}}};
  spec["layer"] = Json::array(
      {{{"mark", {{"type", "bar"}}},
        {"encoding",
         {{"y", y},
          {"x", x},
          {"color",
           {{"field", "sign"},
            {"type", "nominal"},
            {"title", "the metric"},
            {"scale",
             {{"domain", Json::array({"increases", "decreases"})},
              {"range", Json::array({kConstantB, kConstantA})}}}}},
          {"tooltip",
           Json::array({{{"field", "variable"}}, {{"field", "text"}, {"title", x_label}}})}}}},
       {{"mark", {{"type", "rule"}, {"color", "#333"}}},
        {"data", {{"values", Json::array({{{"zero", 0}}})}}},
        {"encoding", {{"x", {{"field", "zero"}, {"type", "quantitative"}}}}}},
       // Each value at the end of its bar, outside it.
       {{"transform", Json::array({{{"filter", "datum.value >= 0"}}})},
        {"mark", {{"type", "text"}, {"align", "left"}, {"dx", 4}, {"fontSize", 10}}},
        {"encoding", {{"y", y}, {"x", x}, {"text", {{"field", "text"}}}}}},
       {{"transform", Json::array({{{"filter", "datum.value < 0"}}})},
        {"mark", {{"type", "text"}, {"align", "right"}, {"dx", -4}, {"fontSize", 10}}},
        {"encoding", {{"y", y}, {"x", x}, {"text", {{"field", "text"}}}}}}});
  return spec;
}

Json ScatterMatrixSpec(const std::vector<std::string>& variables,
                       const std::vector<std::string>& metrics,
                       const std::vector<std::string>& labels,
                       const std::vector<std::vector<double>>& rows,
                       const std::vector<std::string>& groups) {
  // Field names are positional (v0.., m0..): study names may hold dots and
  // brackets, which Vega-Lite reads as paths.
  Json values = Json::array();
  const size_t nv = variables.size();
  for (const std::vector<double>& r : rows) {
    Json row = Json::object();
    for (size_t k = 0; k < r.size(); ++k) {
      const std::string field = k < nv ? "v" + std::to_string(k) : "m" + std::to_string(k - nv);
      if (std::isfinite(r[k])) row[field] = r[k];
    }
    if (!groups.empty()) row["group"] = groups[values.size()];
    values.push_back(row);
  }
  Json row_panels = Json::array();
  for (size_t i = 0; i < metrics.size(); ++i) {
    Json panels = Json::array();
    for (size_t k = 0; k < nv; ++k) {
      Json encoding = {{"x",
                        {{"field", "v" + std::to_string(k)},
                         {"type", "quantitative"},
                         {"title", labels[k]},
                         {"scale", {{"zero", false}}}}},
                       {"y",
                        {{"field", "m" + std::to_string(i)},
                         {"type", "quantitative"},
                         {"title", k == 0 ? labels[nv + i] : ""},
                         {"scale", {{"zero", false}}},
                         {"axis", {{"format", "~s"}}}}}};
      if (!groups.empty()) encoding["color"] = FeasibilityColour();
      panels.push_back({{"width", 150},
                        {"height", 120},
                        {"mark",
                         {{"type", "point"},
                          {"size", 10},
                          {"filled", true},
                          {"opacity", 0.6},
                          {"color", kConstantA}}},
                        {"encoding", encoding}});
    }
    row_panels.push_back({{"hconcat", panels}});
  }
  Json spec = Base("Scatter matrix: every metric against every variable");
  spec["data"] = {{"values", values}};
  spec["vconcat"] = row_panels;
  return spec;
}

Json MeasuresSpec(const std::string& title, const std::string& x_label,
                  const std::vector<MeasureValue>& values) {
  Json data = Json::array();
  bool intervals = false;
  for (const MeasureValue& v : values) {
    Json d = {
        {"metric", v.metric}, {"variable", v.variable}, {"measure", v.measure}, {"value", v.value}};
    if (v.low && v.high) {
      d["low"] = *v.low;
      d["high"] = *v.high;
      intervals = true;
    }
    data.push_back(d);
  }
  const Json y = {{"field", "variable"}, {"type", "nominal"}, {"title", nullptr}};
  Json layer = Json::array();
  layer.push_back({{"mark", {{"type", "bar"}}},
                   {"encoding",
                    {{"y", y},
                     {"yOffset", {{"field", "measure"}}},
                     {"x", {{"field", "value"}, {"type", "quantitative"}, {"title", x_label}}},
                     {"color", {{"field", "measure"}, {"type", "nominal"}, {"title", "measure"}}},
                     {"tooltip", Json::array({{{"field", "metric"}},
                                              {{"field", "variable"}},
                                              {{"field", "measure"}},
                                              {{"field", "value"}, {"format", ".3f"}}})}}}});
  if (intervals) {
    layer.push_back({{"mark", {{"type", "rule"}, {"color", "#000"}}},
                     {"encoding",
                      {{"y", y},
                       {"yOffset", {{"field", "measure"}}},
                       {"x", {{"field", "low"}, {"type", "quantitative"}}},
                       {"x2", {{"field", "high"}}}}}});
  }
  Json spec = Base(title);
  spec["data"] = {{"values", data}};
  spec["facet"] = {
      {"row",
       {{"field", "metric"},
        {"type", "nominal"},
        {"title", nullptr},
        {"header", {{"labelAngle", 0}, {"labelAlign", "left"}, {"labelFontWeight", "bold"}}}}}};
  spec["spec"] = {{"width", 360}, {"height", {{"step", 12}}}, {"layer", layer}};
  spec["resolve"] = {{"scale", {{"y", "independent"}}}};
  return spec;
}

Json TimeHistorySpec(const std::string& title, const std::vector<std::string>& labels,
                     const std::vector<SeriesPoint>& points) {
  Json data = Json::array();
  for (const SeriesPoint& p : points) {
    Json d = {{"phase", p.phase}, {"t", p.t_s}};
    for (size_t k = 0; k < p.values.size(); ++k) d["q" + std::to_string(k)] = p.values[k];
    data.push_back(d);
  }
  Json panels = Json::array();
  for (size_t k = 0; k < labels.size(); ++k) {
    panels.push_back(
        {{"width", 250},
         {"height", 150},
         {"mark", {{"type", "line"}, {"strokeWidth", 1.5}}},
         {"encoding",
          {{"x", {{"field", "t"}, {"type", "quantitative"}, {"title", "time (s)"}}},
           {"y",
            {{"field", "q" + std::to_string(k)},
             {"type", "quantitative"},
             {"title", labels[k]},
             {"axis", {{"format", "~s"}}}}},
           {"color", {{"field", "phase"}, {"type", "nominal"}, {"title", "phase"}}}}}});
  }
  Json spec = Base(title);
  spec["data"] = {{"values", data}};
  spec["concat"] = panels;
  spec["columns"] = 3;
  return spec;
}

Json GroundTrackSpec(const std::string& title, const std::vector<SeriesPoint>& points) {
  Json data = Json::array();
  for (const SeriesPoint& p : points) {
    data.push_back(
        {{"phase", p.phase}, {"t", p.t_s}, {"lat", p.values.at(0)}, {"lon", p.values.at(1)}});
  }
  Json spec = Base(title);
  spec["width"] = 420;
  spec["height"] = 260;
  spec["data"] = {{"values", data}};
  spec["mark"] = {{"type", "line"}, {"strokeWidth", 2}};
  spec["encoding"] = {{"x",
                       {{"field", "lon"},
                        {"type", "quantitative"},
                        {"title", "longitude (deg)"},
                        {"scale", {{"zero", false}}}}},
                      {"y",
                       {{"field", "lat"},
                        {"type", "quantitative"},
                        {"title", "geocentric latitude (deg)"},
                        {"scale", {{"zero", false}}}}},
                      {"order", {{"field", "t"}}},
                      {"color", {{"field", "phase"}, {"type", "nominal"}, {"title", "phase"}}}};
  return spec;
}

}  // namespace sssp::sweep
