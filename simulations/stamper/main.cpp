// stamper: the rocking stamper on a flat floor, driven by the homeokinetic brain from rest (1
// motor, the arm; 3 sensors). The paper names it among the bodies whose behaviour modes emerge;
// summary.json's metrics.modes report how it rocks (roll amplitude, rocks per minute) and stamps
// (a foot lifted off the floor and put down again).
#include <playful/physics/bodies/stamper.hpp>
#include <playful/playful.hpp>

int main(int argc, char** argv) {
  using namespace playful;
  sim::Program program("stamper", "the rocking stamper on a flat floor", "5m");
  // full gravity, a physics step of 0.01 s and control every 2 steps (50 Hz), sensor noise 0.05,
  // the root normalisation of both learning steps (docs/bodies.md, "Rocking stamper")
  physics::WorldConfig world;
  // the exact stepper: under QuickStep the resting stamper jitters from foot to foot by about a
  // degree (its two feet are bodies of their own, fixed to the trunk)
  world.stepper = physics::Stepper::step;
  // a softer global constraint mixing than the default 1e-5, which keeps the exact solver's LCP
  // well posed when a foot lands on the floor (docs/bodies.md)
  world.cfm = 1e-4;
  physics::StamperConfig stamper;
  physics::FloorConfig floor;
  sim::BrainConfig brain;
  brain.homeokinesis.ctrl_norm = control::ErrorNorm::root;
  brain.homeokinesis.model_norm = control::ErrorNorm::root;
  sim::ExperimentConfig experiment;
  experiment.control_interval = 2;
  experiment.noise.strength = 0.05;

  world.bind(program.params());
  stamper.bind(program.params(), "stamper");
  floor.bind(program.params(), "arena");
  brain.bind(program.params());
  experiment.bind(program.params());

  return program.main(argc, argv, [&](sim::Run& run) {
    physics::World w(world, run.seed());
    physics::FlatFloor arena(w, floor);
    physics::Stamper body(w, stamper);
    auto controller = sim::make_brain(body.sensor_count(), body.motor_count(), brain);
    sim::Experiment e(w, body, *controller, &arena, experiment, run.seed());
    sim::FallMetrics falls;  // toppled onto its side
    run.add_metric(falls);
    return run.execute(e);
  });
}
