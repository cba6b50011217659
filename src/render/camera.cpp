// camera.cpp: view/projection maths and the fixed, follow and top-down camera rules.
#include "playful/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace playful::render {

namespace {

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

// the half of a shape's largest extent: the radius of a sphere around its centre that holds it
double reach(const SceneShape& s) {
  switch (s.kind) {
    case ShapeKind::box:
      return 0.5 * std::sqrt(dot(s.size, s.size));
    case ShapeKind::sphere:
      return s.size[0];
    case ShapeKind::capsule:
      return s.size[0] + 0.5 * s.size[1];
    case ShapeKind::cylinder:
      return std::hypot(s.size[0], 0.5 * s.size[1]);
    case ShapeKind::plane:
      return 0;
  }
  return 0;
}

// the bounding sphere of the robot's shapes (group > 0): its centre and radius; false for none
bool robot_bounds(const Scene& scene, Vec3& centre, double& radius) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  bool any = false;
  for (const auto& s : scene.shapes) {
    if (s.group <= 0 || s.kind == ShapeKind::plane) continue;
    const double r = reach(s);
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], s.pose.position[i] - r);
      hi[i] = std::max(hi[i], s.pose.position[i] + r);
    }
    any = true;
  }
  if (!any) return false;
  for (int i = 0; i < 3; ++i) centre[i] = 0.5 * (lo[i] + hi[i]);
  const Vec3 half = sub(hi, centre);
  radius = std::sqrt(dot(half, half));
  return true;
}

// the room around a framed robot, as a fraction of the view's half height
constexpr double kFrameMargin = 1.15;

}  // namespace

Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  // orthonormal eye basis: f forward, s right, u up
  Vec3 f = normalised(sub(target, eye));
  Vec3 s = cross(f, up);
  if (dot(s, s) < 1e-12) s = cross(f, Vec3{0, 1, 0});
  if (dot(s, s) < 1e-12) s = cross(f, Vec3{1, 0, 0});
  s = normalised(s);
  Vec3 u = cross(s, f);
  // the rows are the eye axes in world coordinates; the eye goes to the origin
  const Mat3 rows = {s[0], s[1], s[2], u[0], u[1], u[2], -f[0], -f[1], -f[2]};
  return affine(rows, {-dot(s, eye), -dot(u, eye), dot(f, eye)});
}

Mat4 perspective(double fov_deg, double aspect, double near_m, double far_m) {
  double f = 1.0 / std::tan(radians(fov_deg) / 2);
  // depth: z_clip = a z + b over w_clip = -z takes the near plane to -1 and the far one to +1
  const double a = (far_m + near_m) / (near_m - far_m);
  const double b = 2 * far_m * near_m / (near_m - far_m);
  // clang-format off
  return {f / aspect, 0,  0, 0,
          0,          f,  0, 0,
          0,          0,  a, b,
          0,          0, -1, 0};
  // clang-format on
}

Mat4 orthographic(double l, double r, double b, double t, double n, double f) {
  // the box scaled to [-1, 1]^3 (eye -z to clip +z) and centred
  return scale_translate({2 / (r - l), 2 / (t - b), -2 / (f - n)},
                         {-(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n)});
}

Camera::Camera(const CameraConfig& config) { set_config(config); }

void Camera::set_config(const CameraConfig& config) {
  config.validate();
  config_ = config;
  primed_ = false;
}

const CameraPose& Camera::update(const Scene& scene, double sim_time_s) {
  switch (config_.mode) {
    case CameraMode::fixed:
      pose_ = {config_.eye, config_.target, {0, 0, 1}};
      break;
    case CameraMode::top:
      pose_ = {{config_.target[0], config_.target[1], config_.target[2] + config_.top_height},
               config_.target,
               {0, 1, 0}};
      break;
    case CameraMode::follow: {
      // the target: the robot's bounding sphere, which must fit the vertical field of view
      Vec3 focus = scene.focus;
      double radius = 0;
      robot_bounds(scene, focus, radius);
      const double offset = std::hypot(config_.distance, config_.height);
      const double fits = offset * std::sin(radians(config_.fov_deg) / 2);
      const double scale = fits > 0 ? std::max(1.0, kFrameMargin * radius / fits) : 1.0;
      // exponential smoothing of both: a first-order lag with time constant smoothing_s
      double dt = sim_time_s - last_time_s_;
      if (!primed_ || dt < 0 || config_.smoothing_s <= 0) {
        smoothed_focus_ = focus;
        smoothed_scale_ = scale;
      } else {
        double a = 1.0 - std::exp(-dt / config_.smoothing_s);
        for (int i = 0; i < 3; ++i) smoothed_focus_[i] += a * (focus[i] - smoothed_focus_[i]);
        smoothed_scale_ += a * (scale - smoothed_scale_);
      }
      // eye on a circle of the given distance around the smoothed focus, at the given height,
      // both times the scale
      double az = radians(config_.azimuth_deg);
      const Vec3& f = smoothed_focus_;
      const double d = config_.distance * smoothed_scale_, h = config_.height * smoothed_scale_;
      pose_ = {{f[0] + d * std::cos(az), f[1] + d * std::sin(az), f[2] + h}, f, {0, 0, 1}};
      break;
    }
  }
  last_time_s_ = sim_time_s;
  primed_ = true;
  return pose_;
}

Mat4 Camera::view() const { return look_at(pose_.eye, pose_.target, pose_.up); }

Mat4 Camera::projection(double aspect) const {
  return perspective(config_.fov_deg, aspect, kNear, kFar);
}

}  // namespace playful::render
