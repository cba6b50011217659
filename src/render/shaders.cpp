// shaders.cpp: the GLSL sources and the program builder. The sources are C++ raw strings rather
// than .glsl files embedded by CMake: they are short, they need no build step nor generated file
// to be read or changed, and the only thing they share with C++ (the lighting table) reaches them
// as #defines written here from lighting.hpp, next to the code that uses them.
#include "shaders.hpp"

#include <charconv>
#include <stdexcept>

#include "lighting.hpp"

namespace playful::render::detail {

namespace {

const char* const kShapeVertex = R"(
attribute vec4 a_pos;
attribute vec3 a_normal;
uniform mat4 u_view_proj;
uniform mat4 u_light_matrix;
uniform mat3 u_rot;
uniform vec3 u_pos;
uniform vec3 u_scale;
uniform float u_stretch;
varying vec3 v_world;
varying vec3 v_normal;
varying vec4 v_shadow;
void main() {
  vec3 world = u_rot * (a_pos.xyz * u_scale + vec3(0.0, 0.0, a_pos.w * u_stretch)) + u_pos;
  v_world = world;
  v_normal = u_rot * (a_normal / u_scale);
  v_shadow = u_light_matrix * vec4(world, 1.0);
  gl_Position = u_view_proj * vec4(world, 1.0);
}
)";

const char* const kShapeFragment = R"(
uniform vec4 u_colour;
uniform int u_shadows;
uniform vec3 u_light_dir;
uniform vec3 u_eye;
uniform vec2 u_fog;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_bias;
varying vec3 v_world;
varying vec3 v_normal;
varying vec4 v_shadow;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 to_eye = u_eye - v_world;
  // sun (diffuse + specular, shadowed) and a sky/ground hemisphere ambient
  float diffuse = max(dot(n, u_light_dir), 0.0);
  float lit = 1.0;
  // faces at a grazing angle to the sun compare with more bias (no acne)
  if (u_shadows == 1 && diffuse > 0.0)
    lit = shadow2D(u_shadow_map, v_shadow.xyz - vec3(0.0, 0.0, u_shadow_bias * (5.0 - 4.0 * diffuse))).r;
  vec3 ambient = mix(AMBIENT_DOWN, AMBIENT_UP, 0.5 + 0.5 * n.z);
  // Blinn-Phong highlight, exponent 2^SHININESS_SQUARINGS by repeated squaring
  vec3 h = normalize(u_light_dir + normalize(to_eye));
  float spec = max(dot(n, h), 0.0);
  for (int k = 0; k < SHININESS_SQUARINGS; ++k) spec *= spec;
  spec *= SPECULAR * lit;
  vec3 c = u_colour.rgb * (ambient + (SUN_STRENGTH * diffuse * lit) * SUN_TINT) + vec3(spec);
  // distance fog into the sky colour, ramped on the squared distance
  float fog = clamp((dot(to_eye, to_eye) - u_fog.x) * u_fog.y, 0.0, 1.0);
  gl_FragColor = vec4(mix(c, SKY, fog), u_colour.a);
}
)";

const char* const kGroundFragment = R"(
uniform int u_shadows;
uniform vec3 u_eye;
uniform vec2 u_fog;
uniform float u_inv_tile;
uniform vec3 u_sun;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_bias;
varying vec3 v_world;
varying vec4 v_shadow;
void main() {
  // box-filtered checker tiles (no shimmering in the distance): 0 or 1 per tile, grey far away
  vec2 p = v_world.xy * u_inv_tile;
  vec2 w = abs(dFdx(p)) + abs(dFdy(p)) + 0.001;
  vec2 i = 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5) - abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
  vec3 base = mix(TILE_LIGHT, TILE_DARK, 0.5 - 0.5 * i.x * i.y);
  // the ground faces up: its ambient is AMBIENT_UP, its sun term u_sun set once by the renderer
  float lit = 1.0;
  if (u_shadows == 1) lit = shadow2D(u_shadow_map, v_shadow.xyz - vec3(0.0, 0.0, u_shadow_bias)).r;
  vec3 c = base * (AMBIENT_UP + lit * u_sun);
  vec3 to_eye = u_eye - v_world;
  float fog = clamp((dot(to_eye, to_eye) - u_fog.x) * u_fog.y, 0.0, 1.0);
  gl_FragColor = vec4(mix(c, SKY, fog), 1.0);
}
)";

