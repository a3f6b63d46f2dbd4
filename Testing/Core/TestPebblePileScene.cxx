#include "PebblePileScene.h"

#include "SceneChecks.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace fcr;

namespace
{
/// The faces of part `name`, which the generators lay contiguously.
std::pair<Index, Index> PartRange(const SceneMesh& scene, const std::string& name)
{
  const auto part = std::find(scene.PartNames.begin(), scene.PartNames.end(), name) - scene.PartNames.begin();
  const auto first = std::find(scene.PartIds.begin(), scene.PartIds.end(), part) - scene.PartIds.begin();
  const auto last = scene.PartIds.rend() - std::find(scene.PartIds.rbegin(), scene.PartIds.rend(), part);
  return { first, last };
}
}

TEST(PebblePileScene, EveryPebbleClosedOutwardAndApart)
{
  PebblePileSettings settings;
  settings.PebbleCount = 300;
  settings.TargetFaces = 40000;
  settings.Seed = 7;
  const SceneMesh scene = MakePebblePile(settings);
  const auto [first, end] = PartRange(scene, "pebbles");
  const Index perPebble = (end - first) / settings.PebbleCount;
  ASSERT_EQ(perPebble * settings.PebbleCount, end - first);
  EXPECT_EQ(perPebble, 108); // 12 n^2 with the largest n within 36,000 / 300 = 120 faces
  EXPECT_NEAR(scene.FaceCount(), settings.TargetFaces, 0.1 * settings.TargetFaces);
  std::vector<Eigen::AlignedBox3d> boxes;
  for (Index k = 0; k < settings.PebbleCount; ++k)
  {
    const Index a = first + k * perPebble, b = a + perPebble;
    const auto edges = fixtures::CountEdges(scene.Mesh, a, b);
    ASSERT_EQ(edges.Repeated, 0) << "pebble " << k;
    ASSERT_EQ(edges.Unpaired, 0) << "pebble " << k;
    ASSERT_GT(fixtures::SignedVolume(scene.Mesh, a, b), 0.0) << "pebble " << k;
    Eigen::AlignedBox3d box;
    for (Index f = a; f < b; ++f)
    {
      for (Index v : scene.Mesh.Triangles[f])
      {
        box.extend(scene.Mesh.Points[v]);
      }
    }
    EXPECT_GT(box.min()[1], 0.0) << "pebble " << k << " reaches below the floor";
    boxes.push_back(box);
  }
  // Separate pebbles: bounding boxes overlap by at most a hair (neighbours may touch).
  Index overlapping = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i)
  {
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
    {
      const auto common = boxes[i].intersection(boxes[j]);
      overlapping += !common.isEmpty() && common.sizes().minCoeff() > 1e-9 ? 1 : 0;
    }
  }
  EXPECT_EQ(overlapping, 0);
  // The floor faces up, the light down and it emits.
  const auto [floorFirst, floorEnd] = PartRange(scene, "floor");
  EXPECT_GT(scene.Mesh.DoubleAreaNormal(floorFirst)[1], 0.0);
  const auto [lightFirst, lightEnd] = PartRange(scene, "light");
  EXPECT_LT(scene.Mesh.DoubleAreaNormal(lightFirst)[1], 0.0);
  EXPECT_GT(scene.Emission[lightFirst][0], 0.0f);
  EXPECT_GT(lightEnd - lightFirst + floorEnd - floorFirst, 0);
}

TEST(PebblePileScene, SameSeedSameSceneOtherSeedOtherScene)
{
  PebblePileSettings settings;
  settings.PebbleCount = 50;
  settings.TargetFaces = 5000;
  settings.Seed = 3;
  const SceneMesh a = MakePebblePile(settings), b = MakePebblePile(settings);
  settings.Seed = 4;
  const SceneMesh c = MakePebblePile(settings);
  ASSERT_EQ(a.Mesh.Points.size(), b.Mesh.Points.size());
  ASSERT_EQ(a.Mesh.Points.size(), c.Mesh.Points.size());
  bool allSame = true, anyDifferent = false;
  for (std::size_t p = 0; p < a.Mesh.Points.size(); ++p)
  {
    allSame = allSame && a.Mesh.Points[p] == b.Mesh.Points[p];
    anyDifferent = anyDifferent || a.Mesh.Points[p] != c.Mesh.Points[p];
  }
  EXPECT_TRUE(allSame);
  EXPECT_TRUE(anyDifferent);
  EXPECT_TRUE(a.Reflectance == b.Reflectance);
}

TEST(PebblePileScene, TenThousandPebbles)
{
  PebblePileSettings settings;
  settings.PebbleCount = 10000;
  settings.TargetFaces = 1200000;
  const SceneMesh scene = MakePebblePile(settings);
  const auto [first, end] = PartRange(scene, "pebbles");
  EXPECT_EQ(end - first, 10000 * 108);
  EXPECT_NEAR(scene.FaceCount(), settings.TargetFaces, 0.1 * settings.TargetFaces);
}
