// bodies.cpp: the set-ups of the bundled programs with a world (simulations/<name>/main.cpp
// runs each): every default a program changes from the configs' own, and its metrics.
#include "playful/robots/crawler/crawler.hpp"
#include "playful/robots/dog/dog.hpp"
#include "playful/robots/hexapod/hexapod.hpp"
#include "playful/robots/snake/snake.hpp"
#include "playful/robots/sphere/sphere.hpp"
#include "playful/robots/stamper/stamper.hpp"
#include "playful/robots/wheeled/wheeled.hpp"
#include "playful/sim/app/presets.hpp"
#include "sim/app/programs/setups.hpp"

namespace playful::sim::programs {

namespace {

using DogInBarriers = BodyOnArena<physics::BarrierArena, physics::BarrierArenaConfig, physics::Dog,
                                  physics::DogConfig>;

// the root normalisation of both learning steps, which keeps them bounded (the dog's)
void root_normalisation(BrainConfig& brain) {
  brain.homeokinesis.ctrl_norm = control::ErrorNorm::root;
  brain.homeokinesis.model_norm = control::ErrorNorm::root;
}

// a dog in the barrier arena in the published setup (docs/bodies.md,
// sim::dog_reference_setup); when it crossed each barrier, and its falls (with
// `recovery_median`, also how long the ended ones lasted)
std::unique_ptr<ProgramSetup> dog_program(const physics::DogConfig& dog,
                                          bool recovery_median = false) {
  auto s = std::make_unique<DogInBarriers>("dog");
  dog_reference_setup(s->world, s->brain, s->experiment);
  s->body = dog;
  s->barrier_metrics = true;
  s->fall_metrics = true;
  s->recovery_median = recovery_median;
  return s;
}

}  // namespace

std::unique_ptr<ProgramSetup> dog_barriers() {
  // the reference dog with its support box (docs/results.md compares other box settings)
  return dog_program(physics::DogConfig{});
}

std::unique_ptr<ProgramSetup> hippodog() {
  // the hippodog body: a spherical trunk and no support box; how long its falls last
  return dog_program(physics::hippodog_config(), true);
}

std::unique_ptr<ProgramSetup> snake() {
  // the reference snakes (docs/bodies.md) under full gravity, coloured sensor noise 0.05, the
  // root normalisation; the hurling snake's head motion (does it keep hurling?)
  auto s = std::make_unique<
      BodyOnArena<physics::FlatFloor, physics::FloorConfig, physics::Snake, physics::SnakeConfig>>(
      "snake");
  root_normalisation(s->brain);
  s->experiment.noise.strength = 0.05;
  s->head_metrics = [](const physics::SnakeConfig& c) {
    return c.kind == physics::SnakeKind::hurling;
  };
  return s;
}

std::unique_ptr<ProgramSetup> sphere() {
  // the rolling experiments' slider range (0.35 x diameter, docs/bodies.md) in a walled square
  // of 8 m, full gravity, sensor noise 0.05, root normalisation; the body registers its spin
  // friction as a world step hook
  auto s = std::make_unique<BodyOnArena<physics::WalledSquare, physics::WalledSquareConfig,
                                        physics::Sphere, physics::SphereConfig>>("sphere");
  s->body.range_fraction = 0.35;
  s->arena.half_size = 4.0;
  s->arena.wall_height = 0.5;
  root_normalisation(s->brain);
  s->experiment.noise.strength = 0.05;
  return s;
}

std::unique_ptr<ProgramSetup> wheeled() {
  // a square of 3 m across for a robot 0.4 m long, so that it meets the walls within minutes;
  // sensor noise 0.05, root normalisation
  auto s = std::make_unique<BodyOnArena<physics::WalledSquare, physics::WalledSquareConfig,
                                        physics::Wheeled, physics::WheeledConfig>>("wheeled");
  s->arena.half_size = 1.5;
  s->arena.wall_height = 0.3;
  root_normalisation(s->brain);
  s->experiment.noise.strength = 0.05;
  return s;
}

std::unique_ptr<ProgramSetup> stamper() {
  // full gravity, a physics step of 0.01 s and control every 2 steps (50 Hz), sensor noise 0.05,
  // root normalisation (docs/bodies.md, "Rocking stamper"); toppling onto its side is a fall
  auto s = std::make_unique<BodyOnArena<physics::FlatFloor, physics::FloorConfig, physics::Stamper,
                                        physics::StamperConfig>>("stamper");
  // the exact stepper: under QuickStep the resting stamper jitters from foot to foot by about a
  // degree (its two feet are bodies of their own, fixed to the trunk)
  s->world.stepper = physics::Stepper::step;
  // a softer global constraint mixing than the default 1e-5, which keeps the exact solver's LCP
  // well posed when a foot lands on the floor (docs/bodies.md)
  s->world.cfm = 1e-4;
  root_normalisation(s->brain);
  s->experiment.control_interval = 2;
  s->experiment.noise.strength = 0.05;
  s->fall_metrics = true;
  return s;
}

std::unique_ptr<ProgramSetup> long_snake() {
  // sim::long_snake_setup (the benchmarks time the same setup)
  auto s = std::make_unique<
      BodyOnArena<physics::FlatFloor, physics::FloorConfig, physics::Snake, physics::SnakeConfig>>(
      "snake");
  long_snake_setup(s->world, s->body, s->brain, s->experiment);
  return s;
}

std::unique_ptr<ProgramSetup> hexapod() {
  // full gravity, control every physics step, coloured sensor noise 0.05, root normalisation
  // (docs/bodies.md, "Hexapod"); toppling onto its side or back is a fall
  auto s = std::make_unique<BodyOnArena<physics::FlatFloor, physics::FloorConfig, physics::Hexapod,
                                        physics::HexapodConfig>>("hexapod");
  // the exact stepper: under QuickStep the splayed feet of the standing hexapod creep outwards
  s->world.stepper = physics::Stepper::step;
  root_normalisation(s->brain);
  s->experiment.noise.strength = 0.05;
  s->fall_metrics = true;
  // the camera closer than the default: the hexapod is half the dog's size
  s->camera_distance = 1.4;
  s->camera_height = 1.1;
  return s;
}

std::unique_ptr<ProgramSetup> crawler() {
  // the configs' own defaults
  return std::make_unique<BodyOnArena<physics::FlatFloor, physics::FloorConfig, physics::Crawler,
                                      physics::CrawlerConfig>>("crawler");
}

}  // namespace playful::sim::programs
