// arena.hpp: the environments a robot lives in: a flat floor, a walled square and the paper's
// concentric barrier squares. An arena builds square rings of static walls into a World,
// describes them (rings()) and says from them which ring of the floor a point is in.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "playful/params.hpp"
#include "playful/physics/world.hpp"

namespace playful::physics {

/// One square ring of walls centred on the origin, as an arena builds it.
struct Ring {
  double half_size = 1.0;  ///< the walls' centre line, max(|x|, |y|), m
  double thickness = 0.2;  ///< wall thickness, m
  double height = 0.5;     ///< wall height above the floor, m
  /// true: a barrier between two rings of the floor (ring() counts it, crossed() watches it);
  /// false: a bounding wall, built and drawn only
  bool barrier = true;
};

/// An environment built into a World. Its rings() go from the inside out, the barriers first; N
/// barriers divide the floor into N + 1 rings, numbered 0 (inside every barrier) to N.
class Arena {
 public:
  virtual ~Arena() = default;
  /// a short name, e.g. "barriers"
  virtual std::string name() const = 0;
  /// every square ring built, from the inside out: the barriers, then the bounding walls
  std::span<const Ring> rings() const { return rings_; }
  /// the number of barriers N (0 for a plain floor)
  int barrier_count() const { return barriers_; }
  /// the ring a point is in: the number of barriers whose centre line lies inside max(|x|, |y|)
  /// of the point, 0 .. barrier_count()
  int ring(const Vec3& point) const;
  /// true when `point` is more than cross_margin() beyond barrier i's outer face; throws
  /// std::out_of_range unless 0 <= i < barrier_count()
  bool crossed(int barrier, const Vec3& point) const;
  /// how far beyond a barrier's outer face a point counts as having crossed it, m
  double cross_margin() const { return cross_margin_; }

 protected:
  /// an arena whose barriers count as crossed `cross_margin` (m) beyond their outer face
  explicit Arena(double cross_margin = 0) : cross_margin_(cross_margin) {}
  /// builds `ring` into `world` as four static boxes and adds it to rings(); the barriers must
  /// come before the walls, each list from the inside out
  void add_ring(World& world, const Ring& ring, const Material& material, const Colour& colour);

 private:
  std::vector<Ring> rings_;
  int barriers_ = 0;
  double cross_margin_;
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
  /// the configuration type (sim::BodySetup reads it)
  using Config = FloorConfig;
  /// adds the ground to `world`
  FlatFloor(World& world, const FloorConfig& config = {});
  std::string name() const override { return "floor"; }
};

/// Parameters of the walled square arena.
struct WalledSquareConfig {
  double half_size = 4.0;       ///< distance from the centre to the wall's centre line, m
  double wall_height = 0.5;     ///< m
  double wall_thickness = 0.2;  ///< m
  /// build the four walls; false leaves the open floor of the original's reinforcement runs
  bool walls = true;
  Material ground{.friction = 1.0};  ///< floor surface
  Material wall{.friction = 0.9};    ///< wall surface
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "arena") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "arena");
};

/// A floor inside a square of four walls, its one barrier: ring() is 0 inside, 1 outside them,
/// and crossed(0) is true once the point is beyond their outer face. Without its walls
/// (`walls` false) it is an endless floor with no barrier, named "floor".
class WalledSquare : public Arena {
 public:
  /// the configuration type (sim::BodySetup reads it)
  using Config = WalledSquareConfig;
  /// adds the ground and, unless config.walls is false, the walls to `world`
  WalledSquare(World& world, const WalledSquareConfig& config = {});
  std::string name() const override { return rings().empty() ? "floor" : "walled_square"; }
};

/// Parameters of the concentric barrier arena: N square rings of barriers around the start (the
/// paper's three of increasing height by default), and an optional outer wall.
struct BarrierArenaConfig {
  /// the most barriers the lists may hold (docs/command-line.md says why)
  static constexpr int max_barriers = 16;
  /// barrier centre lines from the inside out, max(|x|,|y|), m; one per barrier
  std::vector<double> positions{2.1, 4.1, 6.1};
  /// barrier heights above the floor, m; one per barrier, as many as positions
  std::vector<double> heights{0.06, 0.21, 0.36};
  double thickness = 0.2;       ///< barrier and wall thickness, m
  bool outer_wall = true;       ///< build the outer boundary wall
  double outer_position = 8.1;  ///< outer wall centre line, m
  double outer_height = 0.51;   ///< outer wall height, m
  double cross_margin =
      0.5;  ///< a barrier is crossed when the centre is this far beyond its outer face, m
  Material ground{.friction = 1.0};  ///< floor surface
  Material wall{.friction = 0.9};    ///< barrier surface (plastic-like)
  /// throws InputError naming the bad member (its full key under `prefix`)
  void validate(const std::string& prefix = "arena") const;
  /// declares every member under "<prefix>.<member>"
  void bind(ParamTable& table, const std::string& prefix = "arena");
};

/// The paper's arena of concentric barrier squares (three by default, as many as the config
/// lists) and an optional outer wall: ring() is 0 in the innermost square .. barrier_count()
/// outside every barrier.
class BarrierArena : public Arena {
 public:
  /// the configuration type (sim::BodySetup reads it)
  using Config = BarrierArenaConfig;
  /// adds the ground, the barriers and the outer wall to `world`
  BarrierArena(World& world, const BarrierArenaConfig& config = {});
  std::string name() const override { return "barriers"; }
  /// the configuration
  const BarrierArenaConfig& config() const { return cfg_; }

 private:
  BarrierArenaConfig cfg_;
};

/// Adds the four walls of a square ring to `world` as static boxes standing on the floor.
void add_square_ring(World& world, const Ring& ring, const Material& material,
                     const Colour& colour);

}  // namespace playful::physics
