// Progressive radiosity against closed forms (the closed furnace, direct light under a coaxial
// disk), and what users rely on: determinism for any thread count, progress and abort.
#include "AnalyticFormFactors.h"
#include "EmbreeRayCaster.h"
#include "MeshFixtures.h"
#include "ProgressiveRadiosity.h"
#include "SolverFixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace fcr;
using namespace fcr::fixtures;

namespace
{

using Scene = LitMesh;

/// The room with a floating box and a lamp in the middle of its ceiling.
Scene Room()
{
  Scene scene(RoomWithFloatingBox(6, 2), Vector3(0.7, 0.5, 0.3));
  for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
  {
    const Vector3 c = scene.FaceCentroid(f);
    if (c.z() > 0.999 && std::abs(c.x() - 0.5) < 0.2 && std::abs(c.y() - 0.5) < 0.2)
    {
      scene.Materials.Emission[f] = Vector3(10.0, 9.0, 8.0);
    }
  }
  return scene;
}

void Measured(const char* what, double value, const ProgressiveStatistics& s)
{
  std::printf("[ measured ] %s %.5f (%lld shots, %lld rays, %.2f s)\n", what, value, (long long)s.Shots,
    (long long)s.RaysCast, s.Seconds);
}

} // namespace

TEST(ProgressiveRadiosity, ClosedFurnaceInACubeRoom)
{
  // Uniform emission e and reflectance rho inside a closed room: B = e / (1 - rho) = 2.
  TriangleMesh room = Cube(4);
  Flip(room);
  Scene scene(std::move(room), Vector3::Constant(0.5), Vector3::Constant(1.0));
  const EmbreeRayCaster& rays = *scene.Rays;
  ProgressiveSettings settings;
  settings.Tolerance = 1e-4;
  ProgressiveRadiosity solver(scene.Mesh, scene.Materials, rays, settings);
  ASSERT_TRUE(solver.Solve());
  double worst = 0.0;
  for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(solver.Radiosity[f][c] / 2.0 - 1.0));
    }
    EXPECT_NEAR(solver.Irradiance[f][0], 2.0, 0.02);
  }
  const ProgressiveStatistics& s = solver.Statistics();
  Measured("furnace: worst face relative error", worst, s);
  EXPECT_LT(worst, 0.01);
  EXPECT_TRUE(s.Converged);
  EXPECT_LE(s.UnshotFraction, 1e-4);
  EXPECT_LT(s.EnergyResidual, 0.01);
  EXPECT_GT(s.Shots, scene.Mesh.FaceCount()) << "every face shoots, most of them more than once";
  EXPECT_GT(s.RaysCast, 0);
}

TEST(ProgressiveRadiosity, DirectLightUnderACoaxialDisk)
{
  // A lamp disk facing down at height h over a small receiver: irradiance M R^2 / (R^2 + h^2).
  for (const double h : { 0.5, 1.0, 2.0 })
  {
    const TriangleMesh lamp = Disk(1.0, 12, h, true);
    const Index lampFaces = lamp.FaceCount();
    TriangleMesh mesh = lamp;
    Append(mesh, Grid(4, 0.02), Vector3(-0.01, -0.01, 0.0));
    Scene scene(std::move(mesh)); // the receiver: grey 0.5
    double lampArea = 0.0; // the polygon's, as the disk radius the formula should see
    for (Index f = 0; f < lampFaces; ++f)
    {
      lampArea += lamp.Area(f);
      scene.Materials.Emission[f] = Vector3(2.0, 1.0, 0.5);
      scene.Materials.Reflectance[f] = Vector3::Zero();
    }
    const EmbreeRayCaster& rays = *scene.Rays;
    ProgressiveRadiosity solver(scene.Mesh, scene.Materials, rays, ProgressiveSettings());
    ASSERT_TRUE(solver.Solve());
    const double formFactor = analytic::PointToCoaxialDisk(std::sqrt(lampArea / M_PI), h);
    double worst = 0.0;
    for (Index f = lampFaces; f < scene.Mesh.FaceCount(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double expected = scene.Materials.Emission[0][c] * formFactor;
        worst = std::max(worst, std::abs(solver.Irradiance[f][c] / expected - 1.0));
        EXPECT_NEAR(solver.Radiosity[f][c], 0.5 * solver.Irradiance[f][c], 1e-12);
      }
    }
    Measured("coaxial disk: worst irradiance relative error", worst, solver.Statistics());
    EXPECT_LT(worst, 0.02) << "h = " << h;
    // The lamp faces are coplanar: none lights another.
    for (Index f = 0; f < lampFaces; ++f)
    {
      EXPECT_EQ(solver.Irradiance[f], Vector3::Zero());
    }
  }
}

