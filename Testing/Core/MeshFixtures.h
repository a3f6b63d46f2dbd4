#pragma once
// Small procedural meshes for the core tests.

#include "TriangleMesh.h"

#include <cmath>

namespace fcr::fixtures
{

/// An n x n grid of squares (2 n^2 triangles) over [0, size]^2 in the plane z = height,
/// normals +z.
inline TriangleMesh Grid(int n, double size = 1.0, double height = 0.0)
{
  TriangleMesh mesh;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      mesh.Points.emplace_back(size * i / n, size * j / n, height);
    }
  }
  auto id = [n](int i, int j) { return Index(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      mesh.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      mesh.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return mesh;
}

/// The closed surface of the unit cube, each side an n x n grid (12 n^2 triangles), shared
/// vertices along the cube's edges, normals outward.
inline TriangleMesh Cube(int n)
{
  TriangleMesh mesh;
  // Point ids by lattice position, so the sides share their edge vertices.
  const int m = n + 1;
  std::vector<Index> lattice(static_cast<std::size_t>(m) * m * m, -1);
  auto point = [&](int i, int j, int k) {
    Index& id = lattice[(static_cast<std::size_t>(k) * m + j) * m + i];
    if (id < 0)
    {
      id = static_cast<Index>(mesh.Points.size());
      mesh.Points.emplace_back(double(i) / n, double(j) / n, double(k) / n);
    }
    return id;
  };
  // For each of the 6 sides: a fixed axis, its value, and two in-plane axes ordered so that
  // u x v points outward.
  struct Side
  {
    int axis, value, u, v;
  };
  const Side sides[] = { { 2, 0, 1, 0 }, { 2, 1, 0, 1 }, { 1, 0, 0, 2 }, { 1, 1, 2, 0 }, { 0, 0, 2, 1 },
    { 0, 1, 1, 2 } };
  for (const Side& s : sides)
  {
    for (int b = 0; b < n; ++b)
    {
      for (int a = 0; a < n; ++a)
      {
        auto at = [&](int da, int db) {
          int c[3];
          c[s.axis] = s.value * n;
          c[s.u] = a + da;
          c[s.v] = b + db;
          return point(c[0], c[1], c[2]);
        };
        mesh.Triangles.push_back({ at(0, 0), at(1, 0), at(1, 1) });
        mesh.Triangles.push_back({ at(0, 0), at(1, 1), at(0, 1) });
      }
    }
  }
  return mesh;
}

/// A closed torus (radii 1 and 0.4) with bumps in two directions, u x v quads split in two,
/// u = 2 v: curvature everywhere, no flat region.
inline TriangleMesh BumpyTorus(int v)
{
  TriangleMesh mesh;
  const int u = 2 * v;
  for (int i = 0; i < u; ++i)
  {
    const double a = 2.0 * M_PI * i / u;
    for (int j = 0; j < v; ++j)
    {
      const double b = 2.0 * M_PI * j / v;
      const double r = 0.4 * (1.0 + 0.08 * std::sin(9.0 * a) * std::cos(6.0 * b) + 0.03 * std::sin(31.0 * a + 17.0 * b));
      mesh.Points.emplace_back((1.0 + r * std::cos(b)) * std::cos(a), (1.0 + r * std::cos(b)) * std::sin(a), r * std::sin(b));
    }
  }
  for (int i = 0; i < u; ++i)
  {
    for (int j = 0; j < v; ++j)
    {
      const Index p00 = i * v + j, p10 = ((i + 1) % u) * v + j, p01 = i * v + (j + 1) % v,
                  p11 = ((i + 1) % u) * v + (j + 1) % v;
      mesh.Triangles.push_back({ p00, p10, p11 });
      mesh.Triangles.push_back({ p00, p11, p01 });
    }
  }
  return mesh;
}

/// Appends `other` to `mesh` as a separate piece shifted by `offset`.
inline void Append(TriangleMesh& mesh, const TriangleMesh& other, const Vector3& offset)
{
  const Index base = static_cast<Index>(mesh.Points.size());
  for (const Vector3& p : other.Points)
  {
    mesh.Points.push_back(p + offset);
  }
  for (const Triangle& t : other.Triangles)
  {
    mesh.Triangles.push_back({ t[0] + base, t[1] + base, t[2] + base });
  }
}

} // namespace fcr::fixtures
