#include "EmbreeRayCaster.h"
#include "MeshFixtures.h"

#include <gtest/gtest.h>

#include <thread>

using namespace fcr;

namespace
{
// Two unit squares facing each other at z = 0 and z = 1, and a small blocker square at
// z = 0.5 over [0.4, 0.6]^2.
TriangleMesh Scene(bool withBlocker)
{
  TriangleMesh mesh = fixtures::Grid(2);
  fixtures::Append(mesh, fixtures::Grid(2), Vector3(0, 0, 1));
  if (withBlocker)
  {
    TriangleMesh blocker = fixtures::Grid(1, 0.2);
    fixtures::Append(mesh, blocker, Vector3(0.4, 0.4, 0.5));
  }
  return mesh;
}
} // namespace

TEST(EmbreeRayCaster, OpenSegmentBetweenSurfacesIsFree)
{
  const EmbreeRayCaster caster(Scene(false));
  // The end points lie on the two squares: the margin keeps them from hitting themselves.
  EXPECT_FALSE(caster.Occluded(Vector3(0.5, 0.5, 0.0), Vector3(0.5, 0.5, 1.0)));
  EXPECT_FALSE(caster.Occluded(Vector3(0.1, 0.2, 0.0), Vector3(0.9, 0.7, 1.0)));
}

TEST(EmbreeRayCaster, BlockerOccludesOnlyTheSegmentsThroughIt)
{
  const EmbreeRayCaster caster(Scene(true));
  EXPECT_TRUE(caster.Occluded(Vector3(0.5, 0.5, 0.0), Vector3(0.5, 0.5, 1.0)));
  EXPECT_TRUE(caster.Occluded(Vector3(0.45, 0.55, 0.0), Vector3(0.55, 0.45, 1.0)));
  EXPECT_FALSE(caster.Occluded(Vector3(0.1, 0.1, 0.0), Vector3(0.1, 0.1, 1.0)));
  // Crossing z = 0.5 at (0.35, 0.5): just beside the blocker.
  EXPECT_FALSE(caster.Occluded(Vector3(0.3, 0.5, 0.0), Vector3(0.4, 0.5, 1.0)));
  // A segment that ends before the blocker is not occluded by it.
  EXPECT_FALSE(caster.Occluded(Vector3(0.5, 0.5, 0.0), Vector3(0.5, 0.5, 0.4)));
}

TEST(EmbreeRayCaster, CountsAgreeAcrossThreads)
{
  const EmbreeRayCaster caster(Scene(true));
  // A 40 x 40 grid of vertical segments: those over the blocker's 0.2 x 0.2 are occluded.
  auto count = [&caster](int begin, int end) {
    int hits = 0;
    for (int i = begin; i < end; ++i)
    {
      for (int j = 0; j < 40; ++j)
      {
        const Vector3 p((i + 0.5) / 40.0, (j + 0.5) / 40.0, 0.0);
        hits += caster.Occluded(p, p + Vector3(0, 0, 1)) ? 1 : 0;
      }
    }
    return hits;
  };
  const int serial = count(0, 40);
  EXPECT_EQ(serial, 8 * 8); // cell centres strictly inside [0.4, 0.6]: 8 per axis
  int first = 0, second = 0;
  std::thread a([&] { first = count(0, 20); });
  std::thread b([&] { second = count(20, 40); });
  a.join();
  b.join();
  EXPECT_EQ(first + second, serial);
}
