// dog_barriers: the paper's main experiment. The dog rests in the innermost of three concentric
// squares of barriers of increasing height, held at first and then released, its brain in the
// "do nothing" state. Learning by the time loop error makes it move, and over time it crosses the
// barriers. summary.json reports when it left rest and when it crossed each barrier.
#include <playful/sim/app/programs.hpp>

// the set-up (world, body, arena, brain, their defaults and the metrics) is in the library,
// sim::bundled_program("dog_barriers") in src/sim/programs/, which the Python module builds too
int main(int argc, char** argv) { return playful::sim::bundled_main("dog_barriers", argc, argv); }
