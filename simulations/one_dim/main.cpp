// one_dim: the paper's first claim in its simplest form. The one-dimensional loop
// x_{t+1} = y_t + noise with y = tanh(c x + h) starts subcritical (c0 = 0.1): the loop rests at
// noise level. Learning by the time loop error raises c past 1, where rest loses stability, and
// the amplitude of x grows by itself.
#include <playful/sim/app/programs.hpp>

// the set-up (world, body, arena, brain, their defaults and the metrics) is in the library,
// sim::bundled_program("one_dim") in src/sim/programs/, which the Python module builds too
int main(int argc, char** argv) { return playful::sim::bundled_main("one_dim", argc, argv); }
