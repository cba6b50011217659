// render.hpp: the whole render layer in one include.
#pragma once

#include "playful/render/camera.hpp"
#include "playful/render/config.hpp"
#include "playful/render/context.hpp"
#include "playful/render/image.hpp"
#include "playful/render/overlay.hpp"
#include "playful/render/renderer.hpp"
#include "playful/render/video.hpp"
