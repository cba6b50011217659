// arena.hpp: the environments a robot lives in: a flat floor, a walled square and the paper's
// concentric barrier squares. An arena builds static obstacles into a World and can say which
// ring a point is in.
#pragma once

#include <array>
#include <string>

#include "playful/params.hpp"
#include "playful/physics/world.hpp"

namespace playful::physics {

/// An environment built into a World.
class Arena {
 public:
  virtual ~Arena() = default;
  /// a short name, e.g. "barriers"
  virtual std::string name() const = 0;
  /// the ring a point is in: 0 = innermost region .. ring_count() = outside every barrier
  virtual int ring(const Vec3& point) const = 0;
  /// number of barriers that define rings (0 for a plain floor)
  virtual int ring_count() const = 0;
};

/// Parameters of the flat open floor.
struct FloorConfig {
  Material ground{.friction = 1.0};  ///< floor surface
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "arena") const { validate_bound(*this, prefix); }
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "arena") {
    ground.bind(table, prefix + ".ground");
  }
};

/// A flat, endless floor at z = 0.
class FlatFloor : public Arena {
 public:
  /// adds the ground to `world`
  FlatFloor(World& world, const FloorConfig& config = {});
  std::string name() const override { return "floor"; }
  int ring(const Vec3&) const override { return 0; }
  int ring_count() const override { return 0; }
};

/// Parameters of the walled square arena.
struct WalledSquareConfig {
  double half_size = 4.0;            ///< distance from the centre to the wall's centre line, m
  double wall_height = 0.5;          ///< m
  double wall_thickness = 0.2;       ///< m
  Material ground{.friction = 1.0};  ///< floor surface
  Material wall{.friction = 0.9};    ///< wall surface
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "arena") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "arena");
};

/// A floor inside a square of four walls. ring() is 0 inside, 1 outside the walls.
class WalledSquare : public Arena {
 public:
  /// adds the ground and the walls to `world`
  WalledSquare(World& world, const WalledSquareConfig& config = {});
  std::string name() const override { return "walled_square"; }
  int ring(const Vec3& point) const override;
  int ring_count() const override { return 1; }

 private:
  WalledSquareConfig cfg_;
};

/// Parameters of the concentric barrier arena (bodies.md): three square rings of barriers of
/// increasing height around the start, and an optional outer wall.
struct BarrierArenaConfig {
  std::array<double, 3> positions{2.1, 4.1, 6.1};   ///< barrier centre lines, max(|x|,|y|), m
  std::array<double, 3> heights{0.06, 0.21, 0.36};  ///< barrier heights above the floor, m
  double thickness = 0.2;                           ///< barrier and wall thickness, m
  bool outer_wall = true;                           ///< build the outer boundary wall
  double outer_position = 8.1;                      ///< outer wall centre line, m
  double outer_height = 0.51;                       ///< outer wall height, m
  double cross_margin =
      0.5;  ///< a barrier is crossed when the centre is this far beyond its outer face, m
  Material ground{.friction = 1.0};  ///< floor surface
  Material wall{.friction = 0.9};    ///< barrier surface (plastic-like)
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "arena") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "arena");
};

/// The paper's arena of three concentric barrier squares. ring(p) counts the barriers whose
/// centre line lies inside max(|x|, |y|) of p: 0 = innermost square .. 3 = outside all three.
class BarrierArena : public Arena {
 public:
  /// adds the ground, the barriers and the outer wall to `world`
  BarrierArena(World& world, const BarrierArenaConfig& config = {});
  std::string name() const override { return "barriers"; }
  int ring(const Vec3& point) const override;
  int ring_count() const override { return 3; }
  /// true when `point` is more than cross_margin beyond barrier i's outer face (i in 0..2)
  bool crossed(int barrier, const Vec3& point) const;
  /// the configuration
  const BarrierArenaConfig& config() const { return cfg_; }

 private:
  BarrierArenaConfig cfg_;
};

/// Adds the four walls of a square ring, centre line at `half`, to `world` as static boxes.
void add_square_ring(World& world, double half, double thickness, double height,
                     const Material& material, const Colour& colour);

}  // namespace playful::physics
