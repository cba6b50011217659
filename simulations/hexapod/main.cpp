// hexapod: the six-legged walker on a flat floor, driven by the homeokinetic brain from rest (12
// motors: a hip and a knee servo per leg). summary.json reports when it left rest, how far and
// how fast it went.
#include <playful/physics/bodies/hexapod.hpp>
#include <playful/playful.hpp>

int main(int argc, char** argv) {
  using namespace playful;
  sim::Program program("hexapod", "the hexapod on a flat floor, driven by the homeokinetic brain",
                       "5m");
  // full gravity, control every physics step, coloured sensor noise 0.05, the root
  // normalisation of both learning steps (docs/bodies.md, "Hexapod")
  physics::WorldConfig world;
  // the exact stepper: under QuickStep the splayed feet of the standing hexapod creep outwards
  world.stepper = physics::Stepper::step;
  physics::HexapodConfig hexapod;
  physics::FloorConfig floor;
  sim::BrainConfig brain;
  brain.homeokinesis.ctrl_norm = control::ErrorNorm::root;
  brain.homeokinesis.model_norm = control::ErrorNorm::root;
  sim::ExperimentConfig experiment;
  experiment.noise.strength = 0.05;

  // the camera closer than the default: the hexapod is half the dog's size
  program.camera().distance = 1.4;
  program.camera().height = 1.1;

  world.bind(program.params());
  hexapod.bind(program.params(), "hexapod");
  floor.bind(program.params(), "arena");
  brain.bind(program.params());
  experiment.bind(program.params());

  return program.main(argc, argv, [&](sim::Run& run) {
    physics::World w(world, run.seed());
    physics::FlatFloor arena(w, floor);
    physics::Hexapod body(w, hexapod);
    auto controller = sim::make_brain(body.sensor_count(), body.motor_count(), brain);
    sim::Experiment e(w, body, *controller, &arena, experiment, run.seed());
    sim::FallMetrics falls;  // toppled onto its side or back
    run.add_metric(falls);
    return run.execute(e);
  });
}
