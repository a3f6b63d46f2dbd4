// Hierarchical radiosity with volume clustering (HRVC, RadiositySettings::VolumeClustering over
// a SingleFaceForest), the baseline face cluster radiosity is compared against: the same closed
// forms as the face cluster solver, and the cost that makes it the baseline (every face visited
// at every push-pull, elements growing with the face count).
#include "AnalyticFormFactors.h"
#include "SolverFixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace fcr;
using namespace fcr::fixtures;

TEST(VolumeClustering, TheForestHasEveryFaceAsARoot)
{
  const TriangleMesh mesh = Cube(3);
  const FaceClusterTree forest = SingleFaceForest(mesh);
  EXPECT_EQ(forest.NodeCount(), mesh.FaceCount());
  EXPECT_EQ(static_cast<Index>(forest.Roots.size()), mesh.FaceCount());
  for (Index f = 0; f < mesh.FaceCount(); ++f)
  {
    EXPECT_NEAR(forest.Area[f], mesh.Area(f), 1e-15);
    EXPECT_EQ(forest.FaceEnd[f] - forest.FaceBegin[f], 1);
  }
  EXPECT_EQ(forest.MeshChecksum, MeshChecksum(mesh));
}

TEST(VolumeClustering, ClosedFurnaceIsUniformEverywhere)
{
  SolvedScene scene(InwardSphere(3), Vector3::Constant(0.5), Vector3::Constant(1.0));
  const RadiositySolver& solver = scene.SolveWithVolumeClusters(WithEpsilon(1e-6));
  double worst = 0.0;
  for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
  {
    worst = std::max(worst, std::abs(solver.Radiosity[f][0] / 2.0 - 1.0));
  }
  Measured("HRVC furnace: worst face relative error", worst, solver);
  Measured("HRVC furnace: energy residual", solver.Statistics().EnergyResidual, solver);
  EXPECT_LT(worst, 0.005);
  EXPECT_LT(solver.Statistics().EnergyResidual, 0.005);
  EXPECT_TRUE(solver.Statistics().Converged);
  EXPECT_EQ(solver.Statistics().FaceClusterElements, 0) << "no face clusters in HRVC";
  EXPECT_GT(solver.Statistics().VolumeClusterElements, scene.Mesh.FaceCount() / 4);
}

TEST(VolumeClustering, SpherePropertyWithAnEmittingCap)
{
  double reflected = 0.0;
  SolvedScene scene = SphereWithEmittingCap(5, reflected);
  const RadiositySolver& solver = scene.SolveWithVolumeClusters(WithEpsilon(1e-5));
  double meanError = 0.0;
  for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
  {
    meanError += std::abs(solver.Radiosity[f][0] / (scene.Materials.Emission[f][0] + reflected) - 1.0);
  }
  meanError /= scene.Mesh.FaceCount();
  Measured("HRVC sphere with a cap: per-face mean relative error", meanError, solver);
  // Measured 2.3% and 1.1% (face clusters, at 80k faces and Epsilon 1e-6: under 2% and 0.5%).
  EXPECT_LT(meanError, 0.03);
  EXPECT_LT(solver.Statistics().EnergyResidual, 0.015);
}

TEST(VolumeClustering, DirectLightUnderACoaxialDisk)
{
  const double h = 1.0;
  double lampArea = 0.0;
  Index lampFaces = 0;
  SolvedScene scene = DiskOverReceiver(h, lampArea, lampFaces);
  const RadiositySolver& solver = scene.SolveWithVolumeClusters(WithEpsilon(1e-7));
  const double formFactor = analytic::PointToCoaxialDisk(std::sqrt(lampArea / M_PI), h);
  double worst = 0.0;
  for (Index f = lampFaces; f < scene.Mesh.FaceCount(); ++f)
  {
    worst = std::max(worst, std::abs(solver.Irradiance[f][0] / (2.0 * formFactor) - 1.0));
  }
  Measured("HRVC coaxial disk, h = 1: worst irradiance relative error", worst, solver);
  EXPECT_LT(worst, 0.01);
}

