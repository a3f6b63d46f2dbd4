#pragma once
// Builds the hierarchy, materials and ray caster of a test mesh and runs the solver on it.

#include "EmbreeRayCaster.h"
#include "FaceClusterBuilder.h"
#include "RadiositySolver.h"

#include <memory>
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
};

inline RadiositySettings WithEpsilon(double epsilon)
{
  RadiositySettings settings;
  settings.Epsilon = epsilon;
  return settings;
}

} // namespace fcr::fixtures
