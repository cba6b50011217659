// long_snake: the long snake on a flat floor, driven by the homeokinetic brain from rest: 26
// capsules on 25 hinges whose axes alternate between the vertical and the lateral axis, so that
// the brain has 25 sensors and 25 motors. summary.json reports when it left rest and how far it
// went (docs/bodies.md, "Long snake").
#include <playful/sim/app/programs.hpp>

// the set-up (world, body, arena, brain, their defaults and the metrics) is in the library,
// sim::bundled_program("long_snake") in src/sim/programs/, which the Python module builds too
int main(int argc, char** argv) { return playful::sim::bundled_main("long_snake", argc, argv); }
