// test_library.cpp: the GL libraries are opened at the first context, not at program start, so
// that a headless run never maps OSMesa (nor Mesa and LLVM behind it).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "playful/render/render.hpp"

namespace {

// whether a mapped file of this process has `part` in its path
bool mapped(const std::string& part) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(part) != std::string::npos) return true;
  return false;
}

TEST(Library, OsmesaIsOpenedAtTheFirstContext) {
  // each test runs in a process of its own: nothing has rendered here yet
  EXPECT_FALSE(mapped("libOSMesa"));
  auto context = playful::render::make_context(playful::render::Backend::osmesa, 32, 32);
  EXPECT_TRUE(mapped("libOSMesa"));
}

}  // namespace
