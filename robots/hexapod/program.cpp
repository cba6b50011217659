// program.cpp: the hexapod program: the hexapod on a flat floor.
#include <memory>

#include "playful/physics/arena.hpp"
#include "playful/robots/hexapod/hexapod.hpp"
#include "playful/sim/analysis/legged.hpp"
#include "playful/sim/app/setup.hpp"

namespace {

using namespace playful;

// full gravity, control every physics step, coloured sensor noise 0.05, root normalisation
// (docs/bodies.md, "Hexapod"); toppling onto its side or back is a fall; the legged modes with
// the six-legged gaits
std::unique_ptr<sim::ProgramSetup> hexapod() {
  auto s = std::make_unique<sim::BodySetup<physics::Hexapod, physics::FlatFloor>>("hexapod");
  // the exact stepper: under QuickStep the splayed feet of the standing hexapod creep outwards
  s->world.stepper = physics::Stepper::step;
  sim::use_root_normalisation(s->brain);
  // DEP's settings chosen on the tuning seeds 1-10 (scripts/results/tuning/dep_hexapod.toml): the
  // fastest that fell on none of them; at DEP's own kappa 5 the hexapod falls over
  s->brain.dep.kappa = 1.2;
  s->brain.dep.urate = 0.05;
  s->experiment.noise.strength = 0.05;
  s->modes = std::make_unique<sim::LeggedModes>();
  s->metrics.push_back([](const sim::Assembly&) { return std::make_unique<sim::FallMetrics>(); });
  // the camera closer than the default: the hexapod is half the dog's size
  s->camera_distance = 1.4;
  s->camera_height = 1.1;
  return s;
}

}  // namespace

PLAYFUL_PROGRAM(hexapod, "the hexapod on a flat floor, driven by the homeokinetic brain", "5m",
                hexapod);
