// test_overlay.cpp: the brain panel (--overlay) by pixel statistics: heat-map cells take the hue
// of their sign, a flat zero series lies on its plot's middle row, a label draws text where it
// should and another label other pixels, and the 3-D view beside the panel is the frame without
// it; the font, the layout and the config's checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "playful/errors.hpp"
#include "playful/render/render.hpp"

namespace {

using namespace playful;
using namespace playful::render;

constexpr int kViewW = 160;
constexpr int kViewH = 240;
constexpr int kPanelW = 240;

RenderConfig small_config() {
  RenderConfig c;
  c.width = kViewW;
  c.height = kViewH;
  c.shadows = false;
  return c;
}

CameraConfig fixed_camera() {
  CameraConfig c;
  c.mode = CameraMode::fixed;
  c.eye = {0, -5, 1};
  c.target = {0, 0, 1};
  return c;
}

// a red sphere over the ground
Scene sphere_scene() {
  Scene scene;
  SceneShape s;
  s.kind = ShapeKind::sphere;
  s.size = {0.4, 0, 0};
  s.pose.position = {0.2, 0, 1};
  s.colour = {1, 0, 0, 1};
  scene.shapes.push_back(s);
  return scene;
}

// the panel pixel (x, y) of a frame whose view is kViewW wide
const std::uint8_t* panel_pixel(const Image& image, int x, int y) {
  return image.pixel(kViewW + x, y);
}

// the frame of `data` from a fresh renderer with a panel
Image render_panel(const OverlayData& data) {
  Renderer renderer(small_config(), fixed_camera(), kPanelW);
  return renderer.render(Scene{}, 0.0, data);
}

TEST(Overlay, TheFrameGrowsByThePanel) {
  Renderer renderer(small_config(), fixed_camera(), kPanelW);
  EXPECT_EQ(renderer.panel_width(), kPanelW);
  const Image& image = renderer.render(Scene{}, 0.0, OverlayData{});
  EXPECT_EQ(image.width, kViewW + kPanelW);
  EXPECT_EQ(image.height, kViewH);
  Renderer plain(small_config(), fixed_camera());
  EXPECT_THROW(plain.render(Scene{}, 0.0, OverlayData{}), std::logic_error);
}

TEST(Overlay, HeatMapCellsTakeTheHueOfTheirSign) {
  // +1 on the diagonal, -1 right of the first one, 0 elsewhere
  const int n = 4;
  std::vector<double> c(n * n, 0.0);
  for (int i = 0; i < n; ++i) c[i * n + i] = 1;
  c[0 * n + 1] = -1;
  OverlayData data;
  data.matrix = {"C", c, n, n, 0};
  const Image image = render_panel(data);
  const OverlayLayout layout = overlay_layout(kPanelW, kViewH, data, {});
  ASSERT_GT(layout.cell, 4);
  EXPECT_EQ(layout.heat_map.w, n * layout.cell);
  auto centre = [&](int r, int k) {
    return panel_pixel(image, layout.heat_map.x + k * layout.cell + layout.cell / 2,
                       layout.heat_map.y + r * layout.cell + layout.cell / 2);
  };
  for (int i = 0; i < n; ++i) {
    const std::uint8_t* p = centre(i, i);
    EXPECT_GT(p[0], 180) << "diagonal " << i;
    EXPECT_LT(p[1], 80) << "diagonal " << i;
    EXPECT_LT(p[2], 80) << "diagonal " << i;
  }
  const std::uint8_t* blue = centre(0, 1);
  EXPECT_GT(blue[2], 170);
  EXPECT_LT(blue[0], 80);
  for (auto [r, k] : {std::pair{1, 0}, std::pair{2, 3}, std::pair{3, 1}}) {
    const std::uint8_t* white = centre(r, k);
    for (int ch = 0; ch < 3; ++ch) EXPECT_GT(white[ch], 240) << r << "," << k;
  }
  // the colour bar runs from red at the top to blue at the bottom
  const PanelRect& bar = layout.colour_bar;
  const std::uint8_t* top = panel_pixel(image, bar.x + bar.w / 2, bar.y + 1);
  const std::uint8_t* bottom = panel_pixel(image, bar.x + bar.w / 2, bar.y + bar.h - 2);
  EXPECT_GT(top[0], top[2] + 100);
  EXPECT_GT(bottom[2], bottom[0] + 100);
}

TEST(Overlay, AFlatZeroSeriesLiesOnThePlotsMiddleRow) {
  const int capacity = 50;
  std::vector<float> ring(capacity, 0.0f);
  OverlayPlot plot;
  plot.name = "zero";
  plot.ring = ring;
  plot.channels = 1;
  plot.capacity = capacity;
  plot.count = capacity;
  plot.newest = 7;
  OverlayData data;
  data.plots = std::span<const OverlayPlot>(&plot, 1);
  const Image image = render_panel(data);
  PanelRect boxes[1];
  const PanelRect box = overlay_layout(kPanelW, kViewH, data, boxes).plot[0];
  ASSERT_EQ(box.h % 2, 1);
  ASSERT_GT(box.h, 20);
  const int middle = box.y + (box.h - 1) / 2;
  // the first channel's colour (blue-dominated) along the middle row, the plot's background
  // three rows above and below
  auto bluish = [](const std::uint8_t* p) { return p[2] > p[0] + 80; };
  int on = 0, off = 0;
  for (int x = box.x + 4; x < box.x + box.w - 4; ++x) {
    on += bluish(panel_pixel(image, x, middle));
    off += bluish(panel_pixel(image, x, middle - 3)) + bluish(panel_pixel(image, x, middle + 3));
  }
  EXPECT_EQ(on, box.w - 8);
  EXPECT_EQ(off, 0);
}

// the bright pixels of the label line, as a mask
std::vector<bool> label_mask(const std::string& label) {
  OverlayData data;
  data.label = label;
  const Image image = render_panel(data);
  const PanelRect r = overlay_layout(kPanelW, kViewH, data, {}).label;
  std::vector<bool> mask;
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w / 2; ++x) mask.push_back(panel_pixel(image, x, y)[0] > 200);
  return mask;
}

