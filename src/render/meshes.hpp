// meshes.hpp (private): the renderer's unit meshes, built once on the CPU into one vertex and one
// index buffer: a box, a quad, and spheres, capsules and cylinders at a few levels of detail.
#pragma once

#include <GL/gl.h>

#include <iterator>
#include <vector>

namespace playful::render::detail {

// levels of detail of the round unit meshes: llvmpipe pays per triangle, so a shape takes the
// first level whose limit exceeds its projected radius (pixels); slices around z, stacks pole to
// pole (even); each keeps the silhouette within about half a pixel of the true outline
struct Detail {
  int slices;
  int stacks;
  double below_pixels;
};
inline constexpr Detail kDetails[] = {{8, 4, 6}, {12, 6, 16}, {18, 10, 40}, {28, 14, 1e30}};
inline constexpr int kLevels = static_cast<int>(std::size(kDetails));

// a contiguous run of indices in the index buffer
struct Range {
  GLsizei first = 0;
  GLsizei count = 0;
};

// the round meshes at one level of detail
struct RoundMeshes {
  Range sphere, capsule, cylinder;
};

// all unit meshes: vertices and triangle indices. A vertex is a position (x, y, z), a stretch w and
// a normal; the shader places it at rotation * (scale * xyz + (0, 0, w * stretch)) + position, so
// a capsule is a sphere whose halves move apart by its length and a cylinder a stretched disc pair.
class Meshes {
 public:
  // floats per vertex: x, y, z, w, then the normal
  static constexpr int kFloats = 7;

  // builds every mesh
  Meshes();

  std::vector<float> vertices;    // kFloats per vertex
  std::vector<GLushort> indices;  // three per triangle, counter-clockwise seen from outside
  Range box;                      // unit cube [-0.5, 0.5]^3
  Range quad;                     // unit square in the xy plane, facing +z
  RoundMeshes levels[kLevels];    // unit-radius round meshes, coarsest first

 private:
  GLushort vertex(double x, double y, double z, double w, double nx, double ny, double nz);
  GLushort next() const;
  void triangle(int a, int b, int c);
  GLsizei mark() const;
  Range since(GLsizei first) const;
  int sphere_rows(int slices, int stacks, int row0, int row1, double w);
  void band(int slices, int top, int bottom);
  RoundMeshes round(int slices, int stacks);
};

}  // namespace playful::render::detail
