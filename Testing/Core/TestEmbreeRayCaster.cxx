#include "EmbreeRayCaster.h"
#include "MeshFixtures.h"

#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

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

TEST(EmbreeRayCaster, ClosestHitFindsTheNearestFaceAndItsDistance)
{
  const TriangleMesh mesh = Scene(true);
  const EmbreeRayCaster caster(mesh);
  // Up from the lower square: the blocker (faces 16 and 17, after 8 + 8 of the two squares)
  // at z = 0.5, or past it the upper square at z = 1.
  const RayHit blocked = caster.ClosestHit(Vector3(0.5, 0.5, 0.0), Vector3(0, 0, 1));
  ASSERT_TRUE(blocked.Hit());
  EXPECT_GE(blocked.Face, 16);
  EXPECT_NEAR(blocked.Distance, 0.5, 1e-6);
  const RayHit open = caster.ClosestHit(Vector3(0.1, 0.1, 0.0), Vector3(0, 0, 2));
  ASSERT_TRUE(open.Hit());
  EXPECT_GE(open.Face, 8);
  EXPECT_LT(open.Face, 16);
  EXPECT_NEAR(open.Distance, 0.5, 1e-6) << "t in units of the direction's length";
  const Vector3 p = Vector3(0.1, 0.1, 0.0) + open.Distance * Vector3(0, 0, 2);
  EXPECT_NEAR(p.z(), 1.0, 1e-6);
  // From either side; nothing beyond `far`, nothing when the ray leaves the scene.
  EXPECT_TRUE(caster.ClosestHit(Vector3(0.5, 0.5, 2.0), Vector3(0, 0, -1)).Hit());
  EXPECT_FALSE(caster.ClosestHit(Vector3(0.5, 0.5, 0.0), Vector3(0, 0, 1), -1, 0.4).Hit());
  EXPECT_FALSE(caster.ClosestHit(Vector3(0.5, 0.5, 0.0), Vector3(1, 0, 0)).Hit());
}

TEST(EmbreeRayCaster, ClosestHitPassesTheFaceItStartsOn)
{
  const TriangleMesh mesh = Scene(false);
  const EmbreeRayCaster caster(mesh);
  // A point on face 0 of the lower square, going up through it at a grazing start.
  const Vector3 start(0.3, 0.1, 0.0);
  const RayHit any = caster.ClosestHit(start - Vector3(0, 0, 1e-3), Vector3(0, 0, 1));
  ASSERT_TRUE(any.Hit());
  EXPECT_LT(any.Face, 8) << "without `ignore` the lower square is met first";
  const RayHit past = caster.ClosestHit(start - Vector3(0, 0, 1e-3), Vector3(0, 0, 1), any.Face);
  ASSERT_TRUE(past.Hit());
  EXPECT_GE(past.Face, 8);
  EXPECT_NEAR(past.Distance, 1.001, 1e-5);
}

TEST(EmbreeRayCaster, ClosestHitNamesMeshFacesWhenZeroAreaFacesAreLeftOut)
{
  TriangleMesh mesh = Scene(false);
  // A degenerate face first shifts every Embree primitive by one.
  mesh.Triangles.insert(mesh.Triangles.begin(), Triangle{ 0, 0, 1 });
  const EmbreeRayCaster caster(mesh);
  const RayHit hit = caster.ClosestHit(Vector3(0.2, 0.7, 0.5), Vector3(0, 0, 1));
  ASSERT_TRUE(hit.Hit());
  const Triangle& t = mesh.Triangles[hit.Face];
  for (Index v : t)
  {
    EXPECT_NEAR(mesh.Points[v].z(), 1.0, 1e-12) << "the face met is one of the upper square's";
  }
}

TEST(EmbreeRayCaster, SegmentsTracedTogetherAnswerAsOneByOne)
{
  // Packets of 16 (full, and the last one of a batch partly filled) must give exactly Occluded's
  // answers: the link estimator's results may not depend on how rays are batched.
  const EmbreeRayCaster caster(Scene(true));
  std::vector<Vector3> from, to;
  for (int i = 0; i < 37; ++i)
  {
    for (int j = 0; j < 37; ++j)
    {
      from.emplace_back(i / 36.0, j / 36.0, 0.0);
      to.emplace_back((36 - j) / 36.0, (i * 7 % 37) / 36.0, 1.0);
    }
  }
  const int total = static_cast<int>(from.size());
  int blocked = 0;
  for (const int count : { 1, 3, 4, 15, 16, 17, 50, total })
  {
    const std::unique_ptr<bool[]> together(new bool[count]);
    caster.OccludedSegments(count, from.data(), to.data(), together.get());
    for (int k = 0; k < count; ++k)
    {
      ASSERT_EQ(together[k], caster.Occluded(from[k], to[k])) << "segment " << k << " of " << count;
      blocked += count == total && together[k];
    }
  }
  // Some pass through the blocker and most do not, so both answers are exercised.
  EXPECT_GT(blocked, 20);
  EXPECT_LT(blocked, total - 200);
}

TEST(EmbreeRayCaster, ClosestHitsTracedTogetherAnswerAsOneByOne)
{
  // The closure's enclosure probes go in packets of 16: each ray must meet the face (and at the
  // distance) ClosestHit finds for it alone, misses included.
  const TriangleMesh mesh = Scene(true);
  const EmbreeRayCaster caster(mesh);
  std::vector<Vector3> origins, directions;
  for (int i = 0; i < 23; ++i)
  {
    for (int j = 0; j < 23; ++j)
    {
      origins.emplace_back(i / 22.0, j / 22.0, -0.25);
      directions.emplace_back((11 - j) / 11.0, ((i * 5) % 23 - 11) / 11.0, 1.0);
    }
  }
  const int total = static_cast<int>(origins.size());
  int met = 0;
  for (const int count : { 1, 5, 16, 17, 40, total })
  {
    std::vector<RayHit> together(static_cast<std::size_t>(count));
    caster.ClosestHits(count, origins.data(), directions.data(), together.data());
    for (int k = 0; k < count; ++k)
    {
      const RayHit alone = caster.ClosestHit(origins[k], directions[k]);
      ASSERT_EQ(together[k].Face, alone.Face) << "ray " << k << " of " << count;
      ASSERT_EQ(together[k].Distance, alone.Distance) << "ray " << k << " of " << count;
      met += count == total && alone.Hit();
    }
  }
  // Some rays meet the squares or the blocker and some leave the scene.
  EXPECT_GT(met, 50);
  EXPECT_LT(met, total - 50);
}
