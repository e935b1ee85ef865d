#include "sweep/report/label_placement.h"

#include <cmath>
#include <limits>
#include <utility>

namespace sssp::sweep {
namespace {

// Average advance per character of the report's sans font as a share of the
// font size (DejaVu Sans, the headless renderer's: digits 0.64 and 0.70 em,
// lower case about 0.6 em), rounded up; a line box is 1.2 em high.
constexpr double kRegularAdvanceEm = 0.62, kBoldAdvanceEm = 0.68, kLineHeightEm = 1.2;
// Room kept between a label and a line, another label or the plot's edge.
constexpr double kClearancePx = 2.0;
// The turns tried from the outward direction, in degrees, nearest first, and
// the distances added to the gap when no turn is clear.
constexpr double kTurnsDeg[] = {0, 15, -15, 30, -30, 45, -45, 60, -60, 75, -75, 90, -90};
constexpr double kFurtherPx[] = {0, 8, 20};
constexpr double kPi = 3.14159265358979323846;

PixelPoint Unit(PixelPoint v) {
  const double length = std::hypot(v.x, v.y);
  return length > 0 ? PixelPoint{v.x / length, v.y / length} : PixelPoint{1.0, 0.0};
}

PixelPoint Turned(PixelPoint unit, double degrees) {
  const double c = std::cos(degrees * kPi / 180), s = std::sin(degrees * kPi / 180);
  return {c * unit.x - s * unit.y, s * unit.x + c * unit.y};
}

bool BoxesMeet(const LabelBox& a, const LabelBox& b, double pad_px) {
  return a.left - pad_px < b.right && b.left - pad_px < a.right && a.top - pad_px < b.bottom &&
         b.top - pad_px < a.bottom;
}

}  // namespace

TextSize EstimateTextSize(const std::string& text, double font_px, bool bold) {
  size_t characters = 0;
  for (unsigned char c : text) characters += (c & 0xC0) != 0x80;  // UTF-8 lead bytes
  return {static_cast<double>(characters) * font_px * (bold ? kBoldAdvanceEm : kRegularAdvanceEm),
          font_px * kLineHeightEm};
}

LabelBox BoxBeyond(PixelPoint end, PixelPoint unit, TextSize size, double gap_px) {
  // The box's half extent along `unit` (its support), so the near side is gap_px out.
  const double reach =
      gap_px + 0.5 * (std::abs(unit.x) * size.width + std::abs(unit.y) * size.height);
  const PixelPoint c{end.x + unit.x * reach, end.y + unit.y * reach};
  return {c.x - 0.5 * size.width, c.y - 0.5 * size.height, c.x + 0.5 * size.width,
          c.y + 0.5 * size.height};
}

// Liang-Barsky: the part of the segment inside the grown box is not empty.
bool SegmentMeetsBox(const PixelSegment& s, const LabelBox& box, double pad_px) {
  const double dx = s.q.x - s.p.x, dy = s.q.y - s.p.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {s.p.x - (box.left - pad_px), (box.right + pad_px) - s.p.x,
                       s.p.y - (box.top - pad_px), (box.bottom + pad_px) - s.p.y};
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;  // parallel to this side and outside it
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

LabelPlacer::LabelPlacer(double width, double height, std::vector<PixelSegment> lines)
    : width_(width), height_(height), lines_(std::move(lines)) {}

int LabelPlacer::Collisions(const LabelBox& box) const {
  const bool outside = box.left < 0 || box.top < 0 || box.right > width_ || box.bottom > height_;
  int hits = outside ? kLabelOrEdgeWeight : 0;
  for (const PixelSegment& s : lines_) hits += SegmentMeetsBox(s, box, kClearancePx);
  for (const LabelBox& other : placed_)
    hits += BoxesMeet(box, other, kClearancePx) ? kLabelOrEdgeWeight : 0;
  return hits;
}

LabelBox LabelPlacer::PlaceBeyond(PixelPoint end, PixelPoint outward, TextSize size,
                                  double gap_px) {
  return PlaceBeyondAny({{end, outward}}, size, gap_px);
}

LabelBox LabelPlacer::PlaceBeyondAny(const std::vector<std::pair<PixelPoint, PixelPoint>>& ends,
                                     TextSize size, double gap_px) {
  LabelBox best{};
  int best_hits = std::numeric_limits<int>::max();
  for (double further : kFurtherPx) {
    for (double turn : kTurnsDeg) {
      for (const auto& [end, outward] : ends) {
        const LabelBox box = BoxBeyond(end, Turned(Unit(outward), turn), size, gap_px + further);
        const int hits = Collisions(box);
        if (hits < best_hits) best = box, best_hits = hits;
        if (hits == 0) break;
      }
      if (best_hits == 0) break;
    }
    if (best_hits == 0) break;
  }
  placed_.push_back(best);
  placed_collisions_ += best_hits;
  return best;
}

nlohmann::ordered_json HaloLayer(const nlohmann::ordered_json& text_layer) {
  nlohmann::ordered_json halo = text_layer;
  halo["encoding"].erase("color");
  halo["encoding"].erase("tooltip");
  halo["mark"]["color"] = "white";
  halo["mark"]["stroke"] = "white";
  halo["mark"]["strokeWidth"] = 4;
  halo["mark"]["strokeJoin"] = "round";
  return halo;
}

void AddHaloedText(nlohmann::ordered_json& layers, const nlohmann::ordered_json& text_layer) {
  layers.push_back(HaloLayer(text_layer));
  layers.push_back(text_layer);
}

}  // namespace sssp::sweep
