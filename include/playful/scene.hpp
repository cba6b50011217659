// scene.hpp: the plain description of what is to be drawn. physics writes it, render reads it,
// neither depends on the other. Header-only, no dependencies beyond the standard library; its
// vectors and matrices are those of math.hpp.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "playful/math.hpp"

namespace playful {

/// Position (m) and orientation of a shape's centre in the world frame.
struct Pose {
  Vec3 position{0, 0, 0};      ///< centre, m
  Mat3 rotation = kIdentity3;  ///< body-to-world rotation, row-major
};

/// RGBA colour, each channel in [0, 1].
struct Colour {
  float r = 0.8f;  ///< red
  float g = 0.8f;  ///< green
  float b = 0.8f;  ///< blue
  float a = 1.0f;  ///< opacity
};

/// Kinds of drawable shape. Capsules and cylinders lie along their local z axis.
enum class ShapeKind : std::uint8_t { box, sphere, capsule, cylinder, plane };

/// One drawable shape.
struct SceneShape {
  ShapeKind kind = ShapeKind::box;  ///< what to draw
  /// box: full side lengths (x, y, z); sphere: (radius, -, -); capsule and cylinder:
  /// (radius, length of the straight part along local z, -); plane: (half extent x, half extent y,
  /// -).
  Vec3 size{1, 1, 1};
  Pose pose;      ///< where the shape's centre is
  Colour colour;  ///< surface colour
  int group = 0;  ///< free tag: 0 = environment, > 0 = robot parts (for cameras, tests)
};

/// Everything to draw in one frame.
struct Scene {
  std::vector<SceneShape> shapes;  ///< drawable shapes, invisible ones already left out
  /// the robot's main body centre, m: where a follow camera looks when the scene has no robot
  /// shapes (group > 0); with them it frames their bounding box
  Vec3 focus{0, 0, 0};
  bool has_ground = true;  ///< draw the infinite tiled ground plane at z = 0
  /// empty the scene but keep its capacity (no allocation when refilled)
  void clear() { shapes.clear(); }
};

}  // namespace playful
