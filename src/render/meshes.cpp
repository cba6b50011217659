// meshes.cpp: builds the unit meshes of meshes.hpp.
#include "meshes.hpp"

#include <cmath>
#include <numbers>

namespace playful::render::detail {

Meshes::Meshes() {
  // unit cube [-0.5, 0.5]^3, one normal per face, counter-clockwise seen from outside
  GLsizei first = mark();
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      double n[3] = {0, 0, 0};
      n[axis] = sign;
      int u = (axis + 1) % 3;
      int w = (axis + 2) % 3;
      const double corners[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
      GLushort id[4];
      for (int k = 0; k < 4; ++k) {
        double p[3];
        p[axis] = 0.5 * sign;
        // one tangent flips on the negative side to keep the winding outward
        p[u] = corners[k][0] * sign;
        p[w] = corners[k][1];
        id[k] = vertex(p[0], p[1], p[2], 0, n[0], n[1], n[2]);
      }
      triangle(id[0], id[1], id[2]);
      triangle(id[0], id[2], id[3]);
    }
  box = since(first);
  // unit square in the xy plane, facing +z
  first = mark();
  GLushort q[4] = {vertex(-0.5, -0.5, 0, 0, 0, 0, 1), vertex(0.5, -0.5, 0, 0, 0, 0, 1),
                   vertex(0.5, 0.5, 0, 0, 0, 0, 1), vertex(-0.5, 0.5, 0, 0, 0, 0, 1)};
  triangle(q[0], q[1], q[2]);
  triangle(q[0], q[2], q[3]);
  quad = since(first);
  for (int i = 0; i < kLevels; ++i) levels[i] = round(kDetails[i].slices, kDetails[i].stacks);
}

// appends a vertex and returns its index
GLushort Meshes::vertex(double x, double y, double z, double w, double nx, double ny, double nz) {
  for (double v : {x, y, z, w, nx, ny, nz}) vertices.push_back(static_cast<float>(v));
  return static_cast<GLushort>(vertices.size() / kFloats - 1);
}

// the index the next vertex will have
GLushort Meshes::next() const { return static_cast<GLushort>(vertices.size() / kFloats); }

void Meshes::triangle(int a, int b, int c) {
  indices.insert(indices.end(),
                 {static_cast<GLushort>(a), static_cast<GLushort>(b), static_cast<GLushort>(c)});
}

// the index count so far, and the range of indices added since such a mark
GLsizei Meshes::mark() const { return static_cast<GLsizei>(indices.size()); }
Range Meshes::since(GLsizei first) const { return {first, mark() - first}; }

// a latitude-longitude sphere; rows [row0, row1] of `stacks`, stretched by w; triangles touching
// a pole are single; returns the first vertex
int Meshes::sphere_rows(int slices, int stacks, int row0, int row1, double w) {
  const double pi = std::numbers::pi;
  int base = next();
  for (int i = row0; i <= row1; ++i)
    for (int j = 0; j <= slices; ++j) {
      double phi = pi * i / stacks;
      double theta = 2 * pi * j / slices;
      double x = std::sin(phi) * std::cos(theta), y = std::sin(phi) * std::sin(theta),
             z = std::cos(phi);
      vertex(x, y, z, w, x, y, z);
    }
  auto at = [&](int i, int j) { return base + (i - row0) * (slices + 1) + j; };
  for (int i = row0; i < row1; ++i)
    for (int j = 0; j < slices; ++j) {
      if (i != 0) triangle(at(i, j), at(i + 1, j), at(i, j + 1));
      if (i != stacks - 1) triangle(at(i, j + 1), at(i + 1, j), at(i + 1, j + 1));
    }
  return base;
}

// a band of quads between two rings of slices + 1 vertices starting at `top` and `bottom`
void Meshes::band(int slices, int top, int bottom) {
  for (int j = 0; j < slices; ++j) {
    triangle(bottom + j, bottom + j + 1, top + j + 1);
    triangle(bottom + j, top + j + 1, top + j);
  }
}

// the sphere, capsule and cylinder at one level of detail
RoundMeshes Meshes::round(int slices, int stacks) {
  const double pi = std::numbers::pi;
  RoundMeshes m;
  GLsizei first = mark();
  sphere_rows(slices, stacks, 0, stacks, 0);
  m.sphere = since(first);
  // capsule: the upper half moved up, the lower half down, a tube between their equators
  first = mark();
  int upper = sphere_rows(slices, stacks, 0, stacks / 2, 0.5);
  int lower = sphere_rows(slices, stacks, stacks / 2, stacks, -0.5);
  band(slices, upper + (stacks / 2) * (slices + 1), lower);
  m.capsule = since(first);
  // cylinder: a tube with smooth normals and two flat end discs
  first = mark();
  int rings[2];
  for (int k = 0; k < 2; ++k) {
    rings[k] = next();
    for (int j = 0; j <= slices; ++j) {
      double theta = 2 * pi * j / slices;
      vertex(std::cos(theta), std::sin(theta), 0, k == 0 ? 0.5 : -0.5, std::cos(theta),
             std::sin(theta), 0);
    }
  }
  band(slices, rings[0], rings[1]);
  for (int side = 1; side >= -1; side -= 2) {
    int centre = vertex(0, 0, 0, 0.5 * side, 0, 0, side);
    for (int j = 0; j <= slices; ++j) {
      double theta = 2 * pi * j / slices;
      vertex(std::cos(theta), std::sin(theta), 0, 0.5 * side, 0, 0, side);
    }
    for (int j = 0; j < slices; ++j) {
      if (side > 0)
        triangle(centre, centre + 1 + j, centre + 2 + j);
      else
        triangle(centre, centre + 2 + j, centre + 1 + j);
    }
  }
  m.cylinder = since(first);
  return m;
}

}  // namespace playful::render::detail
