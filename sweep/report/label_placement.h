// Text labels of the report's SVG figures placed clear of their lines: a
// label goes beyond the end point it names, outward along its line, and is
// turned aside step by step only where that spot would cross a line, another
// label or the plot's edge. Everything here is in the plot's pixels (y down),
// estimated before Vega renders; each label also gets a white halo so that a
// crossing no candidate avoids stays legible.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sssp::sweep {

struct PixelPoint {
  double x = 0.0, y = 0.0;
};
struct PixelSegment {
  PixelPoint p, q;
};
/// An axis-aligned box of a label, in pixels (top < bottom).
struct LabelBox {
  double left = 0.0, top = 0.0, right = 0.0, bottom = 0.0;
  PixelPoint Centre() const { return {0.5 * (left + right), 0.5 * (top + bottom)}; }
};

/// The estimated box size (pixels) of one line of text in the report's sans
/// font: a generous average advance per character so that the estimate is
/// rather too wide than too narrow.
struct TextSize {
  double width = 0.0, height = 0.0;
};
TextSize EstimateTextSize(const std::string& text, double font_px, bool bold);

/// Places labels one after another inside a plot of `width` x `height`
/// pixels whose drawn lines are `lines`; each placed label becomes an
/// obstacle for the next.
class LabelPlacer {
 public:
  LabelPlacer(double width, double height, std::vector<PixelSegment> lines);
  /// The box of a label of `size` placed `gap_px` beyond `end` along
  /// `outward` (any length, not zero), or, where that spot is taken, along
  /// the first direction turned up to 90 degrees either way (and then
  /// further out) that is clear; where none is, the one crossing least.
  LabelBox PlaceBeyond(PixelPoint end, PixelPoint outward, TextSize size, double gap_px);
  /// Like PlaceBeyond, trying each (end, outward) in turn before turning any.
  LabelBox PlaceBeyondAny(const std::vector<std::pair<PixelPoint, PixelPoint>>& ends, TextSize size,
                          double gap_px);
  /// How badly `box` runs into the lines, the placed labels and the plot's
  /// edges: 1 per line crossed, kLabelOrEdgeWeight per label or edge (text
  /// over text, or over the axes, is worse than a line under a halo).
  int Collisions(const LabelBox& box) const;
  /// The sum of Collisions over the labels placed, each when it was placed.
  int PlacedCollisions() const { return placed_collisions_; }
  static constexpr int kLabelOrEdgeWeight = 10;

 private:
  double width_, height_;
  std::vector<PixelSegment> lines_;
  std::vector<LabelBox> placed_;
  int placed_collisions_ = 0;
};

/// The box of `size` whose nearest side lies `gap_px` beyond `end` along the
/// unit direction `unit`.
LabelBox BoxBeyond(PixelPoint end, PixelPoint unit, TextSize size, double gap_px);
/// Whether the segment crosses or touches the box grown by `pad_px`.
bool SegmentMeetsBox(const PixelSegment& s, const LabelBox& box, double pad_px);

/// The white halo of a Vega-Lite text layer: the same texts, drawn just
/// before it in white with a wide white stroke. (Vega writes no SVG
/// paint-order, so the halo is its own layer under the text.)
nlohmann::ordered_json HaloLayer(const nlohmann::ordered_json& text_layer);
/// `text_layer` appended to `layers` with its halo before it.
void AddHaloedText(nlohmann::ordered_json& layers, const nlohmann::ordered_json& text_layer);

}  // namespace sssp::sweep
