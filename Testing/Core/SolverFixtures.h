#pragma once
// Builds the hierarchy, materials and ray caster of a test mesh and runs the solver on it.

#include "EmbreeRayCaster.h"
#include "MeshFixtures.h"
#include "FaceClusterBuilder.h"
#include "RadiositySolver.h"
#include "SingleFaceForest.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>
#include <stdexcept>

namespace fcr::fixtures
{

/// A mesh with uniform materials and its ray caster; set Materials afterwards to vary them.
struct LitMesh
{
  TriangleMesh Mesh;
  SurfaceMaterials Materials;
  std::unique_ptr<EmbreeRayCaster> Rays;

  explicit LitMesh(TriangleMesh mesh, const Vector3& reflectance = Vector3::Constant(0.5),
    const Vector3& emission = Vector3::Zero())
    : Mesh(std::move(mesh))
  {
    this->Materials.Reflectance.assign(this->Mesh.FaceCount(), reflectance);
    this->Materials.Emission.assign(this->Mesh.FaceCount(), emission);
    this->Rays = std::make_unique<EmbreeRayCaster>(this->Mesh);
  }

  Vector3 FaceCentroid(Index f) const
  {
    const Triangle& t = this->Mesh.Triangles[f];
    return (this->Mesh.Points[t[0]] + this->Mesh.Points[t[1]] + this->Mesh.Points[t[2]]) / 3.0;
  }
};

/// A lit mesh with its face cluster hierarchy (the filter's default weights), for the solver.
struct SolvedScene : LitMesh
{
  FaceClusterTree Tree;
  std::unique_ptr<RadiositySolver> Solver;

  explicit SolvedScene(TriangleMesh mesh, const Vector3& reflectance = Vector3::Constant(0.5),
    const Vector3& emission = Vector3::Zero())
    : LitMesh(std::move(mesh), reflectance, emission)
  {
    const FaceClusterCost cost{ FaceClusterWeights() };
    FaceClusterBuilder builder(cost);
    FaceClusterBuildReport report;
    if (!builder.Build(this->Mesh, this->Tree, report))
    {
      throw std::runtime_error("hierarchy build failed");
    }
  }

  const RadiositySolver& Solve(const RadiositySettings& settings = RadiositySettings())
  {
    this->Solver = std::make_unique<RadiositySolver>(this->Mesh, this->Tree, this->Materials, *this->Rays, settings);
    this->Solver->Solve();
    return *this->Solver;
  }

