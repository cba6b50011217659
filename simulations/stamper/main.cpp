// stamper: the rocking stamper on a flat floor, driven by the homeokinetic brain from rest (1
// motor, the arm; 3 sensors). The paper names it among the bodies whose behaviour modes emerge;
// summary.json's metrics.modes report how it rocks (roll amplitude, rocks per minute) and stamps
// (a foot lifted off the floor and put down again).
#include <playful/sim/app/programs.hpp>

// the set-up (world, body, arena, brain, their defaults and the metrics) is in the library,
// sim::bundled_program("stamper") in src/sim/programs/, which the Python module builds too
int main(int argc, char** argv) { return playful::sim::bundled_main("stamper", argc, argv); }