TEST(VolumeClustering, ClosedRoomBalancesEnergyAndResultDoesNotDependOnTheThreadCount)
{
  SolvedScene scene = Room(8);
  RadiositySettings settings = WithEpsilon(1e-4);
  settings.ThreadCount = 1;
  const LargeVector<Vector3> one = scene.SolveWithVolumeClusters(settings).Radiosity;
  const double residual = scene.Solver->Statistics().EnergyResidual;
  Measured("HRVC closed room: energy residual at Epsilon 1e-4", residual, *scene.Solver);
  settings.ThreadCount = 2;
  const LargeVector<Vector3> two = scene.SolveWithVolumeClusters(settings).Radiosity;
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t f = 0; f < one.size(); ++f)
  {
    ASSERT_EQ(one[f], two[f]) << "face " << f;
  }
  EXPECT_LT(residual, 0.05);
  EXPECT_TRUE(scene.Solver->Statistics().Converged);
}

TEST(VolumeClustering, CostGrowsWithThePolygonCount)
{
  // What face cluster radiosity avoids: at 16x the faces HRVC pushes its light to 16x the faces
  // at every iteration and opens several times the elements, while face cluster radiosity's
  // stay nearly flat (RadiositySolver.SolveCostFollowsTheLightingNotThePolygonCount).
  SolvedScene coarse = Room(8), fine = Room(32);
  const RadiosityStatistics a = coarse.SolveWithVolumeClusters(WithEpsilon(1e-4)).Statistics();
  const RadiosityStatistics b = fine.SolveWithVolumeClusters(WithEpsilon(1e-4)).Statistics();
  const RadiosityStatistics faceClusters = fine.Solve(WithEpsilon(1e-4)).Statistics();
  const double faceRatio = static_cast<double>(fine.Mesh.FaceCount()) / coarse.Mesh.FaceCount();
  std::printf("[ measured ] HRVC elements %lld -> %lld, links %lld -> %lld, face pushes per iteration %.0f -> %.0f; "
              "face clusters at the fine size: %lld elements, %lld links\n",
    (long long)a.ElementsCreated, (long long)b.ElementsCreated, (long long)a.Links, (long long)b.Links,
    double(a.FacePushes) / a.Iterations, double(b.FacePushes) / b.Iterations, (long long)faceClusters.ElementsCreated,
    (long long)faceClusters.Links);
  // Measured: face pushes per iteration 28 -> 426 for 16x the faces, elements 5,543 -> 24,759
  // (face clusters at the fine size: 5,633).
  EXPECT_GT(double(b.FacePushes) / b.Iterations, 0.5 * faceRatio * double(a.FacePushes) / a.Iterations);
  EXPECT_GT(b.ElementsCreated, 3 * faceClusters.ElementsCreated);
  EXPECT_EQ(faceClusters.FacePushes, 0);
}

TEST(VolumeClustering, AHangingLampLightsAClosedRoomWithoutLoss)
{
  // A lamp just below the ceiling shares its volume clusters with the ceiling it hides. The
  // cluster's mean radiosity alone spread the lamp's light over that hidden ceiling: 14% and 10%
  // of it were lost at Epsilon 1e-3 and 1e-4 (2.3% and 1.1% now; face clusters 0.1%). No
  // reflection: everything emitted is absorbed.
  TriangleMesh room = Cube(16);
  Flip(room);
  const Index walls = room.FaceCount();
  Append(room, Disk(0.15, 6, 0.0, true), Vector3(0.5, 0.5, 0.995));
  SolvedScene scene(std::move(room), Vector3::Zero());
  for (Index f = walls; f < scene.Mesh.FaceCount(); ++f)
  {
    scene.Materials.Emission[f] = Vector3::Constant(10.0);
  }
  for (const double epsilon : { 1e-3, 1e-4 })
  {
    const RadiositySolver& solver = scene.SolveWithVolumeClusters(WithEpsilon(epsilon));
    Measured(("HRVC hanging lamp: energy residual at Epsilon " + std::to_string(epsilon)).c_str(),
      solver.Statistics().EnergyResidual, solver);
    EXPECT_LT(solver.Statistics().EnergyResidual, 0.03) << "Epsilon " << epsilon;
  }
}
