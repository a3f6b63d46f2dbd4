#include "FaceClusterBuilder.h"
#include "MeshFixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace fcr;

namespace
{
FaceClusterTree BuildTree(const TriangleMesh& mesh, FaceClusterBuildReport* reportOut = nullptr)
{
  const FaceClusterCost cost{ FaceClusterWeights() };
  FaceClusterBuilder builder(cost);
  FaceClusterTree tree;
  FaceClusterBuildReport report;
  EXPECT_TRUE(builder.Build(mesh, tree, report));
  if (reportOut)
  {
    *reportOut = report;
  }
  return tree;
}
} // namespace

TEST(FaceClusterBuilder, CubeSidesAreTheSixClustersOfTheCut)
{
  // A merge across a cube edge costs at least the orientation error of a right-angle fold,
  // (1 - cos 45)^2 = 0.086, more than the shape and balance terms of any in-plane merge can
  // (0.025): the cut with six clusters must be the six sides.
  const TriangleMesh cube = fixtures::Cube(8);
  const FaceClusterTree tree = BuildTree(cube);
  ASSERT_EQ(tree.Validate(), "");
  const std::vector<Index> cut = tree.Cut(6);
  ASSERT_EQ(cut.size(), 6u);
  for (const Index node : cut)
  {
    EXPECT_EQ(tree.FaceEnd[node] - tree.FaceBegin[node], 2 * 8 * 8);
    const Vector3 normal = cube.DoubleAreaNormal(tree.FaceOrder[tree.FaceBegin[node]]).normalized();
    for (Index i = tree.FaceBegin[node]; i < tree.FaceEnd[node]; ++i)
    {
      EXPECT_NEAR(cube.DoubleAreaNormal(tree.FaceOrder[i]).normalized().dot(normal), 1.0, 1e-12);
    }
    EXPECT_NEAR(tree.Area[node], 1.0, 1e-12);
    EXPECT_TRUE(tree.NormalSum[node].isApprox(normal, 1e-12));
    EXPECT_NEAR(tree.Normal(node).dot(normal), 1.0, 1e-9);
  }
  // The root of a closed surface: S = 0 (divergence theorem), area 6.
  ASSERT_EQ(tree.Roots.size(), 1u);
  EXPECT_NEAR(tree.NormalSum[tree.Roots[0]].norm(), 0.0, 1e-12);
  EXPECT_NEAR(tree.Area[tree.Roots[0]], 6.0, 1e-12);
  EXPECT_TRUE(tree.Centroid[tree.Roots[0]].isApprox(Vector3(0.5, 0.5, 0.5), 1e-12));
}

