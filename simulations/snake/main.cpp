// snake: a snake on a flat floor, driven by the homeokinetic brain from rest. Four snakes by
// --set snake.kind=planar|servo3d|flatfoot|hurling: the planar and 3D servo snakes, the
// flat-footed snake and the hurling snake (balls pushed at the head). The paper reports
// coiling, hurling and jumping modes; summary.json reports how far and how fast it went.
#include <playful/sim/app/programs.hpp>

// the set-up (world, body, arena, brain, their defaults and the metrics) is in the library,
// sim::bundled_program("snake") in src/sim/programs/, which the Python module builds too
int main(int argc, char** argv) { return playful::sim::bundled_main("snake", argc, argv); }
