// camera.cpp: view/projection maths and the fixed, follow and top-down camera rules.
#include "playful/render/camera.hpp"

#include <cmath>
#include <numbers>

namespace playful::render {

namespace {

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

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
      // exponential smoothing of the focus: a first-order lag with time constant smoothing_s
      double dt = sim_time_s - last_time_s_;
      if (!primed_ || dt < 0 || config_.smoothing_s <= 0) {
        smoothed_focus_ = scene.focus;
      } else {
        double a = 1.0 - std::exp(-dt / config_.smoothing_s);
        for (int i = 0; i < 3; ++i) smoothed_focus_[i] += a * (scene.focus[i] - smoothed_focus_[i]);
      }
      // eye on a circle of the given distance around the smoothed focus, at the given height
      double az = radians(config_.azimuth_deg);
      const Vec3& f = smoothed_focus_;
      pose_ = {{f[0] + config_.distance * std::cos(az), f[1] + config_.distance * std::sin(az),
                f[2] + config_.height},
               f,
               {0, 0, 1}};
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
