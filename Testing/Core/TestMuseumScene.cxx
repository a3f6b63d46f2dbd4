#include "CornellBoxScene.h"
#include "MuseumScene.h"

#include "SceneChecks.h"

#include <gtest/gtest.h>

using namespace fcr;

TEST(MuseumScene, RoomFacesInwardAndLightsFaceDown)
{
  const SceneMesh room = MakeMuseumRoom(10000, 400);
  const Vector3 centre(0.5 * MuseumLayout::Length, 0.5 * MuseumLayout::Height, 0.5 * MuseumLayout::Depth);
  Index emitting = 0;
  for (Index f = 0; f < room.FaceCount(); ++f)
  {
    const auto& t = room.Mesh.Triangles[f];
    const Vector3 c = (room.Mesh.Points[t[0]] + room.Mesh.Points[t[1]] + room.Mesh.Points[t[2]]) / 3.0;
    const Vector3 n = room.Mesh.DoubleAreaNormal(f);
    if (room.Emission[f][0] > 0.0f)
    {
      ++emitting;
      ASSERT_LT(n[1], 0.0) << "light face " << f;
    }
    else
    {
      ASSERT_GT(n.dot(centre - c), 0.0) << "wall face " << f << " of " << room.PartNames[room.PartIds[f]];
    }
  }
  EXPECT_NEAR(room.FaceCount(), 10400, 0.05 * 10400);
  EXPECT_GE(emitting, 6);
}

TEST(MuseumScene, StoneFloorStaysWithinMillimetres)
{
  double low = 1.0, high = -1.0;
  for (int i = 0; i <= 1200; ++i)
  {
    for (int j = 0; j <= 800; j += 7)
    {
      const double h = StoneFloorHeight(0.01 * i, 0.01 * j);
      low = std::min(low, h);
      high = std::max(high, h);
    }
  }
  EXPECT_GT(low, -0.014);
  EXPECT_LT(low, -0.006); // the joints are there
  EXPECT_LT(high, 0.004);
  SceneMesh floor;
  AddStoneFloor(floor, 50000);
  EXPECT_NEAR(floor.FaceCount(), 50000, 0.01 * 50000);
  for (Index f = 0; f < floor.FaceCount(); ++f)
  {
    const Vector3 n = floor.Mesh.DoubleAreaNormal(f).normalized();
    ASSERT_GT(n[1], 0.9);
  }
}

TEST(CornellBoxScene, PublishedQuadsAsTheConversionScriptGrids)
{
  const SceneMesh box = MakeCornellBox();
  EXPECT_EQ(box.FaceCount(), 9470); // Data/cornell_box.vtp
  ASSERT_EQ(box.PartNames.size(), 16u);
  EXPECT_EQ(box.PartNames[0], "light");
  Index lightFaces = 0;
  for (Index f = 0; f < box.FaceCount(); ++f)
  {
    if (box.PartIds[f] == 0)
    {
      ++lightFaces;
      const auto& t = box.Mesh.Triangles[f];
      EXPECT_NEAR(box.Mesh.Points[t[0]][1], 548.3, 1e-9);
      EXPECT_LT(box.Mesh.DoubleAreaNormal(f)[1], 0.0);
      EXPECT_FLOAT_EQ(box.Emission[f][0], 53.41f);
    }
  }
  EXPECT_GT(lightFaces, 0);
}
