// lighting.hpp (private): every constant of the renderer's lighting model, in one table. The C++
// side reads it (the clear colour, the fog ramp, the ground's sun term) and the shaders get it as
// #defines generated from it (shaders.cpp), so that no lighting number is written twice.
#pragma once

namespace playful::render::detail {

// a linear RGB colour, each channel 0..1
struct Rgb {
  float r;
  float g;
  float b;
};

// the lighting model: a sun (diffuse and a Blinn-Phong highlight, shadowed), a sky/ground
// hemisphere ambient mixed by the normal's z, distance fog into the sky colour, and the ground's
// checker albedos; the shaders' numbers are floats, as GLSL uses them
struct Lighting {
  Rgb sky;                  // clear colour, and the colour fog fades into (#define SKY)
  Rgb ambient_down;         // ambient on a surface facing straight down (AMBIENT_DOWN)
  Rgb ambient_up;           // ambient on a surface facing straight up (AMBIENT_UP)
  float sun_strength;       // diffuse sun light on a surface facing the sun (SUN_STRENGTH)
  Rgb sun_tint;             // the sun's colour (SUN_TINT)
  float specular;           // strength of the white highlight (SPECULAR)
  int shininess_squarings;  // the highlight's exponent is 2^this, by repeated squaring, since pow
                            // is slow on llvmpipe (SHININESS_SQUARINGS)
  double fog_start;         // where fog begins, a fraction of render.fog_distance (C++ only)
  Rgb tile_light;           // albedo of the ground's light checker tiles (TILE_LIGHT)
  Rgb tile_dark;            // albedo of the ground's dark checker tiles (TILE_DARK)
};

// the one table
inline constexpr Lighting kLighting = {
    .sky = {0.70f, 0.79f, 0.88f},
    .ambient_down = {0.20f, 0.19f, 0.17f},
    .ambient_up = {0.36f, 0.40f, 0.46f},
    .sun_strength = 0.72f,
    .sun_tint = {1.0f, 0.97f, 0.92f},
    .specular = 0.25f,
    .shininess_squarings = 5,
    .fog_start = 0.3,
    .tile_light = {0.66f, 0.67f, 0.63f},
    .tile_dark = {0.44f, 0.47f, 0.45f},
};

}  // namespace playful::render::detail
