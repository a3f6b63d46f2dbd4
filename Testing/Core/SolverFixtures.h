#pragma once
// Builds the hierarchy, materials and ray caster of a test mesh and runs the solver on it.

#include "EmbreeRayCaster.h"
#include "FaceClusterBuilder.h"
#include "RadiositySolver.h"

#include <memory>
#include <stdexcept>

namespace fcr::fixtures
{

struct SolvedScene
{
  TriangleMesh Mesh;
  FaceClusterTree Tree;
  SurfaceMaterials Materials;
  std::unique_ptr<EmbreeRayCaster> Rays;
  std::unique_ptr<RadiositySolver> Solver;

  /// Uniform materials; set Materials afterwards to vary them per face.
  explicit SolvedScene(TriangleMesh mesh, const Vector3& reflectance = Vector3::Constant(0.5),
    const Vector3& emission = Vector3::Zero())
    : Mesh(std::move(mesh))
  {
    const FaceClusterCost cost{ FaceClusterWeights() }; // the filter's default weights
    FaceClusterBuilder builder(cost);
    FaceClusterBuildReport report;
    if (!builder.Build(this->Mesh, this->Tree, report))
    {
      throw std::runtime_error("hierarchy build failed");
    }
    this->Materials.Reflectance.assign(this->Mesh.FaceCount(), reflectance);
    this->Materials.Emission.assign(this->Mesh.FaceCount(), emission);
    this->Rays = std::make_unique<EmbreeRayCaster>(this->Mesh);
  }

  const RadiositySolver& Solve(const RadiositySettings& settings = RadiositySettings())
  {
    this->Solver = std::make_unique<RadiositySolver>(this->Mesh, this->Tree, this->Materials, *this->Rays, settings);
    this->Solver->Solve();
    return *this->Solver;
  }

  Vector3 FaceCentroid(Index f) const
  {
    const Triangle& t = this->Mesh.Triangles[f];
    return (this->Mesh.Points[t[0]] + this->Mesh.Points[t[1]] + this->Mesh.Points[t[2]]) / 3.0;
  }
};

} // namespace fcr::fixtures
