// test_camera.cpp: the camera rules and the view/projection maths.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "playful/render/camera.hpp"

namespace {

using namespace playful;
using namespace playful::render;

// the matrices are row-major (math.hpp): transform_point divides by w, giving NDC for a projection
Vec3 to_ndc(const Mat4& m, const Vec3& p) { return transform_point(m, p); }

void expect_near(const Vec3& a, const Vec3& b, double tolerance) {
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tolerance) << "component " << i;
}

TEST(Transforms, ScaleTranslateScalesThenShifts) {
  const Mat4 m = scale_translate({0.5, 2, -1}, {0.5, 1, 3});
  expect_near(transform_point(m, {1, 1, 1}), {1, 3, 2}, 1e-15);
  expect_near(transform_point(m, {-1, 0, 2}), {0, 1, 1}, 1e-15);
  // row-major: the translation is the last column, the bottom row is 0 0 0 1
  EXPECT_EQ(m[3], 0.5);
  EXPECT_EQ(m[7], 1);
  EXPECT_EQ(m[11], 3);
  EXPECT_EQ(m[12], 0);
  EXPECT_EQ(m[15], 1);
}

TEST(Transforms, AffineAppliesTheLinearPartThenTheTranslation) {
  // a quarter turn about z, then up by 2
  const Mat4 m = affine(axis_angle({0, 0, 1}, std::numbers::pi / 2), {0, 0, 2});
  expect_near(transform_point(m, {1, 0, 0}), {0, 1, 2}, 1e-15);
  expect_near(transform_point(multiply(m, m), {1, 0, 0}), {-1, 0, 4}, 1e-15);
}

TEST(Camera, LookAtTakesTheEyeToTheOriginLookingDownMinusZ) {
  const Vec3 eye{3, -4, 2};
  const Vec3 target{0.5, 0.2, 0.1};
  const Mat4 view = look_at(eye, target, {0, 0, 1});
  expect_near(transform_point(view, eye), {0, 0, 0}, 1e-12);
  expect_near(transform_point(view, target), {0, 0, -norm(sub(target, eye))}, 1e-12);
  // world up stays up in the image, and the bottom row is 0 0 0 1 (row-major)
  EXPECT_GT(transform_point(view, add(eye, {0, 0, 1}))[1], 0);
  EXPECT_EQ(view[12], 0);
  EXPECT_EQ(view[13], 0);
  EXPECT_EQ(view[14], 0);
  EXPECT_EQ(view[15], 1);
}

TEST(Camera, PerspectiveTakesTheNearAndFarPlanesToTheDepthRange) {
  const Mat4 p = perspective(90, 2.0, 0.5, 100);
  // with a 90 deg field of view, the top edge at distance d is at height d; x is scaled by aspect
  expect_near(to_ndc(p, {0, 0.5, -0.5}), {0, 1, -1}, 1e-12);
  expect_near(to_ndc(p, {200, 0, -100}), {1, 0, 1}, 1e-12);
  EXPECT_NEAR(to_ndc(p, {0, 0, -10})[2], (100.5 - 2 * 100 * 0.5 / 10) / 99.5, 1e-12);
}

TEST(Camera, OrthographicTakesItsBoxToTheUnitCube) {
  const Mat4 o = orthographic(-1, 3, 2, 6, 10, 30);
  expect_near(to_ndc(o, {-1, 2, -10}), {-1, -1, -1}, 1e-12);
  expect_near(to_ndc(o, {3, 6, -30}), {1, 1, 1}, 1e-12);
  expect_near(to_ndc(o, {1, 4, -20}), {0, 0, 0}, 1e-12);
}

TEST(Camera, TargetProjectsToTheImageCentre) {
  CameraConfig c;
  c.mode = CameraMode::fixed;
  c.eye = {3, -4, 2};
  c.target = {0.5, 0.2, 0.1};
  Camera camera(c);
  camera.update(Scene{}, 0);
  auto ndc = to_ndc(multiply(camera.projection(4.0 / 3.0), camera.view()), c.target);
  EXPECT_NEAR(ndc[0], 0, 1e-12);
  EXPECT_NEAR(ndc[1], 0, 1e-12);
  EXPECT_GT(ndc[2], -1);
  EXPECT_LT(ndc[2], 1);
}

TEST(Camera, FieldOfViewEdgeMapsToTheTopOfTheImage) {
  CameraConfig c;
  c.mode = CameraMode::fixed;
  c.eye = {0, -10, 0};
  c.target = {0, 0, 0};
  c.fov_deg = 60;
  Camera camera(c);
  camera.update(Scene{}, 0);
  // a point 10 m ahead at height 10 tan(30 deg) is on the top edge; world x is image right
  auto top = to_ndc(multiply(camera.projection(2.0), camera.view()),
                    {0, 0, 10 * std::tan(std::numbers::pi / 6)});
  EXPECT_NEAR(top[1], 1, 1e-9);
  auto right = to_ndc(multiply(camera.projection(2.0), camera.view()), {1, 0, 0});
  EXPECT_GT(right[0], 0);
}