TEST(FaceClusterBuilder, EveryBoxContainsItsFaces)
{
  TriangleMesh mesh = fixtures::Cube(6);
  // Bend it out of shape so boxes are not axis aligned.
  for (Vector3& p : mesh.Points)
  {
    p = Vector3(p.x() + 0.3 * p.y() * p.z(), p.y() + 0.2 * std::sin(3 * p.x()), p.z() * (1 + 0.5 * p.x()));
  }
  const FaceClusterTree tree = BuildTree(mesh);
  ASSERT_EQ(tree.Validate(), "");
  Index checked = 0;
  for (Index node = 0; node < tree.NodeCount(); ++node)
  {
    for (Index i = tree.FaceBegin[node]; i < tree.FaceEnd[node]; ++i)
    {
      for (const Index v : mesh.Triangles[tree.FaceOrder[i]])
      {
        ASSERT_TRUE(tree.Box[node].Contains(mesh.Points[v], 1e-12)) << "node " << node;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 3 * mesh.FaceCount() * 8); // every face checked at many levels
}

TEST(FaceClusterBuilder, DisconnectedPiecesMakeAForest)
{
  TriangleMesh mesh = fixtures::Grid(3);
  fixtures::Append(mesh, fixtures::Cube(2), Vector3(5, 0, 0));
  fixtures::Append(mesh, fixtures::Grid(1), Vector3(0, 5, 0));
  FaceClusterBuildReport report;
  const FaceClusterTree tree = BuildTree(mesh, &report);
  ASSERT_EQ(tree.Validate(), "");
  EXPECT_EQ(tree.Roots.size(), 3u);
  EXPECT_EQ(report.Roots, 3);
  EXPECT_EQ(tree.NodeCount(), 2 * mesh.FaceCount() - 3);
  std::set<Index> sizes;
  for (const Index root : tree.Roots)
  {
    sizes.insert(tree.FaceEnd[root] - tree.FaceBegin[root]);
  }
  EXPECT_EQ(sizes, (std::set<Index>{ 2, 18, 48 }));
  // Asking for fewer clusters than pieces gives the roots.
  EXPECT_EQ(tree.Cut(1).size(), 3u);
}

TEST(FaceClusterBuilder, CutsHaveTheRequestedSizeAndPartitionTheFaces)
{
  const TriangleMesh mesh = fixtures::Cube(5);
  const FaceClusterTree tree = BuildTree(mesh);
  for (const Index count : { Index(1), Index(7), Index(50), mesh.FaceCount(), mesh.FaceCount() + 10 })
  {
    const std::vector<Index> cut = tree.Cut(count);
    EXPECT_EQ(static_cast<Index>(cut.size()), std::min(count, mesh.FaceCount()));
    const std::vector<Index> ids = tree.ClusterIdsAtCut(count);
    std::set<Index> distinct(ids.begin(), ids.end());
    EXPECT_EQ(distinct.size(), cut.size());
    EXPECT_EQ(*distinct.begin(), 0);
    EXPECT_EQ(*distinct.rbegin(), static_cast<Index>(cut.size()) - 1);
  }
}

TEST(FaceClusterBuilder, FlippedFaceAndDegenerateFacesDoNotBreakTheTree)
{
  TriangleMesh mesh = fixtures::Grid(10);
  std::swap(mesh.Triangles[57][1], mesh.Triangles[57][2]);
  mesh.Triangles.push_back({ 0, 0, 1 });       // repeated vertex
  mesh.Points.emplace_back(2.0, 0.0, 0.0);
  mesh.Points.emplace_back(3.0, 0.0, 0.0);
  mesh.Triangles.push_back({ 1, Index(mesh.Points.size() - 2), Index(mesh.Points.size() - 1) }); // collinear
  FaceClusterBuildReport report;
  const FaceClusterTree tree = BuildTree(mesh, &report);
  ASSERT_EQ(tree.Validate(), "");
  EXPECT_EQ(report.ZeroAreaFaces, 2);
  EXPECT_EQ(report.Graph.RefusedFaces, 1);
  EXPECT_EQ(report.Graph.ReattachedFaces, 1);
  EXPECT_EQ(report.Graph.RepeatedVertexFaces, 1);
  // The grid (with its flipped face) is one tree; the repeated-vertex face is alone, and the
  // collinear face touches the grid at a vertex only, so it is alone too.
  EXPECT_EQ(tree.Roots.size(), 3u);
  EXPECT_NEAR(tree.Area[tree.Roots.back()], 1.0, 1e-12); // the grid's root was made last
}

namespace
{
struct Depths
{
  double Mean;
  Index Deepest;
};
Depths LeafDepths(const FaceClusterTree& tree)
{
  Index deepest = 0;
  double total = 0.0;
  for (Index f = 0; f < tree.FaceCount; ++f)
  {
    Index depth = 0;
    for (Index node = f; tree.Parent[node] >= 0; node = tree.Parent[node])
    {
      ++depth;
    }
    deepest = std::max(deepest, depth);
    total += double(depth);
  }
  return { total / double(tree.FaceCount), deepest };
}
} // namespace

TEST(FaceClusterBuilder, FlatGridGivesAShallowTree)
{
  // 20k faces on a plane, where only shape, balance and size decide. A balanced tree has depth
  // log2(20000) = 14.3. Measured: mean 14.4, deepest 16; without the balance and size terms the
  // tree was a chain of mean leaf depth 233, and with balance above size, 122.
  const FaceClusterTree tree = BuildTree(fixtures::Grid(100));
  const Depths depths = LeafDepths(tree);
  const double log2k = std::log2(double(tree.FaceCount));
  EXPECT_LE(depths.Mean, 1.5 * log2k) << "mean leaf depth";
  EXPECT_LE(double(depths.Deepest), 2.5 * log2k) << "deepest leaf";
}

TEST(FaceClusterBuilder, CurvedSurfaceGivesAShallowTree)
{
  // 20k faces with curvature everywhere. Measured: mean 17.1, deepest 25 (log2 k = 14.3). With
  // too strong a balance term small leftovers got stranded and were absorbed one at a time by
  // big clusters (mean depth 156 at 320k faces); with a linear size term the depth grew with
  // the face count (140 at 3M).
  const FaceClusterTree tree = BuildTree(fixtures::BumpyTorus(50));
  ASSERT_EQ(tree.Roots.size(), 1u);
  const Depths depths = LeafDepths(tree);
  const double log2k = std::log2(double(tree.FaceCount));
  EXPECT_LE(depths.Mean, 1.8 * log2k) << "mean leaf depth";
  EXPECT_LE(double(depths.Deepest), 3.0 * log2k) << "deepest leaf";
}

TEST(FaceClusterBuilder, DeterministicAndChecksummed)
{
  const TriangleMesh mesh = fixtures::Cube(7);
  const FaceClusterTree a = BuildTree(mesh);
  const FaceClusterTree b = BuildTree(mesh);
  EXPECT_EQ(a.Parent, b.Parent);
  EXPECT_EQ(a.FaceOrder, b.FaceOrder);
  EXPECT_EQ(a.MergeCost, b.MergeCost);
  EXPECT_EQ(a.MeshChecksum, MeshChecksum(mesh));
  TriangleMesh moved = mesh;
  moved.Points[3].x() += 1e-9;
  EXPECT_NE(MeshChecksum(moved), a.MeshChecksum);
}

TEST(FaceClusterBuilder, SameTreeForAnyThreadCount)
{
  const TriangleMesh mesh = fixtures::BumpyTorus(120); // 28,800 faces: several chunks
  const FaceClusterCost cost{ FaceClusterWeights() };
  FaceClusterTree trees[3];
  const unsigned threads[3] = { 1, 2, 3 };
  for (int i = 0; i < 3; ++i)
  {
    FaceClusterBuilder builder(cost);
    builder.SetThreadCount(threads[i]);
    FaceClusterBuildReport report;
    ASSERT_TRUE(builder.Build(mesh, trees[i], report));
  }
  for (int i = 1; i < 3; ++i)
  {
    EXPECT_EQ(trees[i].Parent, trees[0].Parent);
    EXPECT_EQ(trees[i].FaceOrder, trees[0].FaceOrder);
    EXPECT_EQ(trees[i].MergeCost, trees[0].MergeCost);
    EXPECT_EQ(trees[i].Area, trees[0].Area);
  }
}

TEST(FaceClusterBuilder, ObserverCanAbort)
{
  const FaceClusterCost cost{ FaceClusterWeights() };
  FaceClusterBuilder builder(cost);
  int calls = 0;
  builder.SetProgressObserver([&calls](double) { return ++calls < 2; });
  // The first call comes after the dual graph, the second after 16384 merges.
  FaceClusterTree tree;
  FaceClusterBuildReport report;
  EXPECT_FALSE(builder.Build(fixtures::Grid(100), tree, report));
  EXPECT_EQ(tree.NodeCount(), 0);
  EXPECT_EQ(calls, 2);
}

TEST(FaceClusterBuilder, EmptyMesh)
{
  FaceClusterTree tree;
  FaceClusterBuildReport report;
  const FaceClusterCost cost{ FaceClusterWeights() };
  EXPECT_TRUE(FaceClusterBuilder(cost).Build(TriangleMesh(), tree, report));
  EXPECT_EQ(tree.NodeCount(), 0);
  EXPECT_EQ(tree.Validate(), "");
}
