// camera.cpp: view/projection maths and the fixed, follow and top-down camera rules.
#include "playful/render/camera.hpp"

#include <cmath>
#include <numbers>

namespace playful::render {

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 normalised(const Vec3& a) {
  double n = std::sqrt(dot(a, a));
  return n > 0 ? Vec3{a[0] / n, a[1] / n, a[2] / n} : Vec3{0, 0, 0};
}
double radians(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[4 * k + r] * b[4 * c + k];
      m[4 * c + r] = s;
    }
  return m;
}

Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  // orthonormal eye basis: f forward, s right, u up
  Vec3 f = normalised(sub(target, eye));
  Vec3 s = cross(f, up);
  if (dot(s, s) < 1e-12) s = cross(f, Vec3{0, 1, 0});
  if (dot(s, s) < 1e-12) s = cross(f, Vec3{1, 0, 0});
  s = normalised(s);
  Vec3 u = cross(s, f);
  return {s[0], u[0], -f[0], 0, s[1],         u[1],         -f[1],       0,
          s[2], u[2], -f[2], 0, -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
}

Mat4 perspective(double fov_deg, double aspect, double near_m, double far_m) {
  double f = 1.0 / std::tan(radians(fov_deg) / 2);
  Mat4 m{};
  m[0] = f / aspect;
  m[5] = f;
  m[10] = (far_m + near_m) / (near_m - far_m);
  m[11] = -1;
  m[14] = 2 * far_m * near_m / (near_m - far_m);
  return m;
}

Mat4 orthographic(double l, double r, double b, double t, double n, double f) {
  Mat4 m{};
  m[0] = 2 / (r - l);
  m[5] = 2 / (t - b);
  m[10] = -2 / (f - n);
  m[12] = -(r + l) / (r - l);
  m[13] = -(t + b) / (t - b);
  m[14] = -(f + n) / (f - n);
  m[15] = 1;
  return m;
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
