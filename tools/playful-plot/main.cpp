// playful-plot: remakes the plots of a run's output folder from its series, as the run draws
// them (scripts/plot.sh calls it). Exit status: 0 plots written; 1 gnuplot is missing or failed;
// 2 a bad argument or a folder that is not a run's.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <playful/playful.hpp>
#include <playful/sim/output/replot.hpp>

int main(int argc, char** argv) {
  CLI::App app("remakes the plots of a playful run from its series.csv", "playful-plot");
  std::string dir;
  app.add_option("RUN_DIR", dir, "a run's output folder, e.g. out/dog_barriers")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const std::string why = playful::sim::remake_plots(dir);
    if (!why.empty()) {
      std::fprintf(stderr, "error: %s/plot.gp: %s\n", dir.c_str(), why.c_str());
      return 1;
    }
  } catch (const playful::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
