#include "CornellBoxScene.h"

#include "CornellBoxData.h" // generated from Data/cornell_box.json

#include <algorithm>
#include <cmath>
#include <string>

namespace fcr
{
namespace
{
constexpr double LightDropMillimetres = 0.5;

bool IsBlock(const std::string& name)
{
  return name.rfind("short", 0) == 0 || name.rfind("tall", 0) == 0;
}

Vector3 Corner(const CornellBoxData::PublishedQuad& quad, int i)
{
  return Vector3(quad.Corners[i][0], quad.Corners[i][1], quad.Corners[i][2]);
}

/// The mean of the corners of the quads `accept` chooses.
template <typename Accept>
Vector3 MeanCorner(Accept accept)
{
  Vector3 sum = Vector3::Zero();
  int count = 0;
  for (const auto& quad : CornellBoxData::Quads)
  {
    if (accept(std::string(quad.Name)))
    {
      for (int i = 0; i < 4; ++i)
      {
        sum += Corner(quad, i);
        ++count;
      }
    }
  }
  return sum / count;
}

/// Python's round(): halves go to the even neighbour (the conversion script's rounding).
int RoundHalfEven(double x)
{
  return static_cast<int>(std::nearbyint(x));
}
}

SceneMesh MakeCornellBox(double edge)
{
  const Vector3 roomCentre = MeanCorner([](const std::string& name) { return !IsBlock(name); });
  const Vector3 shortCentre = MeanCorner([](const std::string& name) { return name.rfind("short", 0) == 0; });
  const Vector3 tallCentre = MeanCorner([](const std::string& name) { return name.rfind("tall", 0) == 0; });

  SceneMesh scene;
  for (const auto& quad : CornellBoxData::Quads)
  {
    const std::string name = quad.Name;
    std::array<Vector3, 4> c{ Corner(quad, 0), Corner(quad, 1), Corner(quad, 2), Corner(quad, 3) };
    if (name == "light")
    {
      for (Vector3& p : c)
      {
        p[1] -= LightDropMillimetres;
      }
    }
    const Vector3 centre = (c[0] + c[1] + c[2] + c[3]) / 4.0;
    const Vector3 normal = (c[2] - c[0]).cross(c[3] - c[1]);
    Vector3 outward;
    if (name == "light")
    {
      outward = Vector3(0.0, -1.0, 0.0);
    }
    else if (IsBlock(name))
    {
      outward = centre - (name.rfind("short", 0) == 0 ? shortCentre : tallCentre);
    }
    else
    {
      outward = roomCentre - centre;
    }
    if (normal.dot(outward) < 0.0)
    {
      std::reverse(c.begin(), c.end());
    }
    const auto& published = CornellBoxData::Materials[quad.Material];
    Material material;
    for (int k = 0; k < 3; ++k)
    {
      material.Reflectance[k] = static_cast<float>(published.Reflectance[k]);
      material.Emission[k] = static_cast<float>(published.Emission[k]);
    }
    const int nu = std::max(1, RoundHalfEven((c[0] - c[1]).norm() / edge));
    const int nv = std::max(1, RoundHalfEven((c[1] - c[2]).norm() / edge));
    scene.AddQuadGrid(c, nu, nv, material, name);
  }
  return scene;
}

} // namespace fcr
