// hippodog: the dog with a spherical trunk and no support box, in the barrier arena. It can fall
// over and must get back onto its feet by itself; summary.json counts its falls and recoveries
// and the share of time spent fallen, besides the barrier crossings.
#include <playful/sim/app/programs.hpp>

// the set-up (world, body, arena, brain, their defaults and the metrics) is in the library,
// sim::bundled_program("hippodog") in src/sim/programs/, which the Python module builds too
int main(int argc, char** argv) { return playful::sim::bundled_main("hippodog", argc, argv); }