TEST(ProgressiveRadiosity, ShadowsAndTheResultDoesNotDependOnTheThreadCount)
{
  const Scene scene = Room();
  const EmbreeRayCaster& rays = *scene.Rays;
  ProgressiveSettings settings;
  settings.ReceiverSamples = 3;
  settings.Tolerance = 1e-2;
  std::vector<LargeVector<Vector3>> results;
  for (const unsigned threads : { 1u, 2u })
  {
    settings.ThreadCount = threads;
    ProgressiveRadiosity solver(scene.Mesh, scene.Materials, rays, settings);
    ASSERT_TRUE(solver.Solve());
    results.push_back(solver.Radiosity);
    EXPECT_TRUE(solver.Statistics().Converged);
  }
  EXPECT_EQ(results[0], results[1]) << "bit for bit";
  // The floor under the box is darker than the floor away from it (the box shades the lamp).
  double under = 0.0, open = 0.0;
  for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
  {
    const Vector3 c = scene.FaceCentroid(f);
    if (c.z() < 1e-6)
    {
      const bool shaded = std::abs(c.x() - 0.5) < 0.1 && std::abs(c.y() - 0.5) < 0.1;
      const bool lit = std::abs(c.x() - 0.5) > 0.4 || std::abs(c.y() - 0.5) > 0.4;
      under = shaded ? std::max(under, results[0][f][0]) : under;
      open = lit ? std::max(open, results[0][f][0]) : open;
    }
  }
  EXPECT_GT(under, 0.0) << "indirect light reaches under the box";
  EXPECT_LT(under, 0.8 * open);
}

TEST(ProgressiveRadiosity, ProgressRisesAndAbortStops)
{
  const Scene scene = Room();
  const EmbreeRayCaster& rays = *scene.Rays;
  ProgressiveSettings settings;
  settings.Tolerance = 1e-2;
  std::vector<double> seen;
  ProgressiveRadiosity solver(scene.Mesh, scene.Materials, rays, settings);
  EXPECT_TRUE(solver.Solve([&](double p) {
    seen.push_back(p);
    return true;
  }));
  ASSERT_GT(seen.size(), 10u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_LT(seen[seen.size() / 2], 1.0);

  int calls = 0;
  ProgressiveRadiosity aborted(scene.Mesh, scene.Materials, rays, settings);
  EXPECT_FALSE(aborted.Solve([&](double) { return ++calls < 3; }));
  EXPECT_TRUE(aborted.Statistics().Aborted);
  EXPECT_EQ(aborted.Statistics().Shots, 2);
  EXPECT_TRUE(aborted.Radiosity.empty());
}

TEST(ProgressiveRadiosity, MaximumShotsStopsUnconvergedAndNoEmitterGivesZero)
{
  Scene scene = Room();
  const EmbreeRayCaster& rays = *scene.Rays;
  ProgressiveSettings settings;
  settings.Tolerance = 1e-6;
  settings.MaximumShots = 20;
  ProgressiveRadiosity limited(scene.Mesh, scene.Materials, rays, settings);
  ASSERT_TRUE(limited.Solve());
  EXPECT_EQ(limited.Statistics().Shots, 20);
  EXPECT_FALSE(limited.Statistics().Converged);
  EXPECT_GT(limited.Statistics().UnshotFraction, 1e-6);

  std::fill(scene.Materials.Emission.begin(), scene.Materials.Emission.end(), Vector3::Zero());
  ProgressiveRadiosity dark(scene.Mesh, scene.Materials, rays, settings);
  ASSERT_TRUE(dark.Solve());
  EXPECT_EQ(dark.Statistics().Shots, 0);
  EXPECT_TRUE(dark.Statistics().Converged);
  for (const Vector3& b : dark.Radiosity)
  {
    EXPECT_EQ(b, Vector3::Zero());
  }
}
