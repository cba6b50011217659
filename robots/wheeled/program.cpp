// program.cpp: the wheeled program: the two-wheeled robot in a walled square arena.
#include <memory>

#include "playful/physics/arena.hpp"
#include "playful/robots/wheeled/modes.hpp"
#include "playful/robots/wheeled/wheeled.hpp"
#include "playful/sim/app/setup.hpp"

namespace {

using namespace playful;

// a square of 3 m across for a robot 0.4 m long, so that it meets the walls within minutes;
// sensor noise 0.05, root normalisation. Its DEP settings are DEP's own (not tuned on this body)
std::unique_ptr<sim::ProgramSetup> wheeled() {
  auto s = std::make_unique<sim::BodySetup<physics::Wheeled, physics::WalledSquare>>("wheeled");
  s->arena.half_size = 1.5;
  s->arena.wall_height = 0.3;
  sim::use_root_normalisation(s->brain);
  s->experiment.noise.strength = 0.05;
  s->modes = std::make_unique<sim::WheeledModes>();
  return s;
}

}  // namespace

PLAYFUL_PROGRAM(wheeled, "the two-wheeled robot in a walled square arena", "3m", wheeled);
