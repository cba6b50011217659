// program.cpp: the sphere program: the spherical robot, rolled by three masses on sliders inside
// its shell, in a walled square arena.
#include <memory>

#include "playful/physics/arena.hpp"
#include "playful/robots/sphere/modes.hpp"
#include "playful/robots/sphere/sphere.hpp"
#include "playful/sim/app/setup.hpp"

namespace {

using namespace playful;

// the rolling experiments' slider range (0.35 x diameter, docs/bodies.md) in a walled square of
// 8 m, full gravity, sensor noise 0.05, root normalisation; the body registers its spin friction
// as a world step hook. Its DEP settings are DEP's own (not tuned on this body)
std::unique_ptr<sim::ProgramSetup> sphere() {
  auto s = std::make_unique<sim::BodySetup<physics::Sphere, physics::WalledSquare>>("sphere");
  s->body.range_fraction = 0.35;
  s->arena.half_size = 4.0;
  s->arena.wall_height = 0.5;
  sim::use_root_normalisation(s->brain);
  s->experiment.noise.strength = 0.05;
  s->modes = std::make_unique<sim::SphereModes>();
  return s;
}

}  // namespace

PLAYFUL_PROGRAM(sphere, "the spherical robot in a walled square arena", "3m", sphere);
