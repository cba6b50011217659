# The four layers over control, physics and render, each a static library in namespace
# playful::sim; each may include only the layers below it:
#   core      the experiment loop, its observers and hooks, the brains and the mechanisms
#   analysis  what a run is measured by: metrics, modes, features, the plots' reduction
#   output    what a run writes: series, checkpoints, replay, frames, plots, summary
#   app       the programs' command line, the run and its loop, the bundled programs' set-ups
add_subdirectory(core)
add_subdirectory(analysis)
add_subdirectory(output)
add_subdirectory(app)
