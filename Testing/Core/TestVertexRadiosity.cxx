#include "VertexRadiosity.h"

#include "MeshFixtures.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

using fcr::Index;
using fcr::TriangleMesh;
using fcr::Vector3;

namespace
{
/// The unit cube, two triangles per side, normals outwards; side s is faces 2s and 2s + 1.
TriangleMesh UnitCube()
{
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i)
  {
    mesh.Points.push_back(Vector3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  }
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
    { 1, 3, 7, 5 } };
  for (const auto& q : quads)
  {
    mesh.Triangles.push_back({ q[0], q[1], q[2] });
    mesh.Triangles.push_back({ q[0], q[2], q[3] });
  }
  return mesh;
}

Vector3 Ramp(const Vector3& x)
{
  return Vector3(1.0 + 0.5 * x[0] - 0.25 * x[1], 2.0 + 0.1 * x[1], 3.0 - 0.2 * x[0]);
}

Vector3 Centroid(const TriangleMesh& mesh, Index f)
{
  const auto& t = mesh.Triangles[f];
  return (mesh.Points[t[0]] + mesh.Points[t[1]] + mesh.Points[t[2]]) / 3.0;
}
}

TEST(VertexRadiosity, CubeWithSixColoursSplitsEveryCornerThreeWays)
{
  const TriangleMesh cube = UnitCube();
  std::vector<Vector3> radiosity;
  std::vector<std::int64_t> material;
  for (int s = 0; s < 6; ++s)
  {
    for (int k = 0; k < 2; ++k)
    {
      radiosity.push_back(Vector3(s, 10.0 * s + 1, 0.5 * s));
      material.push_back(s);
    }
  }
  // By creases alone (90 degrees > 30) and by materials alone (no crease splits at 180).
  for (double featureAngle : { 30.0, 180.0 })
  {
    fcr::VertexRadiositySettings settings;
    settings.FeatureAngleDegrees = featureAngle;
    for (auto weighting : { fcr::VertexWeighting::Angle, fcr::VertexWeighting::Area })
    {
      settings.Weighting = weighting;
      const auto r = fcr::ComputeVertexRadiosity(cube, radiosity, featureAngle < 90 ? std::vector<std::int64_t>() : material, settings);
      ASSERT_EQ(r.Radiosity.size(), 24u);
      EXPECT_EQ(r.SplitPoints, 16);
      std::map<Index, std::set<Index>> pointsOfInput;
      for (Index f = 0; f < cube.FaceCount(); ++f)
      {
        for (int k = 0; k < 3; ++k)
        {
          const Index p = r.Triangles[f][k];
          EXPECT_EQ(r.PointSource[p], cube.Triangles[f][k]);
          EXPECT_EQ(r.Radiosity[p], radiosity[f]) << "exactly the side's value, face " << f;
          pointsOfInput[cube.Triangles[f][k]].insert(p);
        }
      }
      for (const auto& [input, outputs] : pointsOfInput)
      {
        EXPECT_EQ(outputs.size(), 3u) << "corner " << input;
      }
    }
  }
}

TEST(VertexRadiosity, SameMaterialCubeSmoothedOnlyWhenTheFeatureAngleAllows)
{
  const TriangleMesh cube = UnitCube();
  std::vector<Vector3> radiosity(12, Vector3(1, 2, 3));
  fcr::VertexRadiositySettings settings;
  settings.FeatureAngleDegrees = 91.0;
  const auto joined = fcr::ComputeVertexRadiosity(cube, radiosity, {}, settings);
  EXPECT_EQ(joined.Radiosity.size(), 8u);
  EXPECT_EQ(joined.SplitPoints, 0);
  settings.FeatureAngleDegrees = 89.0;
  EXPECT_EQ(fcr::ComputeVertexRadiosity(cube, radiosity, {}, settings).Radiosity.size(), 24u);
}

TEST(VertexRadiosity, FlatGridReproducesALinearRampInTheInterior)
{
  const int n = 8;
  const TriangleMesh grid = fcr::fixtures::Grid(n, n); // unit squares: exact integer coordinates
  std::vector<Vector3> radiosity;
  for (Index f = 0; f < grid.FaceCount(); ++f)
  {
    radiosity.push_back(Ramp(Centroid(grid, f)));
  }
  for (auto weighting : { fcr::VertexWeighting::Angle, fcr::VertexWeighting::Area })
  {
    fcr::VertexRadiositySettings settings;
    settings.Weighting = weighting;
    const auto r = fcr::ComputeVertexRadiosity(grid, radiosity, {}, settings);
    ASSERT_EQ(r.Radiosity.size(), grid.Points.size()) << "a flat grid is not split";
    double worst = 0.0;
    int interior = 0;
    for (Index p = 0; p < static_cast<Index>(grid.Points.size()); ++p)
    {
      const Vector3& x = grid.Points[p];
      if (x[0] > 0 && x[0] < n && x[1] > 0 && x[1] < n)
      {
        worst = std::max(worst, (r.Radiosity[p] - Ramp(x)).cwiseAbs().maxCoeff());
        ++interior;
      }
    }
    EXPECT_EQ(interior, (n - 1) * (n - 1));
    EXPECT_LT(worst, 1e-12);
    std::cout << "linear ramp, " << (weighting == fcr::VertexWeighting::Angle ? "angle" : "area")
              << " weights: worst interior error " << worst << "\n";
  }
}

