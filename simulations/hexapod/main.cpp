// hexapod: the six-legged walker on a flat floor, driven by the homeokinetic brain from rest (12
// motors: a hip and a knee servo per leg). summary.json reports when it left rest, how far and
// how fast it went.
#include <playful/sim/app/programs.hpp>

// the set-up (world, body, arena, brain, their defaults and the metrics) is in the library,
// sim::bundled_program("hexapod") in src/sim/programs/, which the Python module builds too
int main(int argc, char** argv) { return playful::sim::bundled_main("hexapod", argc, argv); }
