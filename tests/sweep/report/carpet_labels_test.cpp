// The carpet plot's labels of the mission's grid (GLOW over payload and
// liftoff T/W, max_q_psf<=850): the first T/W label ("liftoff T/W = 1.2")
// sat at the lower-left end of its line across the dashed constraint and
// the 1.3 line, the other T/W values touched the payload line beside them,
// and the constraint's name crossed the payload = 50000 lb line. Each label
// now lies beyond its line's end, outside the carpet, clear of every line,
// over a white halo.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sweep/report/charts.h"
#include "sweep/report/label_placement.h"

namespace sssp {
namespace {

using sweep::Json;
using sweep::LabelBox;
using sweep::PixelPoint;
using sweep::PixelSegment;

// GLOW (lb) of the mission's grid at payload 30000 .. 50000 lb (i) and
// liftoff T/W 1.2 .. 1.5 (j), as the study stores them (rounded to 1 lb).
sweep::GridData MissionGlow() {
  sweep::GridData g;
  g.a_name = "payload_lb";
  g.b_name = "liftoff_tw";
  g.metric = "glow_lb";
  g.a_label = "payload (lb)";
  g.b_label = "liftoff T/W (-)";
  g.metric_label = "GLOW (lb)";
  g.a = {30000, 35000, 40000, 45000, 50000};
  g.b = {1.2, 1.3, 1.4, 1.5};
  const double glow[5][4] = {{3239976, 3195340, 3205369, 3250739},
                             {3408338, 3362443, 3373105, 3421029},
                             {3576001, 3528055, 3539411, 3589922},
                             {3742328, 3692375, 3703476, 3757313},
                             {3907418, 3855501, 3867316, 3923872}};
  for (size_t i = 0; i < 5; ++i) {
    g.m.emplace_back();
    g.outcome.emplace_back();
    for (size_t j = 0; j < 4; ++j) {
      g.m[i].push_back(glow[i][j]);
      g.outcome[i].push_back("converged");
    }
  }
  return g;
}

// A constraint met at T/W 1.2 and not from 1.3 on: its contour runs through
// the first column of cells, from the bottom edge to the top, as the
// mission's max_q_psf<=850 does.
sweep::CarpetConstraints MaxQ() {
  sweep::CarpetConstraints c;
  c.texts = {"max_q_psf<=850"};
  c.margins.assign(1, std::vector<std::vector<double>>(5, std::vector<double>(4)));
  for (size_t i = 0; i < 5; ++i)
    for (size_t j = 0; j < 4; ++j) c.margins[0][i][j] = 30.0 - 100.0 * j - 2.0 * i;
  return c;
}

// The plot's pixels as Vega draws them: the spec's width, height and x
// domain, and the y domain "nice" makes of 3,195,340 .. 3,923,872 lb (ticks
// of 100,000 lb: 3,100,000 to 4,000,000, as the figure's axis reads).
struct Frame {
  double width, height, x_low, x_high;
  double y_low = 3.1e6, y_high = 4.0e6;
  PixelPoint At(double x, double y) const {
    return {(x - x_low) / (x_high - x_low) * width,
            height - (y - y_low) / (y_high - y_low) * height};
  }
};

Frame FrameOf(const Json& spec) {
  const Json& domain = spec["layer"][1]["encoding"]["x"]["scale"]["domain"];
  return {spec["width"].get<double>(), spec["height"].get<double>(), domain[0].get<double>(),
          domain[1].get<double>()};
}

const Json& LayerOfMark(const Json& spec, const std::string& type) {
  for (const Json& layer : spec["layer"])
    if (layer["mark"]["type"] == type) return layer;
  ADD_FAILURE() << "no " << type << " layer";
  return spec;
}

// The drawn text layers (not their halos).
std::vector<Json> TextLayers(const Json& spec) {
  std::vector<Json> texts;
  for (const Json& layer : spec["layer"])
    if (layer["mark"]["type"] == "text" && !layer["mark"].contains("stroke"))
      texts.push_back(layer);
  return texts;
}

// A label's box from its anchor, its pixel offset and a plain estimate of
// its text (0.6 em a character, 1.1 em high).
LabelBox BoxOf(const Frame& frame, const Json& label, double font_px) {
  EXPECT_TRUE(label.contains("dx") && label.contains("dy")) << label.dump();
  const PixelPoint anchor = frame.At(label["x"], label["y"]);
  const PixelPoint c{anchor.x + label.value("dx", 0.0), anchor.y + label.value("dy", 0.0)};
  const double w = 0.6 * font_px * label["text"].get<std::string>().size(), h = 1.1 * font_px;
  return {c.x - w / 2, c.y - h / 2, c.x + w / 2, c.y + h / 2};
}

std::vector<PixelSegment> Lines(const Frame& frame, const Json& spec) {
  std::vector<PixelSegment> segments;
  const Json& points = LayerOfMark(spec, "line")["data"]["values"];
  for (size_t k = 1; k < points.size(); ++k) {
    if (points[k]["line"] != points[k - 1]["line"]) continue;
    segments.push_back({frame.At(points[k - 1]["x"], points[k - 1]["y"]),
                        frame.At(points[k]["x"], points[k]["y"])});
  }
  for (const Json& c : LayerOfMark(spec, "rule")["data"]["values"])
    segments.push_back({frame.At(c["x"], c["y"]), frame.At(c["x2"], c["y2"])});
  return segments;
}

// Whether p lies inside the convex hull of the carpet's nodes: exactly when
// no line through two nodes has every node on one side and p on the other.
bool InsideHull(const std::vector<PixelPoint>& nodes, PixelPoint p) {
  for (size_t s = 0; s < nodes.size(); ++s) {
    for (size_t t = 0; t < nodes.size(); ++t) {
      if (s == t) continue;
      const auto side = [&](PixelPoint q) {
        return (nodes[t].x - nodes[s].x) * (q.y - nodes[s].y) -
               (nodes[t].y - nodes[s].y) * (q.x - nodes[s].x);
      };
      bool all_left = true;
      for (const PixelPoint& q : nodes) all_left = all_left && side(q) >= -1e-9;
      if (all_left && side(p) < 0) return false;
    }
  }
  return true;
}

TEST(CarpetLabels, EveryTextIsDrawnOverAWhiteHalo) {
  const Json spec = sweep::CarpetSpec("Carpet plot: GLOW (lb)", MissionGlow(), MaxQ());
  const Json& layers = spec["layer"];
  int texts = 0;
  for (size_t k = 0; k < layers.size(); ++k) {
    const Json& mark = layers[k]["mark"];
    if (mark["type"] != "text" || mark.contains("stroke")) continue;
    ++texts;
    ASSERT_GT(k, 0u);
    const Json& halo = layers[k - 1];
    EXPECT_EQ(halo["mark"]["type"], "text");
    EXPECT_EQ(halo["mark"].value("stroke", ""), "white") << "text layer " << k << " has no halo";
    EXPECT_GE(halo["mark"].value("strokeWidth", 0.0), 3.0);
    EXPECT_EQ(halo["data"], layers[k]["data"]) << "the halo draws the same texts";
    EXPECT_EQ(halo["encoding"]["text"], layers[k]["encoding"]["text"]);
  }
  EXPECT_GE(texts, 2) << "the lines' labels and the constraint's name";
}

TEST(CarpetLabels, TheSecondFamilyNamesItsVariableOnceAndItsValuesAlone) {
  const Json spec = sweep::CarpetSpec("Carpet plot: GLOW (lb)", MissionGlow(), MaxQ());
  int named = 0, values = 0;
  for (const Json& layer : TextLayers(spec)) {
    for (const Json& label : layer["data"]["values"]) {
      if (label.value("family", "") != "b") continue;
      const std::string text = label["text"];
      if (text.find("liftoff T/W") != std::string::npos) {
        ++named;
        EXPECT_EQ(text.find('='), std::string::npos) << text;
      } else {
        ++values;
        EXPECT_NO_THROW((void)std::stod(text)) << text;
      }
    }
  }
  EXPECT_EQ(named, 1);
  EXPECT_EQ(values, 4);
}

// Every line's label lies beyond its end point (the side the line leaves
// the carpet), outside the carpet's hull, and no label box meets a line.
TEST(CarpetLabels, LineEndLabelsLieBeyondTheirEndsOutsideTheCarpetClearOfLines) {
  const Json spec = sweep::CarpetSpec("Carpet plot: GLOW (lb)", MissionGlow(), MaxQ());
  const Frame frame = FrameOf(spec);
  std::vector<PixelPoint> nodes;
  for (const Json& n : LayerOfMark(spec, "point")["data"]["values"])
    nodes.push_back(frame.At(n["x"], n["y"]));
  const Json& points = LayerOfMark(spec, "line")["data"]["values"];
  const std::vector<PixelSegment> lines = Lines(frame, spec);
  int ends = 0;
  for (const Json& layer : TextLayers(spec)) {
    for (const Json& label : layer["data"]["values"]) {
      const LabelBox box = BoxOf(frame, label, layer["mark"]["fontSize"].get<double>());
      for (const PixelSegment& s : lines)
        EXPECT_FALSE(sweep::SegmentMeetsBox(s, box, 0.0)) << label["text"] << " meets a line";
      const std::string text = label["text"];
      if (label.value("family", "").empty() || text.find("liftoff T/W") != std::string::npos)
        continue;  // the constraint's name and the family's name label no end
      // The line this label ends: the one with a first or last node at its anchor.
      for (size_t k = 0; k < points.size(); ++k) {
        if (points[k]["x"] != label["x"] || points[k]["y"] != label["y"]) continue;
        if (points[k]["family"] != label["family"]) continue;
        const bool first = k == 0 || points[k - 1]["line"] != points[k]["line"];
        const bool last = k + 1 == points.size() || points[k + 1]["line"] != points[k]["line"];
        if (!first && !last) continue;
        const Json& next = points[first ? k + 1 : k - 1];
        const PixelPoint end = frame.At(points[k]["x"], points[k]["y"]);
        const PixelPoint before = frame.At(next["x"], next["y"]);
        const PixelPoint centre = box.Centre();
        EXPECT_GT((centre.x - end.x) * (end.x - before.x) + (centre.y - end.y) * (end.y - before.y),
                  0.0)
            << text << " is not beyond its line's end";
        EXPECT_FALSE(InsideHull(nodes, centre)) << text << " sits inside the carpet";
        ++ends;
        break;
      }
    }
  }
  EXPECT_EQ(ends, 9) << "five payload lines and four T/W lines, each labelled at an end";
}

TEST(LabelPlacer, ALabelTurnsAsideFromALineAcrossItsOutwardSpot) {
  // A vertical line 30 px right of the end: straight on (right) is taken.
  sweep::LabelPlacer placer(400, 200, {{{130, 0}, {130, 200}}});
  const sweep::TextSize size{40, 12};
  const LabelBox box = placer.PlaceBeyond({100, 100}, {1, 0}, size, 6);
  EXPECT_EQ(placer.PlacedCollisions(), 0) << "a clear spot was found";
  EXPECT_GT(box.Centre().x, 100.0) << "still on the outward side";
  EXPECT_LT(box.right, 130.0 + 1e-9);
  EXPECT_TRUE(sweep::SegmentMeetsBox({{0, 0}, {10, 10}}, {5, 5, 6, 6}, 0.0));
  EXPECT_FALSE(sweep::SegmentMeetsBox({{0, 0}, {10, 0}}, {0, 5, 10, 6}, 0.0));
}

}  // namespace
}  // namespace sssp
