// math.hpp: the one small vocabulary of vectors and matrices that every layer of playful uses
// (control works in Eigen, which it alone may use). Header-only, no dependencies beyond the
// standard library.
//
// Conventions, stated once for the whole library:
// - Vec3 is a point or direction in metres, world frame, z up.
// - Mat3 and Mat4 are row-major: element (row r, column c) is at index cols * r + c.
// - A rotation Mat3 maps body to world coordinates: column j is body axis j in world coordinates.
// - A Mat4 maps column vectors (x, y, z, 1); GL wants column-major, so the renderer transposes
//   when it hands a Mat4 to GL, and nowhere else.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace playful {

/// A point or direction in metres, world frame, z up.
using Vec3 = std::array<double, 3>;

/// A row-major 3x3 matrix; as a rotation, column j is body axis j in world coordinates.
using Mat3 = std::array<double, 9>;

/// A row-major 4x4 matrix acting on column vectors (x, y, z, 1).
using Mat4 = std::array<double, 16>;

/// The identity rotation.
inline constexpr Mat3 kIdentity3 = {1, 0, 0, 0, 1, 0, 0, 0, 1};

/// The 4x4 identity.
inline constexpr Mat4 kIdentity4 = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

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
/// a / |a|, or zero for the zero vector
inline Vec3 normalised(const Vec3& a) {
  const double n = norm(a);
  return n > 0 ? Vec3{a[0] / n, a[1] / n, a[2] / n} : Vec3{0, 0, 0};
}

/// element (r, c) of a row-major square matrix
template <std::size_t N, std::size_t S>
constexpr double at(const std::array<double, S>& m, std::size_t r, std::size_t c) {
  static_assert(N * N == S, "a square matrix of N x N entries");
  return m[N * r + c];
}

/// the product a b of two row-major square matrices (3x3 or 4x4)
template <std::size_t S>
std::array<double, S> multiply(const std::array<double, S>& a, const std::array<double, S>& b) {
  constexpr std::size_t n = S == 9 ? 3 : 4;
  static_assert(n * n == S, "multiply takes 3x3 or 4x4 matrices");
  std::array<double, S> r{};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < n; ++k) r[n * i + j] += a[n * i + k] * b[n * k + j];
  return r;
}

/// the transpose of a row-major square matrix (for a rotation, its inverse)
template <std::size_t S>
std::array<double, S> transpose(const std::array<double, S>& m) {
  constexpr std::size_t n = S == 9 ? 3 : 4;
  static_assert(n * n == S, "transpose takes 3x3 or 4x4 matrices");
  std::array<double, S> t{};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) t[n * j + i] = m[n * i + j];
  return t;
}

/// m v
inline Vec3 rotate(const Mat3& m, const Vec3& v) {
  return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}

/// the point m (p, 1), divided by its w
inline Vec3 transform_point(const Mat4& m, const Vec3& p) {
  const double w = m[12] * p[0] + m[13] * p[1] + m[14] * p[2] + m[15];
  return {(m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3]) / w,
          (m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7]) / w,
          (m[8] * p[0] + m[9] * p[1] + m[10] * p[2] + m[11]) / w};
}

/// v' m v, the quadratic form of a 3x3 matrix (e.g. an inertia tensor about a unit axis)
inline double quadratic_form(const Mat3& m, const Vec3& v) { return dot(v, rotate(m, v)); }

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

/// a rotation taking the local z axis onto the direction `d` (any length > 0); capsules and
/// cylinders lie along their local z, so this lays them along `d`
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

/// column j of a 3x3 matrix (for a rotation, body axis j in world coordinates)
inline Vec3 column(const Mat3& m, std::size_t j) { return {m[j], m[3 + j], m[6 + j]}; }

/// a rotation's up axis (its local z) in world coordinates
inline Vec3 up_axis(const Mat3& m) { return column(m, 2); }

/// a rotation's roll about its own x axis, rad, from the world z components of its y and z axes
/// (positive: its +y side lifted)
inline double roll_about_x(const Mat3& m) { return std::atan2(column(m, 1)[2], column(m, 2)[2]); }

// 4x4 transforms: affine maps built from readable parts, row-major like the rest

/// the affine map x -> linear x + translation, as a 4x4 matrix (bottom row 0 0 0 1)
inline Mat4 affine(const Mat3& linear, const Vec3& translation) {
  // clang-format off
  return {linear[0], linear[1], linear[2], translation[0],
          linear[3], linear[4], linear[5], translation[1],
          linear[6], linear[7], linear[8], translation[2],
          0,         0,         0,         1};
  // clang-format on
}

/// the map x -> (s0 x0, s1 x1, s2 x2) + translation: a scale along the axes, then a shift
inline Mat4 scale_translate(const Vec3& s, const Vec3& translation) {
  return affine({s[0], 0, 0, 0, s[1], 0, 0, 0, s[2]}, translation);
}

}  // namespace playful