TEST(VertexRadiosity, AngleWeightsAtAVertex)
{
  // Two faces at the origin: corner angles 90 and 45 degrees.
  TriangleMesh mesh;
  mesh.Points = { Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(-1, 1, 0) };
  mesh.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  const std::vector<Vector3> b = { Vector3(3, 3, 3), Vector3(0, 0, 0) };
  fcr::VertexRadiositySettings settings;
  const auto angle = fcr::ComputeVertexRadiosity(mesh, b, {}, settings);
  EXPECT_NEAR(angle.Radiosity[0][0], 3.0 * 90.0 / 135.0, 1e-12);
  settings.Weighting = fcr::VertexWeighting::Area;
  const auto area = fcr::ComputeVertexRadiosity(mesh, b, {}, settings);
  EXPECT_NEAR(area.Radiosity[0][0], 1.5, 1e-12); // equal areas
}

TEST(VertexRadiosity, BoundaryNonManifoldAndFlippedEdgesSeparate)
{
  // Three coplanar faces on the edge 0-1 (non-manifold): no one joins across it.
  TriangleMesh fan;
  fan.Points = { Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0.5, 1, 0), Vector3(0.5, -1, 0), Vector3(0.5, 2, 0) };
  fan.Triangles = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } };
  const std::vector<Vector3> b = { Vector3(1, 1, 1), Vector3(2, 2, 2), Vector3(3, 3, 3) };
  const auto r = fcr::ComputeVertexRadiosity(fan, b, {}, {});
  EXPECT_EQ(r.Radiosity.size(), 5u + 4u); // points 0 and 1 in three groups each
  // Two coplanar faces wound against each other share nothing.
  TriangleMesh flipped;
  flipped.Points = { Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0.5, 1, 0), Vector3(0.5, -1, 0) };
  flipped.Triangles = { { 0, 1, 2 }, { 0, 1, 3 } };
  EXPECT_EQ(fcr::ComputeVertexRadiosity(flipped, { Vector3::Ones(), Vector3::Zero() }, {}, {}).Radiosity.size(), 6u);
  // An unused point keeps its id and gets zero.
  TriangleMesh lonely = flipped;
  lonely.Points.push_back(Vector3(5, 5, 5));
  lonely.Triangles = { { 0, 1, 2 } };
  const auto l = fcr::ComputeVertexRadiosity(lonely, { Vector3::Ones() }, {}, {});
  EXPECT_EQ(l.Radiosity.size(), 5u);
  EXPECT_EQ(l.Radiosity[4], Vector3::Zero());
  EXPECT_EQ(l.PointFace[4], -1);
}

TEST(VertexRadiosity, ExposureIsThe99thPercentileOfNonEmittingLuminance)
{
  std::vector<Vector3> values;
  std::vector<char> emitting;
  for (int i = 1; i <= 200; ++i)
  {
    values.push_back(Vector3::Constant(i)); // luminance i
    emitting.push_back(0);
  }
  values.push_back(Vector3::Constant(1e6));
  emitting.push_back(1);
  // 99% of 200 is 198: the 198th smallest value.
  EXPECT_DOUBLE_EQ(fcr::AutomaticExposure(values, emitting), 1.0 / 198.0);
  // All marked: every value counts, 99% of 201 is 198.99, the 199th smallest.
  EXPECT_DOUBLE_EQ(fcr::AutomaticExposure(values, std::vector<char>(values.size(), 1)), 1.0 / 199.0);
  EXPECT_DOUBLE_EQ(fcr::AutomaticExposure({ Vector3::Zero() }, {}), 1.0);
  EXPECT_DOUBLE_EQ(fcr::AutomaticExposure({}, {}), 1.0);
}

TEST(VertexRadiosity, DisplayColourClampsAndEncodes)
{
  using fcr::GammaMode;
  EXPECT_EQ(fcr::DisplayColour(Vector3(2, -1, 0.5), 1.0, GammaMode::SRGB), (std::array<std::uint8_t, 3>{ 255, 0, 188 }));
  EXPECT_EQ(fcr::DisplayColour(Vector3(0.5, 0.5, 0.5), 0.5, GammaMode::Power, 1.0)[0], 64);
  EXPECT_EQ(fcr::DisplayColour(Vector3(0.25, 0, 0), 1.0, GammaMode::Power, 2.0)[0], 128);
  EXPECT_EQ(fcr::DisplayColour(Vector3(0.001, 0, 0), 1.0, GammaMode::SRGB)[0], 3); // linear toe: 12.92 * 0.001
}