TEST(Camera, FollowSmoothingIsFirstOrderWithItsTimeConstant) {
  CameraConfig c;
  c.mode = CameraMode::follow;
  c.smoothing_s = 0.5;
  c.distance = 3;
  c.height = 1;
  c.azimuth_deg = 90;
  Camera camera(c);
  Scene scene;
  scene.focus = {0, 0, 0.5};
  // the first update jumps to the focus; eye is distance away at the azimuth, height above it
  const CameraPose& p0 = camera.update(scene, 10.0);
  EXPECT_NEAR(p0.target[0], 0, 1e-12);
  EXPECT_NEAR(p0.eye[0], 0, 1e-9);
  EXPECT_NEAR(p0.eye[1], 3, 1e-9);
  EXPECT_NEAR(p0.eye[2], 1.5, 1e-9);
  // a unit step of the focus: after one time constant the target has covered 1 - 1/e
  scene.focus = {1, 0, 0.5};
  const CameraPose& p1 = camera.update(scene, 10.5);
  EXPECT_NEAR(p1.target[0], 1 - std::exp(-1.0), 1e-9);
  // in several small steps the result is the same (exact exponential, not Euler)
  Camera stepped(c);
  scene.focus = {0, 0, 0.5};
  stepped.update(scene, 0);
  scene.focus = {1, 0, 0.5};
  for (int i = 1; i <= 10; ++i) stepped.update(scene, 0.05 * i);
  EXPECT_NEAR(stepped.pose().target[0], 1 - std::exp(-1.0), 1e-9);
  // a time going backwards (new run) jumps
  EXPECT_NEAR(stepped.update(scene, 0).target[0], 1, 1e-12);
}

TEST(Camera, NoSmoothingFollowsExactly) {
  CameraConfig c;
  c.smoothing_s = 0;
  Camera camera(c);
  Scene scene;
  scene.focus = {5, 6, 0.7};
  camera.update(scene, 0);
  scene.focus = {7, -6, 0.7};
  EXPECT_EQ(camera.update(scene, 0.01).target, scene.focus);
}

TEST(Camera, FollowFramesTheWholeRobot) {
  // a robot 8 m long (two spheres of 0.1 m at x = -4 and 4): the camera looks at its middle and
  // backs off until the bounding sphere fits the vertical field of view; a small robot keeps
  // the configured offset
  CameraConfig c;
  c.smoothing_s = 0;
  c.distance = 3;
  c.height = 1;
  c.azimuth_deg = 90;
  c.fov_deg = 45;
  Camera camera(c);
  Scene scene;
  scene.focus = {4, 0, 0.1};  // the main body: one end
  SceneShape ball;
  ball.kind = ShapeKind::sphere;
  ball.size = {0.1, 0, 0};
  ball.group = 1;
  for (double x : {-4.0, 4.0}) {
    ball.pose.position = {x, 0, 0.1};
    scene.shapes.push_back(ball);
  }
  SceneShape wall = ball;  // the environment does not count
  wall.group = 0;
  wall.pose.position = {30, 0, 0};
  scene.shapes.push_back(wall);
  const CameraPose& p = camera.update(scene, 0);
  EXPECT_NEAR(p.target[0], 0, 1e-12);
  EXPECT_NEAR(p.target[2], 0.1, 1e-12);
  const Vec3 to = sub(p.eye, p.target);
  const double eye_distance = std::sqrt(dot(to, to));
  const double radius = std::hypot(4.1, 0.1);
  EXPECT_GE(eye_distance * std::sin(std::numbers::pi / 8), radius);
  // the eye stays on the configured line of sight: the ratio of height to distance holds
  EXPECT_NEAR(to[2] / to[1], 1.0 / 3.0, 1e-12);
  // a robot of 0.2 m fits at the configured offset
  scene.shapes.resize(1);
  scene.shapes[0].pose.position = {1, 2, 0.1};
  const CameraPose& q = camera.update(scene, 0.01);
  EXPECT_NEAR(q.eye[1], 2 + 3, 1e-9);
  EXPECT_NEAR(q.eye[2], 0.1 + 1, 1e-9);
}

TEST(Camera, TopDownLooksStraightDown) {
  CameraConfig c;
  c.mode = CameraMode::top;
  c.target = {1, 2, 0};
  c.top_height = 20;
  Camera camera(c);
  const CameraPose& p = camera.update(Scene{}, 0);
  EXPECT_EQ(p.eye, (Vec3{1, 2, 20}));
  // world +x is image right and +y image up
  Mat4 m = multiply(camera.projection(1.0), camera.view());
  auto east = to_ndc(m, {2, 2, 0});
  auto north = to_ndc(m, {1, 3, 0});
  EXPECT_GT(east[0], 0);
  EXPECT_NEAR(east[1], 0, 1e-9);
  EXPECT_GT(north[1], 0);
  EXPECT_NEAR(north[0], 0, 1e-9);
}

TEST(Camera, InvalidConfigThrows) {
  CameraConfig c;
  c.mode = CameraMode::fixed;
  c.eye = c.target;
  EXPECT_THROW(Camera{c}, InputError);
}

}  // namespace
