// panel.hpp (private): the brain panel (overlay.hpp) as plain geometry: coloured triangles
// (rectangles, heat-map cells, the font's pixel runs) and line segments (the plots), in panel
// pixels from the top-left corner, for the renderer to upload and draw in one call each.
#pragma once

#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "lighting.hpp"
#include "playful/render/overlay.hpp"

namespace playful::render::detail {

// floats per vertex: x, y (pixels, y down), r, g, b
inline constexpr int kPanelFloats = 5;

// the most plots a panel lays out
inline constexpr std::size_t kMaxPanelPlots = 8;

// the heat map's colour of a value t in [-1, 1] (clamped): blue, white at 0, red
Rgb heat_colour(double t);

// builds a panel's triangles and lines; the vectors grow to the largest panel once and are
// reused, so a steady run allocates nothing per frame
class PanelGeometry {
 public:
  PanelGeometry();
  // the panel of width x height pixels showing `data`
  void build(int width, int height, const OverlayData& data);
  // triangles, kPanelFloats per vertex
  std::span<const float> triangles() const { return triangles_; }
  // line segments, two vertices each
  std::span<const float> lines() const { return lines_; }

 private:
  void rect(float x, float y, float w, float h, Rgb c);
  // a rectangle whose colour runs linearly from `top` to `bottom`
  void gradient(float x, float y, float w, float h, Rgb top, Rgb bottom);
  void line(float x0, float y0, float x1, float y1, Rgb c);
  // text at (x, y) (its top-left), each font pixel scale x scale; returns its width
  int text(int x, int y, int scale, std::string_view s, Rgb c);
  void heat_map(const OverlayMatrix& m, const OverlayLayout& layout);
  void plot(const OverlayPlot& p, const PanelRect& box);
  std::vector<float> triangles_;
  std::vector<float> lines_;
  std::array<PanelRect, kMaxPanelPlots> boxes_{};
};

}  // namespace playful::render::detail
