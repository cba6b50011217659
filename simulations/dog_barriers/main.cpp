// dog_barriers: the paper's main experiment. The dog rests in the innermost of three concentric
// squares of barriers of increasing height, held at first and then released, its brain in the
// "do nothing" state. Learning by the time loop error makes it move, and over time it crosses the
// barriers. summary.json reports when it left rest and when it crossed each barrier.
#include <playful/physics/bodies/dog.hpp>
#include <playful/playful.hpp>

int main(int argc, char** argv) {
  using namespace playful;
  sim::Program program("dog_barriers", "the dog in the concentric barrier arena, driven by the homeokinetic brain",
                       "10m");
  // the published setup (docs/bodies.md): gravity 3, control every 2 physics steps of 0.01 s,
  // coloured sensor noise 0.1, epsC = epsA = 0.1, delay 2, averaging 2, root normalisation
  physics::WorldConfig world;
  world.gravity = 3.0;
  // the reference dog with its support box (docs/results.md compares other box settings)
  physics::DogConfig dog;
  physics::BarrierArenaConfig arena;
  sim::BrainConfig brain;
  auto& hk = brain.homeokinesis;
  hk.epsC = 0.1;
  hk.epsA = 0.1;
  hk.steps4Delay = 2;
  hk.steps4Averaging = 2;
  hk.ctrl_norm = control::ErrorNorm::root;
  hk.model_norm = control::ErrorNorm::root;
  sim::ExperimentConfig experiment;
  experiment.control_interval = 2;
  experiment.hold_time = 1.0;
  experiment.noise.strength = 0.1;
  experiment.noise.tau = 0.05;

  world.bind(program.params());
  dog.bind(program.params(), "dog");
  arena.bind(program.params(), "arena");
  brain.bind(program.params());
  experiment.bind(program.params());

  return program.main(argc, argv, [&](sim::Run& run) {
    physics::World w(world, run.seed());
    physics::BarrierArena barriers(w, arena);
    physics::Dog body(w, dog);
    auto controller = sim::make_brain(body.sensor_count(), body.motor_count(), brain);
    sim::Experiment e(w, body, *controller, &barriers, experiment, run.seed());
    sim::BarrierMetrics crossing(barriers);
    sim::FallMetrics falls;
    run.add_metric(crossing);
    run.add_metric(falls);
    return run.execute(e);
  });
}
