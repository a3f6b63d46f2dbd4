#pragma once
// Small procedural meshes for the core tests.

#include "TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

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

/// Reverses every face's orientation (so a closed surface faces inward).
inline void Flip(TriangleMesh& mesh)
{
  for (Triangle& t : mesh.Triangles)
  {
    std::swap(t[1], t[2]);
  }
}

/// A geodesic sphere: the icosahedron with every face split 4-way `subdivisions` times
/// (20 * 4^s triangles), points pushed onto the sphere, normals outward.
inline TriangleMesh IcoSphere(int subdivisions, double radius = 1.0)
{
  TriangleMesh mesh;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double corners[12][3] = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t },
    { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  for (const auto& c : corners)
  {
    mesh.Points.push_back(Vector3(c[0], c[1], c[2]).normalized());
  }
  mesh.Triangles = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 },
    { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 },
    { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (int s = 0; s < subdivisions; ++s)
  {
    std::map<std::pair<Index, Index>, Index> midpoints;
    auto midpoint = [&](Index a, Index b) {
      const auto key = std::minmax(a, b);
      auto found = midpoints.find(key);
      if (found != midpoints.end())
      {
        return found->second;
      }
      const Index id = static_cast<Index>(mesh.Points.size());
      mesh.Points.push_back((mesh.Points[a] + mesh.Points[b]).normalized());
      midpoints.emplace(key, id);
      return id;
    };
    LargeVector<Triangle> finer;
    for (const Triangle& f : mesh.Triangles)
    {
      const Index ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.push_back({ f[0], ab, ca });
      finer.push_back({ ab, f[1], bc });
      finer.push_back({ ca, bc, f[2] });
      finer.push_back({ ab, bc, ca });
    }
    mesh.Triangles.swap(finer);
  }
  for (Vector3& p : mesh.Points)
  {
    p *= radius;
  }
  return mesh;
}

/// A geodesic sphere of radius 1 seen from inside (normals inward): a closed enclosure.
inline TriangleMesh InwardSphere(int subdivisions)
{
  TriangleMesh mesh = IcoSphere(subdivisions);
  Flip(mesh);
  return mesh;
}

/// A flat disk of the given radius in the plane z = height, `rings` rings of triangles
/// (6 r^2 triangles), normals +z (or -z when `down`).
inline TriangleMesh Disk(double radius, int rings, double height = 0.0, bool down = false)
{
  TriangleMesh mesh;
  mesh.Points.emplace_back(0.0, 0.0, height);
  std::vector<Index> previous{ 0 };
  for (int r = 1; r <= rings; ++r)
  {
    std::vector<Index> ring;
    const int count = 6 * r;
    for (int i = 0; i < count; ++i)
    {
      const double a = 2.0 * M_PI * i / count;
      ring.push_back(static_cast<Index>(mesh.Points.size()));
      mesh.Points.emplace_back(radius * r / rings * std::cos(a), radius * r / rings * std::sin(a), height);
    }
    // Walk both rings around the circle, always advancing the one that lags in angle.
    const int inner = static_cast<int>(previous.size());
    int i = 0, j = 0;
    while (i < count || (inner > 1 && j < inner))
    {
      const double nextOuter = double(i + 1) / count, nextInner = inner > 1 ? double(j + 1) / inner : 2.0;
      if (j >= inner || (i < count && nextOuter <= nextInner))
      {
        mesh.Triangles.push_back({ previous[j % inner], ring[i], ring[(i + 1) % count] });
        ++i;
      }
      else
      {
        mesh.Triangles.push_back({ previous[j % inner], ring[i % count], previous[(j + 1) % inner] });
        ++j;
      }
    }
    previous = ring;
  }
  if (down)
  {
    Flip(mesh);
  }
  return mesh;
}

/// Appends `other` to `mesh` as a separate piece shifted by `offset`.
inline void Append(TriangleMesh& mesh, const TriangleMesh& other, const Vector3& offset);

/// The unit cube seen from inside (n x n squares per side; its faces come first) with a closed
/// box of side 0.3 floating at (0.35, 0.35, 0.3) ((boxCells)^2 squares per side): a closed room
/// with an occluder, for shadows.
inline TriangleMesh RoomWithFloatingBox(int n, int boxCells)
{
  TriangleMesh room = Cube(n);
  Flip(room);
  TriangleMesh box = Cube(boxCells);
  for (Vector3& p : box.Points)
  {
    p = Vector3(0.35, 0.35, 0.3) + 0.3 * p;
  }
  Append(room, box, Vector3::Zero());
  return room;
}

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
