#include "RefinedVertexRadiosity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>

using fcr::Index;
using fcr::RefinedPiece;
using fcr::TriangleMesh;
using fcr::Vector3;
using Barycentric = std::array<std::array<float, 3>, 3>;

namespace
{
/// Two triangles sharing the edge from point 1 to point 2; `fold` lifts point 3 out of the plane.
TriangleMesh TwoTriangles(double fold)
{
  TriangleMesh mesh;
  mesh.Points = { Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(1, 1, fold) };
  mesh.Triangles = { { 0, 1, 2 }, { 2, 1, 3 } };
  return mesh;
}

/// The 4^depth regular pieces of a face (the solver's split order), each valued by `value`.
void AddPieces(Index face, const Barycentric& corners, int depth, Vector3 (*value)(const Barycentric&),
  std::vector<RefinedPiece>& pieces)
{
  if (depth == 0)
  {
    pieces.push_back({ face, corners, value(corners) });
    return;
  }
  auto mid = [](const std::array<float, 3>& a, const std::array<float, 3>& b) {
    return std::array<float, 3>{ 0.5f * (a[0] + b[0]), 0.5f * (a[1] + b[1]), 0.5f * (a[2] + b[2]) };
  };
  const auto ab = mid(corners[0], corners[1]), bc = mid(corners[1], corners[2]), ca = mid(corners[2], corners[0]);
  for (const Barycentric& child : { Barycentric{ corners[0], ab, ca }, Barycentric{ ab, corners[1], bc },
         Barycentric{ ca, bc, corners[2] }, Barycentric{ ab, bc, ca } })
  {
    AddPieces(face, child, depth - 1, value, pieces);
  }
}

const Barycentric WholeFace{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };

Vector3 Grey(const Barycentric&)
{
  return Vector3(2.0, 2.0, 2.0);
}

/// Each piece valued by how far its centre is from corner 0 (a gradient across the face).
Vector3 Gradient(const Barycentric& c)
{
  const double far = 1.0 - (c[0][0] + c[1][0] + c[2][0]) / 3.0;
  return Vector3(far, 2.0 * far, 3.0 * far);
}

fcr::VertexRadiosityResult Coarse(const TriangleMesh& mesh, std::vector<Vector3> faceValues)
{
  return fcr::ComputeVertexRadiosity(mesh, faceValues, {}, fcr::VertexRadiositySettings());
}

/// How many triangles use each undirected edge of the output.
std::map<std::pair<Index, Index>, int> EdgeUse(const fcr::RefinedMesh& refined)
{
  std::map<std::pair<Index, Index>, int> use;
  for (const auto& t : refined.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++use[{ std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) }];
    }
  }
  return use;
}

double Area(const fcr::RefinedMesh& refined, const fcr::Triangle& t)
{
  return 0.5 * (refined.Points[t[1]] - refined.Points[t[0]]).cross(refined.Points[t[2]] - refined.Points[t[0]]).norm();
}
}

TEST(RefinedVertexRadiosity, WithoutPiecesTheCoarseMeshIsReturned)
{
  const TriangleMesh mesh = TwoTriangles(0.0);
  const auto coarse = Coarse(mesh, { Vector3(1, 1, 1), Vector3(3, 3, 3) });
  const fcr::RefinedMesh refined = fcr::BuildRefinedMesh(mesh, coarse, {}, fcr::VertexRadiositySettings());
  EXPECT_EQ(refined.Triangles, coarse.Triangles);
  EXPECT_EQ(refined.Points.size(), coarse.PointSource.size());
  EXPECT_EQ(refined.Radiosity, coarse.Radiosity);
  EXPECT_EQ(refined.TrianglePiece, (std::vector<Index>{ -1, -1 }));
}

TEST(RefinedVertexRadiosity, AFinerFaceSplitsItsFlatNeighbourWithoutTJunctions)
{
  const TriangleMesh mesh = TwoTriangles(0.0);
  std::vector<RefinedPiece> pieces;
  AddPieces(0, WholeFace, 2, Gradient, pieces); // 16 pieces: 3 new points on the shared edge
  const auto coarse = Coarse(mesh, { Vector3(1, 2, 3), Vector3(1, 2, 3) });
  const fcr::RefinedMesh refined = fcr::BuildRefinedMesh(mesh, coarse, pieces, fcr::VertexRadiositySettings());
  // Face 1 becomes a fan of 4 triangles from its corner 3 over the 3 shared points.
  EXPECT_EQ(refined.Triangles.size(), 16u + 4u);
  // 4 coarse points, then the 15 - 3 = 12 new corners of a depth-2 grid.
  EXPECT_EQ(refined.Points.size(), 4u + 12u);
  // Watertight: every edge is used twice, except the square's 4 sides, cut into 4 + 4 + 1 + 1.
  int boundary = 0;
  for (const auto& [edge, count] : EdgeUse(refined))
  {
    EXPECT_LE(count, 2);
    boundary += count == 1;
  }
  EXPECT_EQ(boundary, 4 + 4 + 1 + 1);
  double area = 0.0;
  for (const auto& t : refined.Triangles)
  {
    area += Area(refined, t);
  }
  EXPECT_NEAR(area, 1.0, 1e-12);
  // The shared edge's middle point averages the pieces around it in face 0 only (face 1 has
  // no pieces): pieces of face 0 touching barycentric (0, 0.5, 0.5).
  Index middle = -1;
  for (std::size_t p = 0; p < refined.Points.size(); ++p)
  {
    if ((refined.Points[p] - Vector3(0.5, 0.5, 0.0)).norm() < 1e-12)
    {
      middle = static_cast<Index>(p);
    }
  }
  ASSERT_GE(middle, 4);
  EXPECT_GT(refined.Radiosity[middle][0], 0.6);
  EXPECT_LT(refined.Radiosity[middle][0], 1.0);
  EXPECT_NEAR(refined.Radiosity[middle][1], 2.0 * refined.Radiosity[middle][0], 1e-12);
}

