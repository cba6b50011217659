// playful.hpp: the umbrella header: everything a user's simulation main needs.
#pragma once

#include "playful/params.hpp"
#include "playful/scene.hpp"

#include "playful/control/controller.hpp"
#include "playful/control/homeokinesis.hpp"
#include "playful/control/noise.hpp"

#include "playful/physics/arena.hpp"
#include "playful/physics/robot.hpp"
#include "playful/physics/world.hpp"
#include "playful/physics/bodies/test_robots.hpp"

#include "playful/render/camera.hpp"
#include "playful/render/config.hpp"
#include "playful/render/image.hpp"
#include "playful/render/renderer.hpp"
#include "playful/render/video.hpp"

#include "playful/sim/brains.hpp"
#include "playful/sim/experiment.hpp"
#include "playful/sim/metrics.hpp"
#include "playful/sim/presets.hpp"
#include "playful/sim/program.hpp"
#include "playful/sim/recorder.hpp"
