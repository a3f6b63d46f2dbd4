#include "CubeSphere.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace fcr
{

TriangleMesh MakeCubeSphere(int n)
{
  n = std::max(1, n);
  TriangleMesh mesh;
  // Points are keyed by their integer lattice position on the cube's surface, in [-n, n]^3,
  // so the sides share their edge points exactly.
  std::unordered_map<std::int64_t, Index> ids;
  ids.reserve(static_cast<std::size_t>(6) * n * n + 2);
  const std::int64_t span = 2 * static_cast<std::int64_t>(n) + 1;
  auto point = [&](int x, int y, int z) {
    const std::int64_t key = ((x + n) * span + (y + n)) * span + (z + n);
    const auto found = ids.find(key);
    if (found != ids.end())
    {
      return found->second;
    }
    // Equal-angle map: tan of evenly spaced angles spreads the points evenly over the sphere.
    const double quarter = std::atan(1.0);
    const Vector3 p(std::tan(quarter * x / n), std::tan(quarter * y / n), std::tan(quarter * z / n));
    mesh.Points.push_back(p.normalized());
    const Index id = static_cast<Index>(mesh.Points.size() - 1);
    ids.emplace(key, id);
    return id;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side : { -1, 1 })
    {
      // (u, v, normal axis) right-handed for side +1; swapped for side -1 so normals point out.
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          Index corner[4];
          const int us[4] = { i, i + 1, i + 1, i };
          const int vs[4] = { j, j, j + 1, j + 1 };
          for (int k = 0; k < 4; ++k)
          {
            int lattice[3];
            lattice[axis] = side * n;
            lattice[a] = 2 * us[k] - n;
            lattice[b] = 2 * vs[k] - n;
            corner[k] = point(lattice[0], lattice[1], lattice[2]);
          }
          if (side > 0)
          {
            mesh.Triangles.push_back({ corner[0], corner[1], corner[2] });
            mesh.Triangles.push_back({ corner[0], corner[2], corner[3] });
          }
          else
          {
            mesh.Triangles.push_back({ corner[0], corner[2], corner[1] });
            mesh.Triangles.push_back({ corner[0], corner[3], corner[2] });
          }
        }
      }
    }
  }
  return mesh;
}

int CubeSphereCellsForFaces(double faces)
{
  return std::max(1, static_cast<int>(std::lround(std::sqrt(std::max(faces, 0.0) / 12.0))));
}

void ReverseTriangles(TriangleMesh& mesh)
{
  for (Triangle& t : mesh.Triangles)
  {
    std::swap(t[1], t[2]);
  }
}

} // namespace fcr
