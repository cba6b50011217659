// program.cpp: the stamper program: the rocking stamper on a flat floor.
#include <memory>

#include "playful/physics/arena.hpp"
#include "playful/robots/stamper/modes.hpp"
#include "playful/robots/stamper/stamper.hpp"
#include "playful/sim/app/setup.hpp"

namespace {

using namespace playful;

// full gravity, a physics step of 0.01 s and control every 2 steps (50 Hz), sensor noise 0.05,
// root normalisation (docs/bodies.md, "Rocking stamper"); toppling onto its side is a fall. Its
// DEP settings are DEP's own (not tuned on this body)
std::unique_ptr<sim::ProgramSetup> stamper() {
  auto s = std::make_unique<sim::BodySetup<physics::Stamper, physics::FlatFloor>>("stamper");
  // the exact stepper: under QuickStep the resting stamper jitters from foot to foot by about a
  // degree (its two feet are bodies of their own, fixed to the trunk)
  s->world.stepper = physics::Stepper::step;
  // a softer global constraint mixing than the default 1e-5, which keeps the exact solver's LCP
  // well posed when a foot lands on the floor (docs/bodies.md)
  s->world.cfm = 1e-4;
  sim::use_root_normalisation(s->brain);
  s->experiment.control_interval = 2;
  s->experiment.noise.strength = 0.05;
  s->modes = std::make_unique<sim::StamperModes>();
  s->metrics.push_back([](const sim::Assembly&) { return std::make_unique<sim::FallMetrics>(); });
  return s;
}

}  // namespace

PLAYFUL_PROGRAM(stamper, "the rocking stamper on a flat floor", "5m", stamper);