TEST(Overlay, ALabelDrawsTextAndAnotherLabelOtherPixels) {
  const auto none = label_mask("");
  const auto walk = label_mask("walk");
  const auto trot = label_mask("trot");
  const auto count = [](const std::vector<bool>& m) {
    return std::count(m.begin(), m.end(), true);
  };
  EXPECT_EQ(count(none), 0);
  // four glyphs at twice the font's size: some tens of their 4 x 35 pixels, 4 each
  EXPECT_GT(count(walk), 4 * 4 * 8);
  EXPECT_GT(count(trot), 4 * 4 * 8);
  int differ = 0;
  for (std::size_t i = 0; i < walk.size(); ++i) differ += walk[i] != trot[i];
  EXPECT_GT(differ, 40);
}

TEST(Overlay, TheViewBesideThePanelIsTheFrameWithoutIt) {
  for (int antialias : {1, 2}) {
    RenderConfig config = small_config();
    config.shadows = true;
    config.antialias = antialias;
    Renderer plain(config, fixed_camera());
    Renderer with(config, fixed_camera(), kPanelW);
    const Scene scene = sphere_scene();
    const Image a = plain.render(scene, 0.0);
    const Image b = with.render(scene, 0.0, OverlayData{});
    int worst = 0;
    for (int y = 0; y < kViewH; ++y)
      for (int x = 0; x < kViewW; ++x)
        for (int ch = 0; ch < 3; ++ch)
          worst = std::max(worst, std::abs(a.pixel(x, y)[ch] - b.pixel(x, y)[ch]));
    EXPECT_LE(worst, 1) << "antialias " << antialias;
  }
}

TEST(Overlay, TheFontHasEveryPrintableGlyph) {
  auto lit = [](char c) {
    int n = 0;
    for (unsigned char row : font::glyph(c))
      for (int b = 0; b < 5; ++b) n += (row >> b) & 1;
    return n;
  };
  EXPECT_EQ(lit(' '), 0);
  for (int c = 33; c < 127; ++c) EXPECT_GT(lit(static_cast<char>(c)), 0) << c;
  // glyphs are five columns wide, and those outside ASCII 32-126 are '?'
  for (int c = 32; c < 127; ++c)
    for (unsigned char row : font::glyph(static_cast<char>(c))) EXPECT_LT(row, 32) << c;
  EXPECT_EQ(font::glyph('\x01').data(), font::glyph('?').data());
  EXPECT_NE(std::vector<unsigned char>(font::glyph('0').begin(), font::glyph('0').end()),
            std::vector<unsigned char>(font::glyph('O').begin(), font::glyph('O').end()));
}

TEST(Overlay, PlotsShareTheHeightBelowTheHeatMapByWeight) {
  std::vector<double> c(9, 0.5);
  OverlayPlot plots[3];
  plots[0].weight = plots[1].weight = 2;
  OverlayData data;
  data.matrix = {"C", c, 3, 3, 0};
  data.plots = plots;
  PanelRect boxes[3];
  const OverlayLayout l = overlay_layout(320, 480, data, boxes);
  ASSERT_EQ(l.plot.size(), 3u);
  EXPECT_GE(l.plot[0].y, l.heat_map.y + l.heat_map.h);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(l.plot[i].h % 2, 1) << i;
    if (i > 0) {
      EXPECT_GT(l.plot[i].y, l.plot[i - 1].y + l.plot[i - 1].h) << i;
    }
  }
  EXPECT_LE(l.plot[2].y + l.plot[2].h, 480);
  EXPECT_NEAR(l.plot[0].h, 2 * l.plot[2].h, 2);
}

TEST(Overlay, TheConfigNamesABadValue) {
  OverlayConfig c;
  c.validate();
  c.width = 321;
  try {
    c.validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "overlay.width: 321 is not even");
  }
  c.width = 320;
  c.history_s = 0;
  EXPECT_THROW(c.validate(), InputError);
}

}  // namespace
