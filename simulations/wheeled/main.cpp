// wheeled: the two-wheeled robot in a walled square, driven by the homeokinetic brain from
// rest (2 motors = wheel rate targets, 2 sensors = measured wheel rates). It starts to drive
// back and forth and explores the walls; summary.json reports its distance and mean speed.
#include <playful/physics/bodies/wheeled.hpp>
#include <playful/playful.hpp>

int main(int argc, char** argv) {
  using namespace playful;
  sim::Program program("wheeled", "the two-wheeled robot in a walled square arena", "3m");
  // a square of 3 m across for a robot 0.4 m long, so that it meets the walls within minutes;
  // sensor noise 0.05, root normalisation of both learning steps
  physics::WorldConfig world;
  physics::WheeledConfig wheeled;
  physics::WalledSquareConfig arena;
  arena.half_size = 1.5;
  arena.wall_height = 0.3;
  sim::BrainConfig brain;
  brain.homeokinesis.ctrl_norm = control::ErrorNorm::root;
  brain.homeokinesis.model_norm = control::ErrorNorm::root;
  sim::ExperimentConfig experiment;
  experiment.noise.strength = 0.05;

  world.bind(program.params());
  wheeled.bind(program.params(), "wheeled");
  arena.bind(program.params(), "arena");
  brain.bind(program.params());
  experiment.bind(program.params());

  return program.main(argc, argv, [&](sim::Run& run) {
    physics::World w(world, run.seed());
    physics::WalledSquare square(w, arena);
    physics::Wheeled body(w, wheeled);
    auto controller = sim::make_brain(body.sensor_count(), body.motor_count(), brain);
    sim::Experiment e(w, body, *controller, &square, experiment, run.seed());
    return run.execute(e);
  });
}
