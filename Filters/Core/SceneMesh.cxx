#include "SceneMesh.h"

#include <algorithm>
#include <cmath>

namespace fcr
{

std::int32_t SceneMesh::Part(const std::string& name)
{
  const auto found = std::find(this->PartNames.begin(), this->PartNames.end(), name);
  if (found != this->PartNames.end())
  {
    return static_cast<std::int32_t>(found - this->PartNames.begin());
  }
  this->PartNames.push_back(name);
  return static_cast<std::int32_t>(this->PartNames.size() - 1);
}

void SceneMesh::Append(const TriangleMesh& mesh, const Material& material, const std::string& part)
{
  const Index base = static_cast<Index>(this->Mesh.Points.size());
  this->Mesh.Points.insert(this->Mesh.Points.end(), mesh.Points.begin(), mesh.Points.end());
  this->Mesh.Triangles.reserve(this->Mesh.Triangles.size() + mesh.Triangles.size());
  for (const Triangle& t : mesh.Triangles)
  {
    this->Mesh.Triangles.push_back({ t[0] + base, t[1] + base, t[2] + base });
  }
  const std::size_t faces = this->Mesh.Triangles.size();
  this->Reflectance.resize(faces, material.Reflectance);
  this->Emission.resize(faces, material.Emission);
  this->PartIds.resize(faces, this->Part(part));
}

void SceneMesh::AddQuadGrid(
  const std::array<Vector3, 4>& c, int nu, int nv, const Material& material, const std::string& part)
{
  TriangleMesh grid;
  for (int j = 0; j <= nv; ++j)
  {
    const double v = static_cast<double>(j) / nv;
    for (int i = 0; i <= nu; ++i)
    {
      const double u = static_cast<double>(i) / nu;
      Vector3 p;
      for (int k = 0; k < 3; ++k)
      {
        // Written as the conversion script writes it, so both round alike.
        p[k] = (1 - u) * (1 - v) * c[0][k] + u * (1 - v) * c[1][k] + u * v * c[2][k] + (1 - u) * v * c[3][k];
      }
      grid.Points.push_back(p);
    }
  }
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const Index a = j * (nu + 1) + i;
      const Index b = a + 1, cc = a + nu + 2, d = a + nu + 1;
      grid.Triangles.push_back({ a, b, cc });
      grid.Triangles.push_back({ a, cc, d });
    }
  }
  this->Append(grid, material, part);
}

void SceneMesh::AddQuadGridFacing(std::array<Vector3, 4> c, int nu, int nv, const Material& material,
  const std::string& part, const Vector3& towards)
{
  if ((c[2] - c[0]).cross(c[3] - c[1]).dot(towards) < 0.0)
  {
    std::reverse(c.begin(), c.end()); // c0 -> c1 now runs along the old c3 -> c2: nu, nv stay
  }
  this->AddQuadGrid(c, nu, nv, material, part);
}

std::array<int, 2> GridCellsForFaces(double width, double height, double faces)
{
  const double cells = std::max(1.0, faces / 2.0);
  const double side = std::sqrt(width * height / cells);
  const int nu = std::max(1, static_cast<int>(std::lround(width / side)));
  const int nv = std::max(1, static_cast<int>(std::lround(cells / nu)));
  return { nu, nv };
}

} // namespace fcr
