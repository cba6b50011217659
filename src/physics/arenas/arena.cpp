// arena.cpp: the square rings of static walls, the rings of the floor they divide, and the
// three arenas.
#include "playful/physics/arena.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace playful::physics {

namespace {

double radius_of(const Vec3& p) { return std::max(std::abs(p[0]), std::abs(p[1])); }

}  // namespace

void add_square_ring(World& world, const Ring& ring, const Material& material,
                     const Colour& colour) {
  // four boxes standing on the floor; the x-walls run the full length to close the corners
  const double half = ring.half_size;
  const double thickness = ring.thickness;
  const double height = ring.height;
  const double length = 2 * half + thickness;
  const std::array<std::pair<Vec3, Vec3>, 4> walls = {{
      {{0, half, height / 2}, {length, thickness, height}},
      {{0, -half, height / 2}, {length, thickness, height}},
      {{half, 0, height / 2}, {thickness, length - 2 * thickness, height}},
      {{-half, 0, height / 2}, {thickness, length - 2 * thickness, height}},
  }};
  for (const auto& [centre, size] : walls) {
    GeomSpec spec;
    spec.shape = Shape::box(size[0], size[1], size[2]);
    spec.offset.position = centre;
    spec.material = material;
    spec.colour = colour;
    spec.category = category::obstacle;
    spec.mask = category::robot;
    world.add_static(spec);
  }
}

void Arena::add_ring(World& world, const Ring& ring, const Material& material,
                     const Colour& colour) {
  if (ring.barrier && barriers_ != static_cast<int>(rings_.size()))
    throw std::logic_error("Arena::add_ring: a barrier after a bounding wall");
  add_square_ring(world, ring, material, colour);
  rings_.push_back(ring);
  if (ring.barrier) ++barriers_;
}

int Arena::ring(const Vec3& point) const {
  const double r = radius_of(point);
  int ring = 0;
  for (int i = 0; i < barriers_; ++i)
    if (r > rings_[static_cast<std::size_t>(i)].half_size) ++ring;
  return ring;
}

bool Arena::crossed(int barrier, const Vec3& point) const {
  if (barrier < 0 || barrier >= barriers_)
    throw std::out_of_range("Arena::crossed: no barrier " + std::to_string(barrier));
  const Ring& b = rings_[static_cast<std::size_t>(barrier)];
  return radius_of(point) > b.half_size + b.thickness / 2 + cross_margin_;
}

FlatFloor::FlatFloor(World& world, const FloorConfig& config) {
  config.validate();
  world.add_ground(config.ground);
}

void WalledSquareConfig::validate(const std::string& prefix) const {
  validate_bound(*this, prefix);
}

void WalledSquareConfig::bind(ParamTable& t, const std::string& p) {
  t.real(p + ".half_size", half_size, {0.5, 1000}, "m",
         "distance from the centre to the walls' centre line");
  t.real(p + ".wall_height", wall_height, {0.01, 100}, "m", "wall height");
  t.real(p + ".wall_thickness", wall_thickness, {0.01, 10}, "m", "wall thickness");
  t.flag(p + ".walls", walls, "build the walls (false: an endless open floor)");
  ground.bind(t, p + ".ground");
  wall.bind(t, p + ".wall");
}

WalledSquare::WalledSquare(World& world, const WalledSquareConfig& config) {
  config.validate();
  world.add_ground(config.ground);
  if (config.walls)
    add_ring(world, {config.half_size, config.wall_thickness, config.wall_height, true},
             config.wall, Colour{0.55f, 0.45f, 0.35f, 1});
}

void BarrierArenaConfig::validate(const std::string& prefix) const {
  validate_bound(*this, prefix);
}

void BarrierArenaConfig::bind(ParamTable& t, const std::string& p) {
  // 1 to max_barriers (16) barriers: room for any staircase of rising rings, while each one
  // adds four static boxes that every physics step tests against the robot, a square to the
  // track plot and an entry to each of the summary's barrier and ring arrays
  const Count barriers{1, max_barriers};
  t.reals(p + ".barrier_positions", positions, {0.1, 1000}, barriers, "m",
          "barrier centre lines from the inside out, max(|x|,|y|), comma-separated");
  t.reals(p + ".barrier_heights", heights, Range::positive(100), barriers, "m",
          "barrier heights above the floor, one per barrier position");
  // the paper's three barriers were once three pairs of keys
  for (int i = 1; i <= 3; ++i) {
    const std::string n = std::to_string(i);
    t.renamed(p + ".barrier" + n + "_position", p + ".barrier_positions");
    t.renamed(p + ".barrier" + n + "_height", p + ".barrier_heights");
  }
  t.real(p + ".thickness", thickness, {0.01, 10}, "m", "barrier and wall thickness");
  t.flag(p + ".outer_wall", outer_wall, "build the outer boundary wall");
  t.real(p + ".outer_position", outer_position, {0.1, 1000}, "m", "outer wall centre line");
  t.real(p + ".outer_height", outer_height, Range::positive(100), "m", "outer wall height");
  t.real(
      p + ".cross_margin", cross_margin, {0, 100}, "m",
      "a barrier counts as crossed when the main body's centre is this far beyond its outer face");
  ground.bind(t, p + ".ground");
  wall.bind(t, p + ".wall");
  // a height for every barrier, each barrier beyond the one inside it, and the outer wall
  // beyond them all (the lists' own checks have run: neither is empty)
  t.check([this, p] {
    if (heights.size() != positions.size())
      throw InputError(p + ".barrier_heights: " + std::to_string(heights.size()) + " heights for " +
                       std::to_string(positions.size()) + " barriers in " + p +
                       ".barrier_positions");
    for (std::size_t i = 1; i < positions.size(); ++i)
      if (!(positions[i] > positions[i - 1] + thickness))
        throw InputError(p + ".barrier_positions: barrier " + std::to_string(i + 1) + " at " +
                         format_real(positions[i]) + " is not beyond barrier " + std::to_string(i) +
                         " at " + format_real(positions[i - 1]) + " plus " + p + ".thickness");
    if (outer_wall && !(outer_position > positions.back() + thickness))
      throw InputError(p + ".outer_position: " + format_real(outer_position) +
                       " is not beyond the last barrier at " + format_real(positions.back()) +
                       " plus " + p + ".thickness");
  });
}

BarrierArena::BarrierArena(World& world, const BarrierArenaConfig& config)
    : Arena(config.cross_margin), cfg_(config) {
  cfg_.validate();
  world.add_ground(cfg_.ground);
  // barriers in warm shades getting darker outwards (the last shade for any further ones), the
  // outer wall grey
  const std::array<Colour, 3> colours = {Colour{0.85f, 0.65f, 0.30f, 1},
                                         Colour{0.80f, 0.45f, 0.25f, 1},
                                         Colour{0.65f, 0.30f, 0.25f, 1}};
  for (std::size_t i = 0; i < cfg_.positions.size(); ++i)
    add_ring(world, {cfg_.positions[i], cfg_.thickness, cfg_.heights[i], true}, cfg_.wall,
             colours[std::min(i, colours.size() - 1)]);
  if (cfg_.outer_wall)
    add_ring(world, {cfg_.outer_position, cfg_.thickness, cfg_.outer_height, false}, cfg_.wall,
             Colour{0.5f, 0.5f, 0.55f, 1});
}

}  // namespace playful::physics
