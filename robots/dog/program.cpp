// program.cpp: the dog's programs: dog_barriers, the paper's main experiment (the dog rests in
// the innermost of three concentric squares of barriers of increasing height, held at first,
// then released; learning by the time loop error makes it move, and over time it crosses the
// barriers), and hippodog, the spherical-trunk dog without support in the same arena.
#include "playful/robots/dog/program.hpp"

#include <memory>

#include "playful/sim/analysis/barrier_metrics.hpp"
#include "playful/sim/analysis/legged.hpp"

namespace playful::sim {

namespace {

// a dog in the barrier arena in the published setup (docs/bodies.md): gravity 3 m/s^2, a control
// step every 2 physics steps of 0.01 s, coloured sensor noise 0.1 (tau 0.05), the homeokinetic
// brain with epsC = epsA = 0.1, steps4Delay 2, steps4Averaging 2 and the "root" normalisation on
// both learning steps, the body held for 1 s; QuickStep with 10 sweeps (the dog's torque servos
// add no solver rows: 10 sweeps match dWorldStep). Its metrics: when it crossed each barrier, its
// falls (with `recovery_median`, also how long the ended ones lasted); its modes: the legged ones
std::unique_ptr<DogInBarriers> dog_program(const physics::DogConfig& dog,
                                           bool recovery_median = false) {
  auto s = std::make_unique<DogInBarriers>("dog");
  s->world.gravity = 3.0;
  s->world.timestep = 0.01;
  s->world.stepper = physics::Stepper::quick;
  s->world.quick_iterations = 10;
  auto& hk = s->brain.homeokinesis;
  hk.epsC = 0.1;
  hk.epsA = 0.1;
  hk.steps4Delay = 2;
  hk.steps4Averaging = 2;
  use_root_normalisation(s->brain);
  // DEP's loop gain chosen on the dog's tuning seeds 1-5 (scripts/results/tuning/dep_dog.toml):
  // of the settings fallen under 1 % of the time, the one that took most seeds into the third
  // ring in 30 minutes
  s->brain.dep.kappa = 1.1;
  s->experiment.control_interval = 2;
  s->experiment.hold_time = 1.0;
  s->experiment.noise.kind = control::NoiseKind::coloured;
  s->experiment.noise.strength = 0.1;
  s->experiment.noise.tau = 0.05;
  s->body = dog;
  s->modes = std::make_unique<LeggedModes>();
  s->metrics.push_back(
      [](const Assembly& a) { return std::make_unique<BarrierMetrics>(*a.arena); });
  s->metrics.push_back([recovery_median](const Assembly&) {
    return std::make_unique<FallMetrics>(0.3, 0.7, recovery_median);
  });
  return s;
}

}  // namespace

std::unique_ptr<DogInBarriers> dog_barriers_setup() { return dog_program(physics::DogConfig{}); }

std::unique_ptr<DogInBarriers> hippodog_setup() {
  return dog_program(physics::hippodog_config(), true);
}

}  // namespace playful::sim

namespace {
std::unique_ptr<playful::sim::ProgramSetup> dog_barriers() {
  return playful::sim::dog_barriers_setup();
}
std::unique_ptr<playful::sim::ProgramSetup> hippodog() { return playful::sim::hippodog_setup(); }
}  // namespace

PLAYFUL_PROGRAM(dog_barriers,
                "the dog in the concentric barrier arena, driven by the homeokinetic brain", "10m",
                dog_barriers);
PLAYFUL_PROGRAM(hippodog, "the spherical-trunk dog without support in the barrier arena", "10m",
                hippodog);
