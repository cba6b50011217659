// test_renderer.cpp: images checked by pixel statistics: a red sphere lands where the pinhole
// projection says (OSMesa and EGL), an empty scene has no red, shadows darken the ground, the
// follow camera keeps a moving body centred.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "playful/render/render.hpp"

namespace {

using namespace playful;
using namespace playful::render;

// a pixel counts as red when red clearly dominates green and blue
bool is_red(const std::uint8_t* p) { return p[0] > 40 && p[1] * 2 < p[0] && p[2] * 2 < p[0]; }

struct Centroid {
  long count = 0;
  double x = 0;
  double y = 0;
};

Centroid red_centroid(const Image& image) {
  Centroid c;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (is_red(image.pixel(x, y))) {
        ++c.count;
        c.x += x + 0.5;
        c.y += y + 0.5;
      }
  if (c.count > 0) {
    c.x /= static_cast<double>(c.count);
    c.y /= static_cast<double>(c.count);
  }
  return c;
}

// the pixel (x right, y down from the top) where a pinhole camera at `eye` looking at `target`
// (z up) with vertical field of view fov_deg sees point p; computed here from first principles
std::array<double, 2> project(const Vec3& eye, const Vec3& target, double fov_deg, int w, int h,
                              const Vec3& p) {
  auto sub = [](const Vec3& a, const Vec3& b) {
    return Vec3{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  };
  auto dot = [](const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto unit = [&](const Vec3& a) {
    double n = std::sqrt(dot(a, a));
    return Vec3{a[0] / n, a[1] / n, a[2] / n};
  };
  Vec3 forward = unit(sub(target, eye));
  Vec3 right = unit({forward[1], -forward[0], 0});  // forward x up, up = z
  Vec3 up{right[1] * forward[2] - right[2] * forward[1],
          right[2] * forward[0] - right[0] * forward[2],
          right[0] * forward[1] - right[1] * forward[0]};
  Vec3 d = sub(p, eye);
  double depth = dot(d, forward);
  double half = std::tan(fov_deg * std::numbers::pi / 360);
  double aspect = static_cast<double>(w) / h;
  double nx = dot(d, right) / (depth * half * aspect);
  double ny = dot(d, up) / (depth * half);
  return {(nx + 1) / 2 * w, (1 - ny) / 2 * h};
}

SceneShape sphere(const Vec3& centre, double radius, Colour colour) {
  SceneShape s;
  s.kind = ShapeKind::sphere;
  s.size = {radius, 0, 0};
  s.pose.position = centre;
  s.colour = colour;
  s.group = 1;
  return s;
}

constexpr Colour kRed{1.0f, 0.0f, 0.0f, 1.0f};

CameraConfig fixed_camera(const Vec3& eye, const Vec3& target) {
  CameraConfig c;
  c.mode = CameraMode::fixed;
  c.eye = eye;
  c.target = target;
  c.fov_deg = 45;
  return c;
}

// renders the red sphere scene with the given backend and checks the centroid against projection
void check_red_sphere(Backend backend) {
  RenderConfig config;
  config.backend = backend;
  CameraConfig camera = fixed_camera({0, -5, 1}, {0, 0, 1});
  Vec3 centre{0.8, 0.0, 1.4};
  Scene scene;
  scene.shapes.push_back(sphere(centre, 0.3, kRed));
  Renderer renderer(config, camera);
  const Image& image = renderer.render(scene, 0.0);
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 480);
  ASSERT_EQ(image.rgb.size(), 640u * 480u * 3u);
  Centroid c = red_centroid(image);
  auto expected = project(camera.eye, camera.target, camera.fov_deg, 640, 480, centre);
  // the projected disc has radius about 0.3 / 5 m * focal (579 px) = 35 px: area ~ 3800 px
  EXPECT_GT(c.count, 2500) << to_string(backend);
  EXPECT_LT(c.count, 5500) << to_string(backend);
  EXPECT_NEAR(c.x, expected[0], 2.0) << to_string(backend);
  EXPECT_NEAR(c.y, expected[1], 2.0) << to_string(backend);
}

TEST(Renderer, RedSphereCentroidMatchesProjection) { check_red_sphere(Backend::osmesa); }

TEST(Renderer, AntiAliasingKeepsTheCentroid) {
  CameraConfig camera = fixed_camera({0, -5, 1}, {0, 0, 1});
  Vec3 centre{-0.6, 0.5, 0.7};
  Scene scene;
  scene.shapes.push_back(sphere(centre, 0.3, kRed));
  auto expected = project(camera.eye, camera.target, camera.fov_deg, 640, 480, centre);
  for (auto [msaa, factor] : {std::pair{4, 1}, std::pair{0, 2}, std::pair{4, 2}}) {
    RenderConfig config;
    config.msaa_samples = msaa;
    config.antialias = factor;
    Centroid c = red_centroid(snapshot(scene, camera, config));
    EXPECT_NEAR(c.x, expected[0], 2.0) << msaa << " samples, factor " << factor;
    EXPECT_NEAR(c.y, expected[1], 2.0) << msaa << " samples, factor " << factor;
  }
}

TEST(Renderer, EglBackendRendersTheSameCentroid) {
  if (!egl_available_in_build())
    GTEST_SKIP() << "this build has no EGL backend (PLAYFUL_HAVE_EGL unset)";
  try {
    auto context = make_context(Backend::egl, 64, 64);
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << "EGL surfaceless cannot start here: " << e.what();
  }
  check_red_sphere(Backend::egl);
}

TEST(Renderer, OsmesaAndEglRenderersCanTakeTurns) {
  if (!egl_available_in_build())
    GTEST_SKIP() << "this build has no EGL backend (PLAYFUL_HAVE_EGL unset)";
  RenderConfig config;
  config.width = 160;
  config.height = 120;
  CameraConfig camera = fixed_camera({0, -5, 1}, {0, 0, 1});
  Scene scene;
  scene.shapes.push_back(sphere({0.3, 0, 1.2}, 0.4, kRed));
  Renderer soft(config, camera);
  Image first = soft.render(scene, 0);
  config.backend = Backend::egl;
  std::unique_ptr<Renderer> egl;
  try {
    egl = std::make_unique<Renderer>(config, camera);
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << "EGL surfaceless cannot start here: " << e.what();
  }
  // both share Mesa's GL dispatch: each render must draw into its own context
  Image from_egl = egl->render(scene, 0);
  Image second = soft.render(scene, 0);
  Image from_egl_again = egl->render(scene, 0);
  EXPECT_EQ(first.rgb, second.rgb);
  EXPECT_EQ(from_egl.rgb, from_egl_again.rgb);
  Centroid a = red_centroid(first);
  Centroid b = red_centroid(from_egl);
  EXPECT_NEAR(a.x, b.x, 0.5);
  EXPECT_NEAR(a.y, b.y, 0.5);
}

TEST(Renderer, EmptySceneHasNoRedPixels) {
  Renderer renderer(RenderConfig{}, fixed_camera({0, -5, 1}, {0, 0, 1}));
  Scene scene;
  EXPECT_EQ(red_centroid(renderer.render(scene, 0.0)).count, 0);
  scene.has_ground = false;
  const Image& sky = renderer.render(scene, 0.0);
  EXPECT_EQ(red_centroid(sky).count, 0);
  // without ground every pixel is the same sky colour
  const std::uint8_t* first = sky.pixel(0, 0);
  for (int y = 0; y < sky.height; y += 37)
    for (int x = 0; x < sky.width; x += 41)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(sky.pixel(x, y)[k], first[k]);
}

TEST(Renderer, ImageHasTheAskedSize) {
  RenderConfig config;
  config.width = 320;
  config.height = 200;
  config.antialias = 2;
  Scene scene;
  scene.shapes.push_back(sphere({0, 0, 0.5}, 0.5, kRed));
  Image image = snapshot(scene, fixed_camera({0, -4, 2}, {0, 0, 0.5}), config);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 200);
  EXPECT_EQ(image.rgb.size(), 320u * 200u * 3u);
  EXPECT_GT(red_centroid(image).count, 1000);
}

// mean of r + g + b over the square of ground points around (x, y), as pixels of the fixed camera
double ground_patch_brightness(const Image& image, const CameraConfig& camera, double x, double y,
                               double half) {
  auto a = project(camera.eye, camera.target, camera.fov_deg, image.width, image.height,
                   {x - half, y - half, 0});
  auto b = project(camera.eye, camera.target, camera.fov_deg, image.width, image.height,
                   {x + half, y + half, 0});
  int x0 = static_cast<int>(std::min(a[0], b[0])), x1 = static_cast<int>(std::max(a[0], b[0]));
  int y0 = static_cast<int>(std::min(a[1], b[1])), y1 = static_cast<int>(std::max(a[1], b[1]));
  double sum = 0;
  long n = 0;
  for (int py = y0; py <= y1; ++py)
    for (int px = x0; px <= x1; ++px) {
      const std::uint8_t* p = image.pixel(px, py);
      sum += p[0] + p[1] + p[2];
      ++n;
    }
  return n ? sum / static_cast<double>(n) : 0.0;
}

TEST(Renderer, ShadowsDarkenTheGroundUnderTheSphere) {
  // the sun straight overhead: the shadow of a sphere at height 0.6 is the disc below it
  CameraConfig camera = fixed_camera({0, -4, 2.5}, {0, 0, 0.3});
  Scene scene;
  scene.shapes.push_back(sphere({0, 0, 0.6}, 0.3, kRed));
  RenderConfig config;
  config.light_elevation_deg = 90;
  config.shadows = true;
  Image with = snapshot(scene, camera, config);
  config.shadows = false;
  Image without = snapshot(scene, camera, config);
  double under_with = ground_patch_brightness(with, camera, 0, 0, 0.1);
  double under_without = ground_patch_brightness(without, camera, 0, 0, 0.1);
  EXPECT_LT(under_with, 0.75 * under_without) << under_with << " vs " << under_without;
  // far from the sphere the ground is the same either way
  double away_with = ground_patch_brightness(with, camera, 1.5, 0.5, 0.1);
  double away_without = ground_patch_brightness(without, camera, 1.5, 0.5, 0.1);
  EXPECT_NEAR(away_with, away_without, 0.02 * away_without);
}

TEST(Renderer, FollowCameraKeepsAMovingBodyNearTheCentre) {
  CameraConfig camera;
  camera.mode = CameraMode::follow;
  camera.distance = 3.5;
  camera.height = 1.5;
  camera.smoothing_s = 0.2;
  RenderConfig config;
  config.width = 320;
  config.height = 240;
  config.shadows = false;
  Renderer renderer(config, camera);
  // the body walks 8 m diagonally at 1 m/s, filmed at 25 frames per second
  Scene scene;
  scene.shapes.push_back(sphere({0, 0, 0.4}, 0.3, kRed));
  int checked = 0;
  for (int frame = 0; frame <= 200; ++frame) {
    double t = frame / 25.0;
    Vec3 at{0.8 * t, -0.6 * t, 0.4};
    scene.shapes[0].pose.position = at;
    scene.focus = at;
    Centroid c = red_centroid(renderer.render(scene, t));
    if (t < 1.0) continue;
    ASSERT_GT(c.count, 100) << "body lost at t = " << t;
    // lag of a first-order follower: speed x time constant = 0.2 m, about 6 px here
    EXPECT_NEAR(c.x, 160, 16) << "t = " << t;
    EXPECT_NEAR(c.y, 120, 16) << "t = " << t;
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(Renderer, AllShapeKindsDraw) {
  // each kind alone, red, in front of the camera: some red pixels near the image centre
  CameraConfig camera = fixed_camera({0, -4, 1}, {0, 0, 0.5});
  RenderConfig config;
  config.width = 160;
  config.height = 120;
  Renderer renderer(config, camera);
  for (ShapeKind kind : {ShapeKind::box, ShapeKind::sphere, ShapeKind::capsule, ShapeKind::cylinder,
                         ShapeKind::plane}) {
    SceneShape s;
    s.kind = kind;
    s.size = kind == ShapeKind::box ? Vec3{0.5, 0.5, 0.5} : Vec3{0.25, 0.5, 0.0};
    s.pose.position = {0, 0, 0.5};
    // planes stand upright facing the camera: local z along -y
    if (kind == ShapeKind::plane) s.pose.rotation = {1, 0, 0, 0, 0, -1, 0, 1, 0};
    s.colour = kRed;
    Scene scene;
    scene.shapes.push_back(s);
    Centroid c = red_centroid(renderer.render(scene, 0.0));
    EXPECT_GT(c.count, 200) << "kind " << static_cast<int>(kind);
    EXPECT_NEAR(c.x, 80, 6) << "kind " << static_cast<int>(kind);
  }
}

TEST(Renderer, CapsuleIsLongerThanItsSphereAlongItsAxis) {
  // a capsule along world x (local z rotated onto x): wide red extent, short vertical extent
  CameraConfig camera = fixed_camera({0, -5, 1}, {0, 0, 1});
  SceneShape s;
  s.kind = ShapeKind::capsule;
  s.size = {0.2, 1.6, 0};
  s.pose.position = {0, 0, 1};
  s.pose.rotation = {0, 0, 1, 0, 1, 0, -1, 0, 0};
  s.colour = kRed;
  Scene scene;
  scene.shapes.push_back(s);
  Image image = snapshot(scene, camera);
  int min_x = image.width, max_x = -1, min_y = image.height, max_y = -1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (is_red(image.pixel(x, y))) {
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
        min_y = std::min(min_y, y);
        max_y = std::max(max_y, y);
      }
  // full length 2.0 m and width 0.4 m at 5 m: about 232 and 46 pixels
  auto left = project(camera.eye, camera.target, 45, 640, 480, {-1.0, 0, 1});
  auto right = project(camera.eye, camera.target, 45, 640, 480, {1.0, 0, 1});
  EXPECT_NEAR(max_x - min_x + 1, right[0] - left[0], 6);
  EXPECT_NEAR(max_y - min_y + 1, 0.4 / 5 * 480 / 2 / std::tan(std::numbers::pi / 8), 6);
}

// columns between x0 and x1 with a pixel where red stands out from green by `margin`
int reddish_columns(const Image& image, int x0, int x1, int margin) {
  int n = 0;
  for (int x = x0; x <= x1; ++x)
    for (int y = 0; y < image.height; ++y) {
      const std::uint8_t* p = image.pixel(x, y);
      if (p[0] > p[1] + margin) {
        ++n;
        break;
      }
    }
  return n;
}

TEST(Renderer, AntiAliasingKeepsAThinLegVisible) {
  // a red capsule 6 mm thick seen from 8 m: about 0.45 px, thinner than the pixel grid
  CameraConfig camera = fixed_camera({0, -8, 1}, {0, 0, 1});
  SceneShape s;
  s.kind = ShapeKind::capsule;
  s.size = {0.003, 3.0, 0};
  s.pose.position = {0, 0, 1};
  s.pose.rotation = {0, 0, 1, 0, 1, 0, -1, 0, 0};
  s.colour = kRed;
  Scene scene;
  scene.has_ground = false;
  scene.shapes.push_back(s);
  auto left = project(camera.eye, camera.target, 45, 640, 480, {-1.4, 0, 1});
  auto right = project(camera.eye, camera.target, 45, 640, 480, {1.4, 0, 1});
  int x0 = static_cast<int>(left[0]), x1 = static_cast<int>(right[0]);
  RenderConfig config;
  config.shadows = false;
  int plain = reddish_columns(snapshot(scene, camera, config), x0, x1, 12);
  config.msaa_samples = 4;
  int msaa = reddish_columns(snapshot(scene, camera, config), x0, x1, 12);
  config.msaa_samples = 0;
  config.antialias = 3;
  int supersampled = reddish_columns(snapshot(scene, camera, config), x0, x1, 12);
  int columns = x1 - x0 + 1;
  EXPECT_EQ(msaa, columns) << "plain " << plain;
  EXPECT_EQ(supersampled, columns) << "plain " << plain;
  EXPECT_LT(plain, columns);
}

TEST(Renderer, BadConfigIsRejectedBeforeAnyContext) {
  RenderConfig config;
  config.width = 3;
  EXPECT_THROW(Renderer r(config), InputError);
  CameraConfig camera;
  camera.fov_deg = 200;
  EXPECT_THROW(Renderer r(RenderConfig{}, camera), InputError);
}

TEST(Renderer, ReportsItsGlRenderer) {
  Renderer renderer;
  EXPECT_FALSE(renderer.gl_renderer().empty());
}

}  // namespace
