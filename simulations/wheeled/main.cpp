// wheeled: the two-wheeled robot in a walled square, driven by the homeokinetic brain from
// rest (2 motors = wheel rate targets, 2 sensors = measured wheel rates). It starts to drive
// back and forth and explores the walls; summary.json reports its distance and mean speed.
#include <playful/sim/app/programs.hpp>

// the set-up (world, body, arena, brain, their defaults and the metrics) is in the library,
// sim::bundled_program("wheeled") in src/sim/programs/, which the Python module builds too
int main(int argc, char** argv) { return playful::sim::bundled_main("wheeled", argc, argv); }
