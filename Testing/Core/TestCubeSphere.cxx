#include "CubeSphere.h"
#include "FurnaceSphereScene.h"

#include "SceneChecks.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fcr;

TEST(CubeSphere, ClosedOutwardAndOnTheUnitSphere)
{
  for (int n : { 1, 2, 5, 16 })
  {
    const TriangleMesh sphere = MakeCubeSphere(n);
    EXPECT_EQ(sphere.FaceCount(), 12 * n * n);
    EXPECT_EQ(static_cast<Index>(sphere.Points.size()), 6 * n * n + 2); // Euler: V - E + F = 2
    const auto edges = fixtures::CountEdges(sphere);
    EXPECT_EQ(edges.Directed, 3 * sphere.FaceCount());
    EXPECT_EQ(edges.Repeated, 0);
    EXPECT_EQ(edges.Unpaired, 0);
    for (const Vector3& p : sphere.Points)
    {
      EXPECT_NEAR(p.norm(), 1.0, 1e-12);
    }
    EXPECT_GT(fixtures::SignedVolume(sphere, 0, sphere.FaceCount()), 0.0);
  }
  // Fine enough, the enclosed volume approaches 4/3 pi from below.
  const TriangleMesh fine = MakeCubeSphere(32);
  const double volume = fixtures::SignedVolume(fine, 0, fine.FaceCount());
  EXPECT_LT(volume, 4.0 / 3.0 * M_PI);
  EXPECT_GT(volume, 0.998 * 4.0 / 3.0 * M_PI);
}

TEST(CubeSphere, FacesOfSimilarSize)
{
  const TriangleMesh sphere = MakeCubeSphere(20);
  double smallest = 1e30, largest = 0.0;
  for (Index f = 0; f < sphere.FaceCount(); ++f)
  {
    smallest = std::min(smallest, sphere.Area(f));
    largest = std::max(largest, sphere.Area(f));
  }
  EXPECT_LT(largest / smallest, 2.0); // the plain cube projection gives over 5
}

TEST(FurnaceSphereScene, InwardUniformAndNearTheTargetCount)
{
  for (double target : { 1000.0, 10000.0, 100000.0, 1000000.0 })
  {
    const SceneMesh scene = MakeFurnaceSphere(target, 0.5f, 2.0f, 3.0);
    EXPECT_NEAR(scene.FaceCount(), target, 0.06 * target) << target;
    if (target > 100000.0)
    {
      continue; // the edge map below is slow at a million faces
    }
    const auto edges = fixtures::CountEdges(scene.Mesh);
    EXPECT_EQ(edges.Repeated + edges.Unpaired, 0);
    EXPECT_LT(fixtures::SignedVolume(scene.Mesh, 0, scene.FaceCount()), -0.98 * 4.0 / 3.0 * M_PI * 27.0);
    for (Index f = 0; f < scene.FaceCount(); ++f)
    {
      ASSERT_EQ(scene.Reflectance[f][1], 0.5f);
      ASSERT_EQ(scene.Emission[f][2], 2.0f);
    }
  }
}
