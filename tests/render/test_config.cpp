// test_config.cpp: validation and parameter binding of the render and camera configs.
#include <gtest/gtest.h>

#include "playful/render/config.hpp"
#include "playful/render/video.hpp"

namespace {

using namespace playful;
using namespace playful::render;

// the message of the InputError thrown by f, or "" if none
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RenderConfig, DefaultsAreValid) {
  EXPECT_NO_THROW(RenderConfig{}.validate());
  EXPECT_NO_THROW(CameraConfig{}.validate());
  EXPECT_NO_THROW(VideoConfig{}.validate());
  RenderConfig r;
  EXPECT_EQ(r.width, 640);
  EXPECT_EQ(r.height, 480);
  EXPECT_EQ(r.backend, Backend::osmesa);
}

TEST(RenderConfig, ValidateNamesTheBadMemberAndValue) {
  RenderConfig r;
  r.antialias = 7;
  std::string m = input_error([&] { r.validate(); });
  EXPECT_NE(m.find("render.antialias"), std::string::npos) << m;
  EXPECT_NE(m.find("7"), std::string::npos) << m;
  CameraConfig c;
  c.smoothing_s = -1;
  m = input_error([&] { c.validate(); });
  EXPECT_NE(m.find("camera.smoothing_s"), std::string::npos) << m;
  c = CameraConfig{};
  c.eye[1] = 1e9;
  m = input_error([&] { c.validate(); });
  EXPECT_NE(m.find("camera.eye.y"), std::string::npos) << m;
  VideoConfig v;
  v.preset = "warp";
  m = input_error([&] { v.validate(); });
  EXPECT_NE(m.find("warp"), std::string::npos) << m;
}

TEST(RenderConfig, BindSetsMembersByName) {
  RenderConfig r;
  CameraConfig c;
  VideoConfig v;
  ParamTable t;
  r.bind(t);
  c.bind(t);
  v.bind(t);
  t.set("render.width", "1280");
  t.set("render.shadows", "false");
  t.set("render.backend", "egl");
  t.set("camera.mode", "top");
  t.set("camera.target.y", "2.5");
  t.set("video.crf", "30");
  t.set("video.preset", "medium");
  EXPECT_EQ(r.width, 1280);
  EXPECT_FALSE(r.shadows);
  EXPECT_EQ(r.backend, Backend::egl);
  EXPECT_EQ(c.mode, CameraMode::top);
  EXPECT_EQ(c.target[1], 2.5);
  EXPECT_EQ(v.crf, 30);
  EXPECT_EQ(v.preset, "medium");
  EXPECT_THROW(t.set("render.backend", "vulkan"), InputError);
  EXPECT_THROW(t.set("render.width", "5"), InputError);
  EXPECT_THROW(t.set("camera.mode", "orbit"), InputError);
  // every parameter has a unit and a description
  for (const auto& p : t.params()) {
    EXPECT_FALSE(p.unit.empty()) << p.name;
    EXPECT_FALSE(p.description.empty()) << p.name;
  }
  EXPECT_TRUE(t.has("render.msaa_samples"));
  EXPECT_TRUE(t.has("camera.fov_deg"));
  EXPECT_TRUE(t.has("camera.eye.z"));
}

TEST(RenderConfig, CustomPrefix) {
  CameraConfig c;
  ParamTable t;
  c.bind(t, "view");
  t.set("view.distance", "7");
  EXPECT_EQ(c.distance, 7);
}

}  // namespace
