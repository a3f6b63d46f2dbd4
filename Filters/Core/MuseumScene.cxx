#include "MuseumScene.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fcr
{
namespace
{
using namespace MuseumLayout;

/// A reproducible number in [0, 1) for an integer lattice point (a 64-bit integer hash).
double LatticeValue(std::int64_t i, std::int64_t j, std::uint64_t salt)
{
  std::uint64_t h = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4Full ^ salt;
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  h ^= h >> 33;
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

/// Smoothly interpolated value noise of period 1 at (x, z), in [0, 1).
double ValueNoise(double x, double z, std::uint64_t salt)
{
  const double fx = std::floor(x), fz = std::floor(z);
  const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fz);
  auto smooth = [](double t) { return t * t * (3.0 - 2.0 * t); };
  const double u = smooth(x - fx), v = smooth(z - fz);
  const double a = LatticeValue(i, j, salt), b = LatticeValue(i + 1, j, salt);
  const double c = LatticeValue(i, j + 1, salt), d = LatticeValue(i + 1, j + 1, salt);
  return (a * (1 - u) + b * u) * (1 - v) + (c * (1 - u) + d * u) * v;
}

Material Grey(float r, float g, float b)
{
  Material m;
  m.Reflectance = { r, g, b };
  return m;
}

Material Light(float r, float g, float b)
{
  Material m;
  m.Emission = { r, g, b };
  return m;
}

/// A rectangle as a grid of about `faces` near-square triangles pointing along `towards`.
void AddWall(SceneMesh& scene, const std::array<Vector3, 4>& c, double faces, const Material& m, const char* part,
  const Vector3& towards)
{
  const auto cells = GridCellsForFaces((c[1] - c[0]).norm(), (c[2] - c[1]).norm(), faces);
  scene.AddQuadGridFacing(c, cells[0], cells[1], m, part, towards);
}
}

SceneMesh MakeMuseumRoom(double shellFaces, double lightFaces)
{
  SceneMesh scene;
  const double L = Length, D = Depth, H = Height;
  // The walls reach below the stone floor's deepest joint (1 cm), so no gap opens at their foot
  // where the floor dips.
  const double B = -0.02;
  // Faces per unit area alike on every wall and the ceiling.
  const double shellArea = 2 * (L + D) * H + L * D;
  auto share = [&](double area) { return std::max(2.0, shellFaces * area / shellArea); };
  AddWall(scene, { Vector3(0, B, D), Vector3(L, B, D), Vector3(L, H, D), Vector3(0, H, D) }, share(L * H),
    Grey(0.75f, 0.72f, 0.66f), "back wall", -Vector3::UnitZ());
  AddWall(scene, { Vector3(L, B, 0), Vector3(0, B, 0), Vector3(0, H, 0), Vector3(L, H, 0) }, share(L * H),
    Grey(0.72f, 0.72f, 0.72f), "front wall", Vector3::UnitZ());
  AddWall(scene, { Vector3(0, B, 0), Vector3(0, B, D), Vector3(0, H, D), Vector3(0, H, 0) }, share(D * H),
    Grey(0.62f, 0.20f, 0.14f), "red wall", Vector3::UnitX());
  AddWall(scene, { Vector3(L, B, D), Vector3(L, B, 0), Vector3(L, H, 0), Vector3(L, H, D) }, share(D * H),
    Grey(0.16f, 0.38f, 0.44f), "blue wall", -Vector3::UnitX());
  AddWall(scene, { Vector3(0, H, 0), Vector3(0, H, D), Vector3(L, H, D), Vector3(L, H, 0) }, share(L * D),
    Grey(0.78f, 0.78f, 0.76f), "ceiling", -Vector3::UnitY());

  // The skylight: 3 m x 2 m above the podium, 1 cm below the ceiling so it is what is seen there.
  const double sky = H - 0.01;
  AddWall(scene, { Vector3(4.5, sky, 3.6), Vector3(4.5, sky, 5.6), Vector3(7.5, sky, 5.6), Vector3(7.5, sky, 3.6) },
    std::max(2.0, 0.5 * lightFaces), Light(30.0f, 34.0f, 40.0f), "skylight", -Vector3::UnitY());
  // Two warm 1.4 m x 0.5 m panels hanging at 3.6 m over the sides of the room.
  for (double x : { 2.4, 9.6 })
  {
    const double y = 3.6;
    AddWall(scene, { Vector3(x - 0.7, y, 3.75), Vector3(x - 0.7, y, 4.25), Vector3(x + 0.7, y, 4.25),
                     Vector3(x + 0.7, y, 3.75) },
      std::max(2.0, 0.25 * lightFaces), Light(60.0f, 48.0f, 32.0f), "lamps", -Vector3::UnitY());
  }
  return scene;
}

namespace
{
constexpr double StoneSize = 0.8, JointWidth = 0.03, JointDepth = 0.01;

/// The flagstone under (x, z): its column and row, where in it (du, dv) and how far from its edge.
struct StonePosition
{
  std::int64_t Column, Row;
  double U, V, Edge;
};

StonePosition StoneAt(double x, double z)
{
  // Staggered courses: every other row of stones shifted by half a stone.
  const double row = std::floor(z / StoneSize);
  const double xs = x + 0.5 * StoneSize * (static_cast<std::int64_t>(row) & 1);
  const double column = std::floor(xs / StoneSize);
  const double du = xs - column * StoneSize, dv = z - row * StoneSize;
  const double edge = std::min(std::min(du, StoneSize - du), std::min(dv, StoneSize - dv));
  return { static_cast<std::int64_t>(column), static_cast<std::int64_t>(row), du, dv, edge };
}
}

double StoneFloorHeight(double x, double z)
{
  const StonePosition s = StoneAt(x, z);
  // A joint with rounded shoulders: full depth in its middle, rising over half a joint width.
  const double t = std::clamp((s.Edge - 0.25 * JointWidth) / (0.5 * JointWidth), 0.0, 1.0);
  const double groove = -JointDepth * (1.0 - t * t * (3.0 - 2.0 * t));
  // Each stone a little raised and tilted, and a fine grain over all.
  const double lift = 0.002 * (LatticeValue(s.Column, s.Row, 1) - 0.5);
  const double tilt = 0.004 *
    ((LatticeValue(s.Column, s.Row, 2) - 0.5) * (s.U / StoneSize - 0.5) +
      (LatticeValue(s.Column, s.Row, 3) - 0.5) * (s.V / StoneSize - 0.5));
  const double grain = 0.002 * (ValueNoise(x / 0.07, z / 0.07, 4) - 0.5) + 0.001 * (ValueNoise(x / 0.02, z / 0.02, 5) - 0.5);
  return groove + lift + tilt + grain;
}

void AddStoneFloor(SceneMesh& scene, double faces)
{
  const Index firstPoint = static_cast<Index>(scene.Mesh.Points.size());
  const Index firstFace = scene.FaceCount();
  const Material stone = Grey(0.52f, 0.49f, 0.44f);
  AddWall(scene, { Vector3(0, 0, 0), Vector3(0, 0, Depth), Vector3(Length, 0, Depth), Vector3(Length, 0, 0) },
    faces, stone, "floor", Vector3::UnitY());
  // Every stone its own shade, from 85% to 115% of the mean, decided at the centre of each grid
  // cell (both its triangles alike) so the stones' borders run along cell edges without teeth.
  for (Index f = firstFace; f + 1 < scene.FaceCount(); f += 2)
  {
    const Triangle& t = scene.Mesh.Triangles[f]; // (a, b, c): a and c are opposite corners of the cell
    const Vector3 c = 0.5 * (scene.Mesh.Points[t[0]] + scene.Mesh.Points[t[2]]);
    const StonePosition s = StoneAt(c[0], c[2]);
    const double shade = 0.85 + 0.3 * LatticeValue(s.Column, s.Row, 6);
    for (Index g : { f, f + 1 })
    {
      for (int k = 0; k < 3; ++k)
      {
        scene.Reflectance[g][k] = static_cast<float>(shade * stone.Reflectance[k]);
      }
    }
  }
  for (std::size_t p = static_cast<std::size_t>(firstPoint); p < scene.Mesh.Points.size(); ++p)
  {
    Vector3& point = scene.Mesh.Points[p];
    point[1] = StoneFloorHeight(point[0], point[2]);
  }
}

} // namespace fcr