  /// The same scene by hierarchical radiosity with volume clustering (HRVC): volume clusters
  /// directly over the faces, no face clusters.
  const RadiositySolver& SolveWithVolumeClusters(RadiositySettings settings = RadiositySettings())
  {
    this->Forest = SingleFaceForest(this->Mesh);
    settings.VolumeClustering = true;
    this->Solver = std::make_unique<RadiositySolver>(this->Mesh, this->Forest, this->Materials, *this->Rays, settings);
    this->Solver->Solve();
    return *this->Solver;
  }

private:
  FaceClusterTree Forest;
};

/// A 6 x 6 x 3 room seen from inside (16 x 16 squares per side), floor at z = 0.
inline TriangleMesh WideRoom()
{
  TriangleMesh room = Cube(16);
  Flip(room);
  for (Vector3& p : room.Points)
  {
    p = Vector3(6.0 * p.x() - 3.0, 6.0 * p.y() - 3.0, 3.0 * p.z());
  }
  return room;
}

/// A unit cube room seen from inside (n x n squares per side), with a square lamp in the ceiling,
/// a red wall and a floating box that casts shadows: a closed scene with corners, contact-free
/// occlusion and colour.
inline SolvedScene Room(int n)
{
  TriangleMesh room = Cube(n);
  Flip(room);
  const Index walls = room.FaceCount();
  TriangleMesh box = Cube(2);
  for (Vector3& p : box.Points)
  {
    p = Vector3(0.35, 0.35, 0.3) + 0.3 * p;
  }
  Append(room, box, Vector3::Zero());
  SolvedScene scene(std::move(room), Vector3(0.7, 0.5, 0.3));
  for (Index f = 0; f < walls; ++f)
  {
    const Vector3 c = scene.FaceCentroid(f);
    if (c.z() > 0.999 && std::abs(c.x() - 0.5) < 0.2 && std::abs(c.y() - 0.5) < 0.2)
    {
      scene.Materials.Emission[f] = Vector3(10.0, 9.0, 8.0);
    }
    if (c.x() < 1e-3)
    {
      scene.Materials.Reflectance[f] = Vector3(0.8, 0.1, 0.1); // a red wall
    }
  }
  return scene;
}

/// `object` emitting 1 evenly, 1.2 above the floor of a closed black room (6 x 6 x 3, 16 x 16
/// squares per side; rho 0 everywhere): all its light must land on the walls or on itself. The
/// room's faces come first; `walls` is their count.
inline SolvedScene EmittingObjectInABlackRoom(const TriangleMesh& object, Index& walls)
{
  TriangleMesh room = Cube(16);
  Flip(room);
  for (Vector3& p : room.Points)
  {
    p = Vector3(6.0 * p.x() - 3.0, 6.0 * p.y() - 3.0, 3.0 * p.z());
  }
  walls = room.FaceCount();
  Append(room, object, Vector3(0.0, 0.0, 1.2));
  SolvedScene scene(std::move(room), Vector3::Zero());
  for (Index f = walls; f < scene.Mesh.FaceCount(); ++f)
  {
    scene.Materials.Emission[f] = Vector3::Ones();
  }
  return scene;
}

/// The inside of a unit sphere (rho 0.5) whose cap z > 0.8 emits 10: every face's exact
/// radiosity is its emission plus `reflected` = rho mean(E) / (1 - rho) (the sphere property).
inline SolvedScene SphereWithEmittingCap(int subdivisions, double& reflected)
{
  SolvedScene scene(InwardSphere(subdivisions), Vector3::Constant(0.5));
  double area = 0.0, emitted = 0.0;
  for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
  {
    const bool cap = scene.FaceCentroid(f).z() > 0.8;
    scene.Materials.Emission[f] = Vector3::Constant(cap ? 10.0 : 0.0);
    area += scene.Mesh.Area(f);
    emitted += scene.Mesh.Area(f) * (cap ? 10.0 : 0.0);
  }
  reflected = 0.5 * (emitted / area) / (1.0 - 0.5);
  return scene;
}

/// A lamp disk of radius 1 facing down at height h (emission (2, 1, 0.5), black) over a small
/// receiver square at the origin, the only surface that reflects (0.5). `lampArea`: the polygon's
/// area, as the disk radius the formula should see; the lamp's faces come first.
inline SolvedScene DiskOverReceiver(double h, double& lampArea, Index& lampFaces)
{
  TriangleMesh mesh = Disk(1.0, 24, h, true);
  lampArea = 0.0;
  for (Index f = 0; f < mesh.FaceCount(); ++f)
  {
    lampArea += mesh.Area(f);
  }
  lampFaces = mesh.FaceCount();
  Append(mesh, Grid(4, 0.02), Vector3(-0.01, -0.01, 0.0));
  SolvedScene scene(std::move(mesh), Vector3::Zero());
  for (Index f = 0; f < lampFaces; ++f)
  {
    scene.Materials.Emission[f] = Vector3(2.0, 1.0, 0.5);
  }
  for (Index f = lampFaces; f < scene.Mesh.FaceCount(); ++f)
  {
    scene.Materials.Reflectance[f] = Vector3::Constant(0.5);
  }
  return scene;
}

/// The area-weighted mean radiosity (mean of channels) of the faces `select` picks.
inline double MeanRadiosity(
  const TriangleMesh& mesh, const LargeVector<Vector3>& radiosity, const std::function<bool(Index)>& select)
{
  double sum = 0.0, area = 0.0;
  for (Index f = 0; f < mesh.FaceCount(); ++f)
  {
    if (select(f))
    {
      sum += mesh.Area(f) * radiosity[f].mean();
      area += mesh.Area(f);
    }
  }
  return area > 0.0 ? sum / area : 0.0;
}

/// The same, of the scene's last solve.
inline double MeanRadiosity(const SolvedScene& scene, const std::function<bool(Index)>& select)
{
  return MeanRadiosity(scene.Mesh, scene.Solver->Radiosity, select);
}

/// A closed room [0,1]^3 seen from inside, n x n squares per side, shifted by `offset`.
inline TriangleMesh RoomAt(int n, const Vector3& offset)
{
  TriangleMesh room = Cube(n);
  Flip(room);
  TriangleMesh placed;
  Append(placed, room, offset);
  return placed;
}

/// Emission on the ceiling faces of the room at `offset` within 0.2 of its centre line.
inline void LightTheCeiling(LitMesh& scene, const Vector3& offset, Index begin, Index end)
{
  for (Index f = begin; f < end; ++f)
  {
    const Vector3 c = scene.FaceCentroid(f) - offset;
    if (c.z() > 0.999 && std::abs(c.x() - 0.5) < 0.2 && std::abs(c.y() - 0.5) < 0.2)
    {
      scene.Materials.Emission[f] = Vector3(10.0, 10.0, 10.0);
    }
  }
}

/// A closed room (n x n squares per side) with a box of side 0.3 `lift` above its floor ((n / 4)^2
/// squares per side, its lowest corner at x = y = `corner`), rho 0.6, a lamp in the ceiling, all
/// scaled by `scale`; the room's faces come first (`walls` of them).
inline SolvedScene BoxInARoom(int n, Index& walls, double lift = 0.0, double scale = 1.0, double corner = 0.3)
{
  TriangleMesh mesh = RoomAt(n, Vector3::Zero());
  walls = mesh.FaceCount();
  TriangleMesh box = Cube(std::max(1, n / 4));
  for (Vector3& p : box.Points)
  {
    p = Vector3(corner, corner, lift) + 0.3 * p;
  }
  Append(mesh, box, Vector3::Zero());
  for (Vector3& p : mesh.Points)
  {
    p *= scale;
  }
  SolvedScene scene(std::move(mesh), Vector3::Constant(0.6));
  for (Index f = 0; f < walls; ++f)
  {
    const Vector3 c = scene.FaceCentroid(f) / scale;
    if (c.z() > 0.999 && std::abs(c.x() - 0.5) < 0.2 && std::abs(c.y() - 0.5) < 0.2)
    {
      scene.Materials.Emission[f] = Vector3(10.0, 10.0, 10.0);
    }
  }
  return scene;
}

/// The scene of the mesh-independence cases: a closed unit room (n x n squares per wall, rho
/// 0.6), a lamp of 1/3 x 1/3 in the middle of the ceiling (emission 10) and a box of side 0.3
/// floating at height 0.2, tessellated n / 3 per side. With n a multiple of 6 every
/// resolution has the same lamp and box (BoxInARoom's lamp edge falls inside faces).
inline SolvedScene MeshIndependenceRoom(int n, Index& walls)
{
  TriangleMesh mesh = RoomAt(n, Vector3::Zero());
  walls = mesh.FaceCount();
  TriangleMesh box = Cube(n / 3);
  for (Vector3& p : box.Points)
  {
    p = Vector3(0.35, 0.35, 0.2) + 0.3 * p;
  }
  Append(mesh, box, Vector3::Zero());
  SolvedScene scene(std::move(mesh), Vector3::Constant(0.6));
  for (Index f = 0; f < walls; ++f)
  {
    const Vector3 c = scene.FaceCentroid(f);
    if (c.z() > 0.999 && std::abs(c.x() - 0.5) < 1.0 / 6.0 && std::abs(c.y() - 0.5) < 1.0 / 6.0)
    {
      scene.Materials.Emission[f] = Vector3(10.0, 10.0, 10.0);
    }
  }
  return scene;
}

/// The mean radiosity of each wall and box side of BoxInARoom (or MeshIndependenceRoom), lamp
/// faces left out.
inline std::vector<double> Regions(const SolvedScene& scene, const LargeVector<Vector3>& radiosity, Index walls)
{
  std::vector<double> means;
  const Index perSide = walls / 6, perBoxSide = (scene.Mesh.FaceCount() - walls) / 6;
  for (int side = 0; side < 12; ++side)
  {
    const Index begin = side < 6 ? side * perSide : walls + (side - 6) * perBoxSide;
    const Index end = begin + (side < 6 ? perSide : perBoxSide);
    means.push_back(MeanRadiosity(scene.Mesh, radiosity, [&](Index f) {
      return f >= begin && f < end && scene.Materials.Emission[f].maxCoeff() == 0.0;
    }));
  }
  return means;
}

/// The largest |a[r] / b[r] - 1| over regions r: how far two sets of region means are apart.
inline double WorstRatio(const std::vector<double>& a, const std::vector<double>& b)
{
  double worst = 0.0;
  for (std::size_t r = 0; r < a.size(); ++r)
  {
    worst = std::max(worst, std::abs(a[r] / b[r] - 1.0));
  }
  return worst;
}

/// Prints a measured error with the solve's size, so the test log keeps the numbers.
inline void Measured(const char* what, double value, const RadiositySolver& solver)
{
  const RadiosityStatistics& s = solver.Statistics();
  std::printf("[ measured ] %s %.5f (%lld leaves, %lld links, %.2f s refine)\n", what, value, (long long)s.LeafElements,
    (long long)s.Links, s.RefineSeconds);
}

inline RadiositySettings WithEpsilon(double epsilon)
{
  RadiositySettings settings;
  settings.Epsilon = epsilon;
  return settings;
}

} // namespace fcr::fixtures
