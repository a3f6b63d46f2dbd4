#include "AdaptiveRayScene.h"
#include "EmbreeRayCaster.h"
#include "MeshFixtures.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

using namespace fcr;

namespace
{
// Two 8 x 8 squares facing each other at z = 0 and z = 1 with a tilted 4 x 4 blocker between:
// enough triangles for the two builds to make different hierarchies.
TriangleMesh Scene()
{
  TriangleMesh mesh = fixtures::Grid(8);
  fixtures::Append(mesh, fixtures::Grid(8), Vector3(0, 0, 1));
  TriangleMesh blocker = fixtures::Grid(4, 0.4);
  for (Vector3& p : blocker.Points)
  {
    p.z() = 0.3 * p.x() + 0.1 * p.y();
  }
  fixtures::Append(mesh, blocker, Vector3(0.3, 0.3, 0.4));
  return mesh;
}

struct Segments
{
  std::vector<Vector3> From, To;
};

Segments RandomSegments(int count)
{
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Segments s;
  for (int i = 0; i < count; ++i)
  {
    s.From.emplace_back(unit(random), unit(random), 0.0);
    s.To.emplace_back(unit(random), unit(random), 1.0);
  }
  return s;
}

std::vector<bool> Answers(const RayCaster& caster, const Segments& s)
{
  std::vector<bool> occluded;
  for (std::size_t i = 0; i < s.From.size(); ++i)
  {
    occluded.push_back(caster.Occluded(s.From[i], s.To[i]));
  }
  return occluded;
}
} // namespace

TEST(AdaptiveRayScene, FastBuildAnswersAsTheDefaultBuild)
{
  const TriangleMesh mesh = Scene();
  const EmbreeRayCaster balanced(mesh), fast(mesh, RaySceneQuality::FastBuild);
  const Segments s = RandomSegments(4000);
  const std::vector<bool> expected = Answers(balanced, s);
  EXPECT_EQ(Answers(fast, s), expected);
  int blocked = 0;
  for (const bool b : expected)
  {
    blocked += b;
  }
  EXPECT_GT(blocked, 200) << "the blocker must stop some segments";
  EXPECT_LT(blocked, 3000);
  for (std::size_t i = 0; i < 200; ++i)
  {
    const Vector3 direction = s.To[i] - s.From[i];
    const RayHit a = balanced.ClosestHit(s.From[i] - 1e-3 * direction, direction);
    const RayHit b = fast.ClosestHit(s.From[i] - 1e-3 * direction, direction);
    ASSERT_EQ(a.Face, b.Face) << "ray " << i;
    EXPECT_EQ(a.Distance, b.Distance) << "ray " << i;
  }
}

TEST(AdaptiveRayScene, RebuildsOnceTheRaysReachFourPerFace)
{
  const TriangleMesh mesh = Scene();
  const AdaptiveRayScene scene(mesh);
  const Segments s = RandomSegments(2000);
  const std::vector<bool> before = Answers(scene, s);
  const std::int64_t threshold = AdaptiveRayScene::RebuildAfterRaysPerFace * mesh.FaceCount();
  EXPECT_EQ(scene.Checkpoint(0), 0.0);
  EXPECT_EQ(scene.Checkpoint(threshold - 1), 0.0);
  EXPECT_FALSE(scene.Rebuilt());
  EXPECT_EQ(scene.RebuildSeconds(), 0.0);

  const double seconds = scene.Checkpoint(threshold);
  EXPECT_TRUE(scene.Rebuilt());
  EXPECT_GT(seconds, 0.0);
  EXPECT_EQ(seconds, scene.RebuildSeconds());
  EXPECT_EQ(Answers(scene, s), before) << "the rebuilt scene holds the same triangles";
  EXPECT_EQ(Answers(scene, s), Answers(EmbreeRayCaster(mesh), s));

  EXPECT_EQ(scene.Checkpoint(10 * threshold), 0.0) << "rebuilt once only";
  EXPECT_EQ(scene.RebuildSeconds(), seconds);
}