const char* const kDepthVertex = R"(
attribute vec4 a_pos;
uniform mat4 u_view_proj;
uniform mat3 u_rot;
uniform vec3 u_pos;
uniform vec3 u_scale;
uniform float u_stretch;
void main() {
  vec3 local = a_pos.xyz * u_scale + vec3(0.0, 0.0, a_pos.w * u_stretch);
  gl_Position = u_view_proj * vec4(u_rot * local + u_pos, 1.0);
}
)";

const char* const kDepthFragment = R"(
void main() { gl_FragColor = vec4(1.0); }
)";

// the brain panel: pixel coordinates (y down) scaled into the panel's viewport, a colour per
// vertex carried in the normal's slot
const char* const kPanelVertex = R"(
attribute vec4 a_pos;
attribute vec3 a_normal;
uniform vec3 u_scale;
varying vec3 v_colour;
void main() {
  v_colour = a_normal;
  gl_Position = vec4(a_pos.x * u_scale.x - 1.0, 1.0 - a_pos.y * u_scale.y, 0.0, 1.0);
}
)";

const char* const kPanelFragment = R"(
varying vec3 v_colour;
void main() { gl_FragColor = vec4(v_colour, 1.0); }
)";

// a GLSL float literal that reads back as exactly `v` (shortest round trip, always with a point
// or an exponent, so that GLSL does not take it for an int)
std::string glsl_float(float v) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  std::string s(buf, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

void define(std::string& out, const char* name, const std::string& value) {
  out += std::string("#define ") + name + " " + value + "\n";
}
void define(std::string& out, const char* name, float v) { define(out, name, glsl_float(v)); }
void define(std::string& out, const char* name, const Rgb& c) {
  define(out, name,
         "vec3(" + glsl_float(c.r) + ", " + glsl_float(c.g) + ", " + glsl_float(c.b) + ")");
}

// throws "render: `what`: " and the log of a shader or program (deleted first) unless its
// `status` query is true; shaders and programs have their own, alike, query functions
void check(GLuint object, GLenum status, PFNGLGETSHADERIVPROC get, PFNGLGETSHADERINFOLOGPROC log,
           PFNGLDELETESHADERPROC destroy, const char* what) {
  GLint ok = 0;
  get(object, status, &ok);
  if (ok) return;
  char text[2048] = {};
  log(object, sizeof text, nullptr, text);
  destroy(object);
  throw std::runtime_error(std::string("render: ") + what + ": " + text);
}

GLuint compile(const GlApi& gl, GLenum type, const std::string& prelude, const char* body) {
  GLuint s = gl.CreateShader(type);
  const char* parts[2] = {prelude.c_str(), body};
  gl.ShaderSource(s, 2, parts, nullptr);
  gl.CompileShader(s);
  check(s, GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog, gl.DeleteShader,
        "shader does not compile");
  return s;
}

}  // namespace

const ProgramSource kShapeProgram = {kShapeVertex, kShapeFragment};
const ProgramSource kGroundProgram = {kShapeVertex, kGroundFragment};
const ProgramSource kDepthProgram = {kDepthVertex, kDepthFragment};
const ProgramSource kPanelProgram = {kPanelVertex, kPanelFragment};

std::string shader_prelude() {
  const Lighting& l = kLighting;
  std::string s = "#version 120\n";
  define(s, "SKY", l.sky);
  define(s, "AMBIENT_DOWN", l.ambient_down);
  define(s, "AMBIENT_UP", l.ambient_up);
  define(s, "SUN_STRENGTH", l.sun_strength);
  define(s, "SUN_TINT", l.sun_tint);
  define(s, "SPECULAR", l.specular);
  define(s, "SHININESS_SQUARINGS", std::to_string(l.shininess_squarings));
  define(s, "TILE_LIGHT", l.tile_light);
  define(s, "TILE_DARK", l.tile_dark);
  return s;
}

GLuint build_program(const GlApi& gl, const ProgramSource& source) {
  const std::string prelude = shader_prelude();
  GLuint vs = compile(gl, GL_VERTEX_SHADER, prelude, source.vertex);
  GLuint fs = 0;
  try {
    fs = compile(gl, GL_FRAGMENT_SHADER, prelude, source.fragment);
  } catch (...) {
    gl.DeleteShader(vs);
    throw;
  }
  GLuint p = gl.CreateProgram();
  gl.AttachShader(p, vs);
  gl.AttachShader(p, fs);
  gl.BindAttribLocation(p, kPosition, "a_pos");
  gl.BindAttribLocation(p, kNormal, "a_normal");
  gl.LinkProgram(p);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  check(p, GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog, gl.DeleteProgram,
        "shaders do not link");
  return p;
}

}  // namespace playful::render::detail
