// sphere: the spherical robot in a walled square, rolled by three internal masses on sliders,
// driven by the homeokinetic brain from rest (3 motors, 6 sensors). The paper reports stable
// rolling modes emerging; summary.json reports the distance rolled and the mean speed.
#include <playful/sim/app/programs.hpp>

// the set-up (world, body, arena, brain, their defaults and the metrics) is in the library,
// sim::bundled_program("sphere") in src/sim/programs/, which the Python module builds too
int main(int argc, char** argv) { return playful::sim::bundled_main("sphere", argc, argv); }
