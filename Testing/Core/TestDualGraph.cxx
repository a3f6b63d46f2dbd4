#include "DualGraph.h"
#include "MeshFixtures.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fcr;

TEST(DualGraph, GridHasOneEdgePerInteriorMeshEdge)
{
  // n x n squares: interior mesh edges are 2 n (n - 1) grid edges plus n^2 diagonals.
  const int n = 5;
  const DualGraph graph = DualGraph::Build(fixtures::Grid(n, 5.0));
  EXPECT_EQ(graph.Edges.size(), static_cast<std::size_t>(2 * n * (n - 1) + n * n));
  double diagonals = 0.0;
  for (const DualEdge& e : graph.Edges)
  {
    EXPECT_LT(e.FaceA, e.FaceB);
    diagonals += std::abs(e.Length - std::sqrt(2.0)) < 1e-12 ? 1 : 0;
  }
  EXPECT_EQ(diagonals, n * n);
  EXPECT_EQ(graph.Stats.RefusedFaces, 0);
}

TEST(DualGraph, ClosedCubeHasThreeEdgesPerFace)
{
  const TriangleMesh cube = fixtures::Cube(3);
  const DualGraph graph = DualGraph::Build(cube);
  EXPECT_EQ(graph.Edges.size(), 3 * cube.Triangles.size() / 2);
}

TEST(DualGraph, FlippedFaceIsReattached)
{
  TriangleMesh grid = fixtures::Grid(4);
  std::swap(grid.Triangles[11][1], grid.Triangles[11][2]); // an interior face against its neighbours
  const DualGraph graph = DualGraph::Build(grid);
  EXPECT_EQ(graph.Stats.RefusedFaces, 1);
  EXPECT_EQ(graph.Stats.ReattachedFaces, 1);
  EXPECT_EQ(graph.Stats.IgnoredNonManifoldIncidences, 0);
  // All three of its edges are interior, so it keeps all three neighbours.
  int degree = 0;
  for (const DualEdge& e : graph.Edges)
  {
    degree += (e.FaceA == 11 || e.FaceB == 11) ? 1 : 0;
  }
  EXPECT_EQ(degree, 3);
  EXPECT_EQ(graph.Edges.size(), DualGraph::Build(fixtures::Grid(4)).Edges.size());
}

TEST(DualGraph, NonManifoldEdgeAndRepeatedVertexAreCounted)
{
  TriangleMesh mesh;
  mesh.Points = { Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, -1, 0), Vector3(0, 0, 1) };
  mesh.Triangles = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 }, { 2, 2, 4 } }; // three faces on edge 0-1
  const DualGraph graph = DualGraph::Build(mesh);
  EXPECT_EQ(graph.Stats.RepeatedVertexFaces, 1);
  EXPECT_EQ(graph.Stats.RefusedFaces, 1);
  EXPECT_EQ(graph.Stats.IgnoredNonManifoldIncidences, 1);
  EXPECT_EQ(graph.Edges.size(), 1u);
}