TEST(RefinedVertexRadiosity, MixedDepthsInsideAFaceLeaveNoTJunctions)
{
  const TriangleMesh mesh = TwoTriangles(0.0);
  std::vector<RefinedPiece> pieces;
  // Depth 1, with the corner-0 piece split twice more.
  std::vector<RefinedPiece> first;
  AddPieces(0, WholeFace, 1, Grey, first);
  AddPieces(0, first[0].Barycentric, 2, Grey, pieces);
  pieces.insert(pieces.end(), first.begin() + 1, first.end());
  AddPieces(1, WholeFace, 1, Grey, pieces);
  const auto coarse = Coarse(mesh, { Vector3(2, 2, 2), Vector3(2, 2, 2) });
  const fcr::RefinedMesh refined = fcr::BuildRefinedMesh(mesh, coarse, pieces, fcr::VertexRadiositySettings());
  int boundary = 0;
  double area = 0.0;
  for (const auto& [edge, count] : EdgeUse(refined))
  {
    EXPECT_LE(count, 2);
    boundary += count == 1;
  }
  for (const auto& t : refined.Triangles)
  {
    const double a = Area(refined, t);
    EXPECT_GT(a, 1e-6) << "no degenerate fan triangles";
    area += a;
  }
  EXPECT_NEAR(area, 1.0, 1e-12);
  // The square's sides: each side of face 0 (both touch corner 0) has 4 segments of the fine
  // corner piece and 1 of a depth-1 piece; face 1's two sides have 2 each.
  EXPECT_EQ(boundary, 5 + 5 + 2 + 2);
  // Constant pieces give constant points, the hanging ones included.
  for (const Vector3& b : refined.Radiosity)
  {
    EXPECT_NEAR(b[0], 2.0, 1e-12);
  }
}

TEST(RefinedVertexRadiosity, ACreaseKeepsPointsApartAndTheCoarseSideLinear)
{
  const TriangleMesh mesh = TwoTriangles(1.0); // folded 45 degrees and more: beyond 30
  std::vector<RefinedPiece> pieces;
  AddPieces(0, WholeFace, 1, Gradient, pieces);
  const auto coarse = Coarse(mesh, { Vector3(1, 2, 3), Vector3(5, 5, 5) });
  ASSERT_GT(coarse.SplitPoints, 0);
  const fcr::RefinedMesh refined = fcr::BuildRefinedMesh(mesh, coarse, pieces, fcr::VertexRadiositySettings());
  // Two points at the shared edge's middle, one per face.
  std::vector<Index> middles;
  for (std::size_t p = 0; p < refined.Points.size(); ++p)
  {
    if ((refined.Points[p] - Vector3(0.5, 0.5, 0.0)).norm() < 1e-12)
    {
      middles.push_back(static_cast<Index>(p));
    }
  }
  ASSERT_EQ(middles.size(), 2u);
  // Face 1's copy lies on its own (unsplit) edge: the mean of that edge's ends, 5.
  const Vector3 a = refined.Radiosity[middles[0]], b = refined.Radiosity[middles[1]];
  EXPECT_TRUE(std::abs(a[0] - 5.0) < 1e-12 || std::abs(b[0] - 5.0) < 1e-12);
  EXPECT_TRUE(std::abs(a[0] - 5.0) > 1.0 || std::abs(b[0] - 5.0) > 1.0);
  EXPECT_EQ(refined.Triangles.size(), 4u + 2u);
}

TEST(RefinedVertexRadiosity, PiecesThatDoNotFitAreRefusedByName)
{
  const TriangleMesh mesh = TwoTriangles(0.0);
  const auto coarse = Coarse(mesh, { Vector3(1, 1, 1), Vector3(1, 1, 1) });
  std::vector<RefinedPiece> pieces;
  AddPieces(0, WholeFace, 1, Grey, pieces);
  std::vector<RefinedPiece> missing(pieces.begin(), pieces.end() - 1);
  EXPECT_THROW(fcr::BuildRefinedMesh(mesh, coarse, missing, {}), std::invalid_argument);
  std::vector<RefinedPiece> elsewhere = pieces;
  elsewhere[0].Face = 7;
  try
  {
    fcr::BuildRefinedMesh(mesh, coarse, elsewhere, {});
    FAIL() << "a piece of face 7 was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("face 7"), std::string::npos) << e.what();
  }
  std::vector<RefinedPiece> outside = pieces;
  outside[1].Barycentric[0] = { 0.7f, 0.7f, 0.0f };
  EXPECT_THROW(fcr::BuildRefinedMesh(mesh, coarse, outside, {}), std::invalid_argument);
}
