// overlay.hpp: the brain panel (--overlay) the renderer draws beside the 3-D view: a matrix as a
// heat map, time series as line plots, a label, all from plain data (the render layer knows
// nothing of the controller), with a small built-in bitmap font for the text.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "playful/params.hpp"

namespace playful::render {

/// The panel's settings, bound as "overlay.*".
struct OverlayConfig {
  /// panel width, pixels, added to the frame's width on its right (even, for the video)
  int width = 320;
  /// the plots show the last this much simulated time, s
  double history_s = 10.0;

  /// Throws InputError naming the first bad member (its full key under `prefix`) and its value.
  void validate(const std::string& prefix = "overlay") const;
  /// Declares every member in `table` as "<prefix>.<member>".
  void bind(ParamTable& table, const std::string& prefix = "overlay");
};

/// A matrix shown as a heat map: red positive, blue negative, white zero, symmetric about 0.
struct OverlayMatrix {
  std::string_view name;           ///< its caption, e.g. "C"
  std::span<const double> values;  ///< rows x cols entries, row-major; empty: no matrix
  int rows = 0;                    ///< rows (drawn top to bottom)
  int cols = 0;                    ///< columns (drawn left to right)
  /// the entry drawn fully red (its negative fully blue); 0: the largest |entry|
  double scale = 0;
};

/// Time series of one plot: a ring buffer of samples, each `channels` values, plotted oldest
/// (left) to newest (right) over the plot's width, one colour per channel.
struct OverlayPlot {
  std::string_view name;        ///< its caption, e.g. "sensors"
  std::span<const float> ring;  ///< capacity x channels values, slot-major
  int channels = 0;             ///< values per sample
  int capacity = 0;             ///< slots in the ring; the plot's width holds capacity - 1 gaps
  int count = 0;                ///< slots filled (at most capacity)
  int newest = 0;               ///< the slot of the newest sample
  bool autoscale = false;       ///< scale to the shown samples' range instead of [lo, hi]
  float lo = -1;                ///< bottom of the value axis (without autoscale)
  float hi = 1;                 ///< top of the value axis (without autoscale)
  float weight = 1;             ///< this plot's share of the plots' height, relative
};

/// Everything the panel shows in one frame. Views only: the caller keeps the data alive and
/// unchanged during Renderer::render.
struct OverlayData {
  std::string_view label;              ///< a line of text at the top (the mode label)
  OverlayMatrix matrix;                ///< the heat map
  std::span<const OverlayPlot> plots;  ///< the plots, top to bottom
  double history_s = 10.0;             ///< the time the plots' width spans, s (its caption)
};

/// A rectangle of the panel, pixels from its top-left corner: columns x .. x + w - 1, rows
/// y .. y + h - 1.
struct PanelRect {
  int x = 0;  ///< left column
  int y = 0;  ///< top row
  int w = 0;  ///< width
  int h = 0;  ///< height
};

/// Where the panel's parts go, for a panel of the given size and data (what the renderer
/// draws, and what tests look at).
struct OverlayLayout {
  PanelRect label;                  ///< the label line (text at twice the font size)
  PanelRect heat_map;               ///< the matrix cells: cell x cell pixels each
  int cell = 0;                     ///< a heat-map cell's side, pixels
  PanelRect colour_bar;             ///< the colour scale beside the heat map
  std::span<const PanelRect> plot;  ///< each plot's box (its inside; the caption is above it)
};

/// The layout of `data` in a panel of width x height pixels. `plots` receives the boxes (as
/// many as data.plots, at most its size); the result's `plot` views its first entries.
OverlayLayout overlay_layout(int width, int height, const OverlayData& data,
                             std::span<PanelRect> plots);

/// The built-in font's glyphs: 5 x 7 pixels, one advance of 6; rows top first, bit 4 leftmost.
/// ASCII 32 (space) to 126 (~); other characters are drawn as '?'.
namespace font {
inline constexpr int kWidth = 5;    ///< glyph width, pixels
inline constexpr int kHeight = 7;   ///< glyph height, pixels
inline constexpr int kAdvance = 6;  ///< distance between glyphs, pixels
/// the 7 row bit masks of character `c`
std::span<const unsigned char, 7> glyph(char c);
}  // namespace font

}  // namespace playful::render
