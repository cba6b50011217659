// fuzz target: the command line's parsers. Each line of the input is given to the parameter
// table (bound to the real configs of the programs), to Duration::parse and to parse_size. Bad
// input may only ever throw InputError; after any accepted assignment every value is within
// its declared range.
#include <cstddef>
#include <cstdint>
#include <string>

#include "playful/params.hpp"
#include "playful/physics/arena.hpp"
#include "playful/physics/world.hpp"
#include "playful/render/config.hpp"
#include "playful/robots/crawler/crawler.hpp"
#include "playful/sim/app/program.hpp"
#include "playful/sim/core/brains.hpp"
#include "playful/sim/core/experiment.hpp"
#include "playful/sim/core/mechanisms.hpp"

using namespace playful;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // the configs of a program, bound as the crawler binds them
  physics::WorldConfig world;
  physics::CrawlerConfig body;
  physics::FloorConfig floor;
  sim::BrainConfig brain;
  sim::ExperimentConfig experiment;
  sim::MechanismsConfig mechanisms;
  render::RenderConfig render;
  render::CameraConfig camera;
  render::VideoConfig video;
  ParamTable table;
  world.bind(table);
  body.bind(table, "crawler");
  floor.bind(table, "arena");
  brain.bind(table);
  experiment.bind(table);
  mechanisms.bind(table);
  render.bind(table, "render");
  camera.bind(table, "camera");
  video.bind(table, "video");

  // every line through every parser
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    try {
      table.set_assignment(line);
    } catch (const InputError&) {
    }
    try {
      const double s = sim::Duration::parse(line).seconds(0.01);
      if (!(s >= 0 && s <= 1e8)) __builtin_trap();
    } catch (const InputError&) {
    }
    try {
      // the syntax only; the range is render.width's and render.height's, as --size does it
      const auto [w, h] = sim::parse_size(line);
      if (w < 1 || h < 1 || w > 1000000 || h > 1000000) __builtin_trap();
      table.set("render.width", std::to_string(w));
      table.set("render.height", std::to_string(h));
    } catch (const InputError&) {
    }
  }

  // whatever the table accepted is within its declared range (a throw here is a crash); the
  // checks across members may still reject a combination, but only with InputError
  for (const auto& p : table.params()) p.check();
  try {
    table.validate();
    world.validate();
    body.validate();
    brain.validate();
    experiment.validate();
    mechanisms.validate();
    render.validate();
    camera.validate();
    video.validate();
  } catch (const InputError&) {
  }
  return 0;
}
