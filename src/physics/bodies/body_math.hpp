// body_math.hpp: the small vector and rotation helpers the library bodies use to lay out their
// parts. Internal to src/physics/bodies; plain functions over playful::Vec3 and Mat3.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "playful/params.hpp"
#include "playful/scene.hpp"

namespace playful::physics::detail {

/// a + b
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
/// a - b
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
/// s a
inline Vec3 scale(const Vec3& a, double s) { return {s * a[0], s * a[1], s * a[2]}; }
/// a . b
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
/// |a|
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
/// a x b
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// m v for a row-major rotation
inline Vec3 rotate(const Mat3& m, const Vec3& v) {
  return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}

/// a b for row-major rotations
inline Mat3 multiply(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return r;
}

/// the transpose (inverse) of a rotation
inline Mat3 transpose(const Mat3& m) {
  return {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]};
}

/// the rotation by `angle` (rad) about the unit `axis` (Rodrigues)
inline Mat3 axis_angle(const Vec3& axis, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double t = 1 - c;
  const double x = axis[0];
  const double y = axis[1];
  const double z = axis[2];
  // clang-format off
  return {t * x * x + c,     t * x * y - s * z, t * x * z + s * y,
          t * x * y + s * z, t * y * y + c,     t * y * z - s * x,
          t * x * z - s * y, t * y * z + s * x, t * z * z + c};
  // clang-format on
}

/// a rotation taking the local z axis onto the direction `d` (any length > 0); used to lay
/// capsules and cylinders, which lie along their local z, along `d`
inline Mat3 z_onto(const Vec3& d) {
  const Vec3 u = scale(d, 1.0 / norm(d));
  const Vec3 z{0, 0, 1};
  const Vec3 axis = cross(z, u);
  const double s = norm(axis);
  const double c = dot(z, u);
  if (s < 1e-12) {
    if (c > 0) return kIdentity3;
    return axis_angle({1, 0, 0}, std::numbers::pi);
  }
  return axis_angle(scale(axis, 1.0 / s), std::atan2(s, c));
}

/// the body's up axis (its local z) in world coordinates: column 2 of the rotation
inline Vec3 up_axis(const Mat3& m) { return {m[2], m[5], m[8]}; }

/// throws InputError unless lo <= value <= hi, naming the member
inline void check_range(const std::string& name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))
    throw InputError(name + ": " + format_real(value) + " is out of range [" + format_real(lo) +
                     ", " + format_real(hi) + "]");
}

/// throws InputError unless lo < value <= hi, naming the member
inline void check_positive(const std::string& name, double value, double hi) {
  if (!(value > 0 && value <= hi))
    throw InputError(name + ": " + format_real(value) + " is out of range (0, " + format_real(hi) +
                     "]");
}

/// throws InputError unless lo <= value <= hi for an integer member
inline void check_count(const std::string& name, long long value, long long lo, long long hi) {
  if (value < lo || value > hi)
    throw InputError(name + ": " + std::to_string(value) + " is out of range [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

/// checks every bound member of a config against the range it is bound with, by binding a copy
/// and setting each parameter to its own value; throws InputError naming the member and value
template <class Config>
void check_bound_ranges(const Config& config, const std::string& prefix) {
  Config copy = config;
  ParamTable table;
  copy.bind(table, prefix);
  for (const auto& p : table.params()) p.set(p.get());
}

}  // namespace playful::physics::detail
