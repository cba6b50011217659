// shaders.hpp (private): the renderer's GLSL 1.20 programs (lit shapes, the checkered ground, depth
// only for the shadow map, the flat brain panel) and how they are built.
#pragma once

#include <string>

#include "gl_api.hpp"

namespace playful::render::detail {

// attribute locations shared by all programs: a_pos (x, y, z, stretch w) and a_normal
inline constexpr GLuint kPosition = 0;
inline constexpr GLuint kNormal = 1;

// the sources of one program, without their #version line (the prelude supplies it)
struct ProgramSource {
  const char* vertex;
  const char* fragment;
};

// lit shapes: sun diffuse and specular (shadowed), hemisphere ambient, distance fog
extern const ProgramSource kShapeProgram;
// the ground: box-filtered checker tiles under a constant sun and ambient, shadowed, fogged
extern const ProgramSource kGroundProgram;
// depth only, for the shadow map
extern const ProgramSource kDepthProgram;
// the brain panel: flat-coloured 2-D triangles and lines in pixel coordinates
extern const ProgramSource kPanelProgram;

// the text before every shader: #version 120, then the lighting table (lighting.hpp) as #defines
std::string shader_prelude();

// compiles and links `source` (each stage after shader_prelude()) with the attribute locations
// above; throws std::runtime_error with the GL's log when a stage does not compile or link
GLuint build_program(const GlApi& gl, const ProgramSource& source);

}  // namespace playful::render::detail
