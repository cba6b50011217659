// dog_barriers: the paper's main experiment. The dog rests in the innermost of three concentric
// squares of barriers of increasing height, held at first and then released, its brain in the
// "do nothing" state. Learning by the time loop error makes it move, and over time it crosses the
// barriers. summary.json reports when it left rest and when it crossed each barrier.
#include <playful/physics/bodies/dog.hpp>
#include <playful/playful.hpp>

int main(int argc, char** argv) {
  using namespace playful;
  sim::Program program("dog_barriers",
                       "the dog in the concentric barrier arena, driven by the homeokinetic brain",
                       "10m");
  // the published setup (docs/bodies.md, sim::dog_reference_setup)
  physics::WorldConfig world;
  sim::BrainConfig brain;
  sim::ExperimentConfig experiment;
  sim::dog_reference_setup(world, brain, experiment);
  // the reference dog with its support box (docs/results.md compares other box settings)
  physics::DogConfig dog;
  physics::BarrierArenaConfig arena;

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
