// crawler: the smallest experiment. Three capsules on two servos lie on a flat floor, wired to
// the homeokinetic brain; left alone, the resting chain starts to wriggle.
#include <playful/sim/app/programs.hpp>

// the set-up (world, body, arena, brain, their defaults and the metrics) is in the library,
// sim::bundled_program("crawler") in src/sim/programs/, which the Python module builds too
int main(int argc, char** argv) { return playful::sim::bundled_main("crawler", argc, argv); }
