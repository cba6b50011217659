// overlay.cpp: the brain panel's settings, its layout, the built-in 5 x 7 font, and the panel as
// geometry (panel.hpp) that the renderer draws. No GL here.
#include "playful/render/overlay.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "panel.hpp"

namespace playful::render {

namespace {

// the font: 95 glyphs, ASCII 32 to 126, drawn for this project; rows top first, bit 4 leftmost
constexpr std::array<std::array<unsigned char, 7>, 95> kGlyphs = {{
    {{0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}},  // space
    {{0x04, 0x04, 0x04, 0x04, 0x04, 0x00, 0x04}},  // !
    {{0x0A, 0x0A, 0x0A, 0x00, 0x00, 0x00, 0x00}},  // "
    {{0x0A, 0x0A, 0x1F, 0x0A, 0x1F, 0x0A, 0x0A}},  // #
    {{0x04, 0x0F, 0x14, 0x0E, 0x05, 0x1E, 0x04}},  // $
    {{0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}},  // %
    {{0x0C, 0x12, 0x14, 0x08, 0x15, 0x12, 0x0D}},  // &
    {{0x04, 0x04, 0x04, 0x00, 0x00, 0x00, 0x00}},  // quote
    {{0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},  // (
    {{0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},  // )
    {{0x00, 0x04, 0x15, 0x0E, 0x15, 0x04, 0x00}},  // *
    {{0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},  // +
    {{0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08}},  // ,
    {{0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},  // -
    {{0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},  // .
    {{0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}},  // /
    {{0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},  // 0
    {{0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},  // 1
    {{0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},  // 2
    {{0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},  // 3
    {{0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},  // 4
    {{0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},  // 5
    {{0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},  // 6
    {{0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},  // 7
    {{0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},  // 8
    {{0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},  // 9
    {{0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},  // :
    {{0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x04, 0x08}},  // ;
    {{0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02}},  // <
    {{0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},  // =
    {{0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08}},  // >
    {{0x0E, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04}},  // ?
    {{0x0E, 0x11, 0x01, 0x0D, 0x15, 0x15, 0x0E}},  // @
    {{0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},  // A
    {{0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},  // B
    {{0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}},  // C
    {{0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},  // D
    {{0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},  // E
    {{0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},  // F
    {{0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}},  // G
    {{0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},  // H
    {{0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},  // I
    {{0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},  // J
    {{0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}},  // K
    {{0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},  // L
    {{0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}},  // M
    {{0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},  // N
    {{0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},  // O
    {{0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},  // P
    {{0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}},  // Q
    {{0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},  // R
    {{0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},  // S
    {{0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},  // T
    {{0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},  // U
    {{0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},  // V
    {{0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}},  // W
    {{0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},  // X
    {{0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}},  // Y
    {{0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},  // Z
    {{0x0E, 0x08, 0x08, 0x08, 0x08, 0x08, 0x0E}},  // [
    {{0x00, 0x10, 0x08, 0x04, 0x02, 0x01, 0x00}},  // backslash
    {{0x0E, 0x02, 0x02, 0x02, 0x02, 0x02, 0x0E}},  // ]
    {{0x04, 0x0A, 0x11, 0x00, 0x00, 0x00, 0x00}},  // ^
    {{0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F}},  // _
    {{0x08, 0x04, 0x02, 0x00, 0x00, 0x00, 0x00}},  // `
    {{0x00, 0x00, 0x0E, 0x01, 0x0F, 0x11, 0x0F}},  // a
    {{0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x1E}},  // b
    {{0x00, 0x00, 0x0E, 0x10, 0x10, 0x11, 0x0E}},  // c
    {{0x01, 0x01, 0x0D, 0x13, 0x11, 0x11, 0x0F}},  // d
    {{0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},  // e
    {{0x06, 0x09, 0x08, 0x1C, 0x08, 0x08, 0x08}},  // f
    {{0x00, 0x00, 0x0F, 0x11, 0x0F, 0x01, 0x0E}},  // g
    {{0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x11}},  // h
    {{0x04, 0x00, 0x0C, 0x04, 0x04, 0x04, 0x0E}},  // i
    {{0x02, 0x00, 0x06, 0x02, 0x02, 0x12, 0x0C}},  // j
    {{0x10, 0x10, 0x12, 0x14, 0x18, 0x14, 0x12}},  // k
    {{0x0C, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},  // l
    {{0x00, 0x00, 0x1A, 0x15, 0x15, 0x11, 0x11}},  // m
    {{0x00, 0x00, 0x16, 0x19, 0x11, 0x11, 0x11}},  // n
    {{0x00, 0x00, 0x0E, 0x11, 0x11, 0x11, 0x0E}},  // o
    {{0x00, 0x00, 0x1E, 0x11, 0x1E, 0x10, 0x10}},  // p
    {{0x00, 0x00, 0x0D, 0x13, 0x0F, 0x01, 0x01}},  // q
    {{0x00, 0x00, 0x16, 0x19, 0x10, 0x10, 0x10}},  // r
    {{0x00, 0x00, 0x0E, 0x10, 0x0E, 0x01, 0x1E}},  // s
    {{0x08, 0x08, 0x1C, 0x08, 0x08, 0x09, 0x06}},  // t
    {{0x00, 0x00, 0x11, 0x11, 0x11, 0x13, 0x0D}},  // u
    {{0x00, 0x00, 0x11, 0x11, 0x11, 0x0A, 0x04}},  // v
    {{0x00, 0x00, 0x11, 0x11, 0x15, 0x15, 0x0A}},  // w
    {{0x00, 0x00, 0x11, 0x0A, 0x04, 0x0A, 0x11}},  // x
    {{0x00, 0x00, 0x11, 0x11, 0x0F, 0x01, 0x0E}},  // y
    {{0x00, 0x00, 0x1F, 0x02, 0x04, 0x08, 0x1F}},  // z
    {{0x02, 0x04, 0x04, 0x08, 0x04, 0x04, 0x02}},  // {
    {{0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},  // |
    {{0x08, 0x04, 0x04, 0x02, 0x04, 0x04, 0x08}},  // }
    {{0x00, 0x00, 0x08, 0x15, 0x02, 0x00, 0x00}},  // ~
}};

// the layout's spacing, pixels: the margin, a caption line (the font's height and a gap), the
// gap between plots, and the colour bar with its labels beside the heat map
constexpr int kPad = 8;
constexpr int kCaption = font::kHeight + 3;
constexpr int kPlotGap = 4;
constexpr int kBarGap = 6;
constexpr int kBarWidth = 8;
constexpr int kBarReserve = kBarGap + kBarWidth + 4 + 6 * font::kAdvance;
// the heat map takes at most this fraction of the panel's height
constexpr double kHeatShare = 0.36;

// the panel's colours
constexpr detail::Rgb kBackground{0.10f, 0.11f, 0.13f};
constexpr detail::Rgb kPlotBackground{0.15f, 0.16f, 0.19f};
constexpr detail::Rgb kGrid{0.36f, 0.37f, 0.42f};
constexpr detail::Rgb kText{0.95f, 0.95f, 0.95f};
constexpr detail::Rgb kCaptionText{0.72f, 0.73f, 0.76f};
// the channels' colours, repeated past the twelfth
constexpr std::array<detail::Rgb, 12> kPalette = {{{0.12f, 0.47f, 0.71f},
                                                   {1.00f, 0.50f, 0.05f},
                                                   {0.17f, 0.63f, 0.17f},
                                                   {0.84f, 0.15f, 0.16f},
                                                   {0.58f, 0.40f, 0.74f},
                                                   {0.55f, 0.34f, 0.29f},
                                                   {0.89f, 0.47f, 0.76f},
                                                   {0.60f, 0.60f, 0.60f},
                                                   {0.74f, 0.74f, 0.13f},
                                                   {0.09f, 0.75f, 0.81f},
                                                   {0.99f, 0.85f, 0.40f},
                                                   {0.65f, 0.85f, 0.33f}}};

// the text snprintf wrote into `buf`, cut where it was truncated (k: what it returned)
template <std::size_t N>
std::string_view written(const char (&buf)[N], int k) {
  return {buf, static_cast<std::size_t>(std::clamp(k, 0, static_cast<int>(N) - 1))};
}

// the matrix's side in cells (0: no matrix)
int matrix_cells(const OverlayMatrix& m) {
  if (m.rows <= 0 || m.cols <= 0 ||
      m.values.size() < static_cast<std::size_t>(m.rows) * static_cast<std::size_t>(m.cols))
    return 0;
  return std::max(m.rows, m.cols);
}

// the slot of the sample `age` steps before the newest
int slot_of(const OverlayPlot& p, int age) {
  return ((p.newest - age) % p.capacity + p.capacity) % p.capacity;
}

// a plot that can be drawn: its ring holds capacity x channels values
bool drawable(const OverlayPlot& p) {
  return p.channels > 0 && p.capacity > 0 && p.count > 0 && p.count <= p.capacity &&
         p.ring.size() >=
             static_cast<std::size_t>(p.capacity) * static_cast<std::size_t>(p.channels);
}

}  // namespace

void OverlayConfig::validate(const std::string& prefix) const { validate_bound(*this, prefix); }

void OverlayConfig::bind(ParamTable& t, const std::string& p) {
  t.integer(p + ".width", width, {120, 4096}, "pixel",
            "width of the brain panel (--overlay) added to the frame's right; even");
  t.real(p + ".history_s", history_s, {0.1, 3600}, "s",
         "the panel's plots show the last this much simulated time");
  // the video needs an even frame width, and the panel keeps the view's parity
  t.check([this, p] {
    if (width % 2 != 0) throw InputError(p + ".width: " + std::to_string(width) + " is not even");
  });
}

std::span<const unsigned char, 7> font::glyph(char c) {
  const int code = static_cast<unsigned char>(c);
  const int i = code >= 32 && code <= 126 ? code - 32 : '?' - 32;
  return kGlyphs[static_cast<std::size_t>(i)];
}

OverlayLayout overlay_layout(int width, int height, const OverlayData& data,
                             std::span<PanelRect> plots) {
  OverlayLayout l;
  // the label at twice the font's size, then the matrix's caption and its cells
  l.label = {kPad, kPad, width - 2 * kPad, 2 * font::kHeight};
  int y = kPad + l.label.h + kPad + kCaption;
  const int n = matrix_cells(data.matrix);
  const int side =
      std::max(0, std::min(width - 2 * kPad - kBarReserve, static_cast<int>(kHeatShare * height)));
  l.cell = n > 0 ? std::max(1, side / n) : 0;
  l.heat_map = {kPad, y, n > 0 ? l.cell * data.matrix.cols : 0,
                n > 0 ? l.cell * data.matrix.rows : 0};
  l.colour_bar = {kPad + l.heat_map.w + kBarGap, y, n > 0 ? kBarWidth : 0, l.heat_map.h};
  y += l.heat_map.h + kPad;
  // the plots share what is left by their weights, each an odd number of rows high so that the
  // middle of its value axis is a pixel row
  const std::size_t count = std::min(data.plots.size(), plots.size());
  double weights = 0;
  for (std::size_t i = 0; i < count; ++i) weights += std::max(0.0f, data.plots[i].weight);
  const int avail = height - kPad - y - static_cast<int>(count) * (kCaption + kPlotGap) + kPlotGap;
  for (std::size_t i = 0; i < count; ++i) {
    const double share = weights > 0 ? std::max(0.0f, data.plots[i].weight) / weights : 0;
    int h = static_cast<int>(std::floor(std::max(0, avail) * share));
    if (h % 2 == 0) --h;
    h = std::max(h, 1);
    plots[i] = {kPad, y + kCaption, width - 2 * kPad, h};
    y = plots[i].y + h + kPlotGap;
  }
  l.plot = plots.first(count);
  return l;
}

namespace detail {

Rgb heat_colour(double t) {
  constexpr Rgb red{0.84f, 0.13f, 0.13f};
  constexpr Rgb blue{0.13f, 0.30f, 0.82f};
  if (!std::isfinite(t)) return kGrid;
  const float a = static_cast<float>(std::min(1.0, std::abs(t)));
  const Rgb& end = t >= 0 ? red : blue;
  return {1 + a * (end.r - 1), 1 + a * (end.g - 1), 1 + a * (end.b - 1)};
}

PanelGeometry::PanelGeometry() {
  // enough for a 25 x 25 matrix, the captions and four plots of 12 channels over 250 samples
  triangles_.reserve(64 * 1024);
  lines_.reserve(256 * 1024);
}

void PanelGeometry::rect(float x, float y, float w, float h, Rgb c) {
  const float v[6][2] = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y}, {x + w, y + h}, {x, y + h}};
  for (const auto& p : v) triangles_.insert(triangles_.end(), {p[0], p[1], c.r, c.g, c.b});
}

void PanelGeometry::gradient(float x, float y, float w, float h, Rgb top, Rgb bottom) {
  const float v[6][2] = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y}, {x + w, y + h}, {x, y + h}};
  for (const auto& p : v) {
    const Rgb& c = p[1] == y ? top : bottom;
    triangles_.insert(triangles_.end(), {p[0], p[1], c.r, c.g, c.b});
  }
}

void PanelGeometry::line(float x0, float y0, float x1, float y1, Rgb c) {
  lines_.insert(lines_.end(), {x0, y0, c.r, c.g, c.b, x1, y1, c.r, c.g, c.b});
}

int PanelGeometry::text(int x, int y, int scale, std::string_view s, Rgb c) {
  // each glyph row's runs of set pixels become one rectangle
  int cx = x;
  for (char ch : s) {
    const auto rows = font::glyph(ch);
    for (int r = 0; r < font::kHeight; ++r) {
      int col = 0;
      while (col < font::kWidth) {
        if (!(rows[static_cast<std::size_t>(r)] & (0x10 >> col))) {
          ++col;
          continue;
        }
        int end = col;
        while (end < font::kWidth && (rows[static_cast<std::size_t>(r)] & (0x10 >> end))) ++end;
        rect(static_cast<float>(cx + col * scale), static_cast<float>(y + r * scale),
             static_cast<float>((end - col) * scale), static_cast<float>(scale), c);
        col = end;
      }
    }
    cx += font::kAdvance * scale;
  }
  return cx - x;
}

void PanelGeometry::build(int width, int height, const OverlayData& data) {
  triangles_.clear();
  lines_.clear();
  rect(0, 0, static_cast<float>(width), static_cast<float>(height), kBackground);
  const OverlayLayout layout = overlay_layout(width, height, data, boxes_);
  // the label, as much of it as fits, and the plots' time span at the right
  char buf[48];
  const int span = std::snprintf(buf, sizeof buf, "last %g s", data.history_s);
  const int span_w = static_cast<int>(written(buf, span).size()) * font::kAdvance;
  const int fits = std::max(0, (layout.label.w - span_w - font::kAdvance) / (2 * font::kAdvance));
  text(layout.label.x, layout.label.y, 2, data.label.substr(0, static_cast<std::size_t>(fits)),
       kText);
  text(width - kPad - span_w, layout.label.y + font::kHeight / 2, 1, written(buf, span),
       kCaptionText);
  heat_map(data.matrix, layout);
  for (std::size_t i = 0; i < layout.plot.size(); ++i) plot(data.plots[i], layout.plot[i]);
}

void PanelGeometry::heat_map(const OverlayMatrix& m, const OverlayLayout& layout) {
  const PanelRect& map = layout.heat_map;
  char buf[48];
  const int y_caption = map.y - kCaption;
  if (matrix_cells(m) == 0) {
    const int k = std::snprintf(buf, sizeof buf, "%.*s: none", static_cast<int>(m.name.size()),
                                m.name.data());
    text(kPad, y_caption, 1, written(buf, k), kCaptionText);
    return;
  }
  // the scale: the given one, or the largest entry
  const std::size_t entries = static_cast<std::size_t>(m.rows) * static_cast<std::size_t>(m.cols);
  double s = m.scale;
  if (!(s > 0)) {
    s = 0;
    for (std::size_t i = 0; i < entries; ++i)
      if (std::isfinite(m.values[i])) s = std::max(s, std::abs(m.values[i]));
    if (!(s > 0)) s = 1;
  }
  int k = std::snprintf(buf, sizeof buf, "%.*s  %dx%d", static_cast<int>(m.name.size()),
                        m.name.data(), m.rows, m.cols);
  text(kPad, y_caption, 1, written(buf, k), kCaptionText);
  // the cells, row by row from the top
  const float cell = static_cast<float>(layout.cell);
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c)
      rect(static_cast<float>(map.x) + c * cell, static_cast<float>(map.y) + r * cell, cell, cell,
           heat_colour(m.values[static_cast<std::size_t>(r * m.cols + c)] / s));
  // the colour bar, +s at the top to -s at the bottom (the map is linear on either side of 0: two
  // gradients), and its three labels
  const PanelRect& bar = layout.colour_bar;
  const float half = 0.5f * static_cast<float>(bar.h);
  gradient(static_cast<float>(bar.x), static_cast<float>(bar.y), static_cast<float>(bar.w), half,
           heat_colour(1), heat_colour(0));
  gradient(static_cast<float>(bar.x), static_cast<float>(bar.y) + half, static_cast<float>(bar.w),
           half, heat_colour(0), heat_colour(-1));
  const int lx = bar.x + bar.w + 4;
  k = std::snprintf(buf, sizeof buf, "+%.3g", s);
  text(lx, bar.y, 1, written(buf, k), kCaptionText);
  text(lx, bar.y + (bar.h - font::kHeight) / 2, 1, "0", kCaptionText);
  k = std::snprintf(buf, sizeof buf, "-%.3g", s);
  text(lx, bar.y + bar.h - font::kHeight, 1, written(buf, k), kCaptionText);
}

void PanelGeometry::plot(const OverlayPlot& p, const PanelRect& box) {
  rect(static_cast<float>(box.x), static_cast<float>(box.y), static_cast<float>(box.w),
       static_cast<float>(box.h), kPlotBackground);
  const bool ok = drawable(p);
  // the value axis: fixed, or the shown samples' range
  double lo = p.lo, hi = p.hi;
  if (p.autoscale && ok) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (int a = 0; a < p.count; ++a)
      for (int c = 0; c < p.channels; ++c) {
        const double v = p.ring[static_cast<std::size_t>(slot_of(p, a) * p.channels + c)];
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      }
    if (!(lo <= hi)) lo = -1, hi = 1;
    if (hi - lo < 1e-9 * std::max(1.0, std::abs(hi))) {
      const double d = 0.1 * std::abs(hi) + 1e-6;
      lo -= d;
      hi += d;
    }
  }
  if (!(hi > lo)) lo = -1, hi = 1;
  // the caption: name (and the newest value of a single channel) left, the range right
  char buf[64];
  int k = 0;
  if (ok && p.channels == 1)
    k = std::snprintf(buf, sizeof buf, "%.*s %.4g", static_cast<int>(p.name.size()), p.name.data(),
                      static_cast<double>(p.ring[static_cast<std::size_t>(slot_of(p, 0))]));
  else
    k = std::snprintf(buf, sizeof buf, "%.*s", static_cast<int>(p.name.size()), p.name.data());
  const int y_caption = box.y - kCaption;
  text(box.x, y_caption, 1, written(buf, k), kText);
  k = std::snprintf(buf, sizeof buf, "[%.3g, %.3g]", lo, hi);
  text(box.x + box.w - static_cast<int>(written(buf, k).size()) * font::kAdvance, y_caption, 1,
       written(buf, k), kCaptionText);
  // values to pixel centres: the axis spans rows y .. y + h - 1, the time columns x .. x + w - 1
  auto ymap = [&](double v) {
    v = std::clamp(v, lo, hi);
    return static_cast<float>(box.y + (hi - v) / (hi - lo) * (box.h - 1) + 0.5);
  };
  auto xmap = [&](int age) {
    const double f =
        p.capacity > 1 ? static_cast<double>(p.capacity - 1 - age) / (p.capacity - 1) : 1.0;
    return static_cast<float>(box.x + f * (box.w - 1) + 0.5);
  };
  if (lo < 0 && hi > 0) {
    const float yz = ymap(0);
    line(static_cast<float>(box.x), yz, static_cast<float>(box.x + box.w), yz, kGrid);
  }
  if (!ok) return;
  // each channel's samples, oldest to newest, joined by segments (gaps at non-finite values)
  for (int c = 0; c < p.channels; ++c) {
    const Rgb colour = kPalette[static_cast<std::size_t>(c) % kPalette.size()];
    for (int a = p.count - 1; a > 0; --a) {
      const double v0 = p.ring[static_cast<std::size_t>(slot_of(p, a) * p.channels + c)];
      const double v1 = p.ring[static_cast<std::size_t>(slot_of(p, a - 1) * p.channels + c)];
      if (!std::isfinite(v0) || !std::isfinite(v1)) continue;
      line(xmap(a), ymap(v0), xmap(a - 1), ymap(v1), colour);
    }
  }
}

}  // namespace detail

}  // namespace playful::render
