#include "FaceClusterBuilder.h"
#include "FaceClusterTreeDecoding.h"
#include "MeshFixtures.h"

#include "../Fuzz/HierarchyFuzzInput.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

using namespace fcr;

namespace
{
/// A built tree laid out as the field arrays store it.
struct Flat
{
  std::vector<std::int64_t> Topology, FaceOrder;
  std::vector<double> Area, NormalSum, Centroid, Box, MergeCost;
  FaceClusterTreeArrays Arrays;

  explicit Flat(const FaceClusterTree& tree)
  {
    for (Index i = 0; i < tree.NodeCount(); ++i)
    {
      this->Topology.insert(this->Topology.end(),
        { tree.Parent[i], tree.FirstChild[i], tree.SecondChild[i], tree.FaceBegin[i], tree.FaceEnd[i] });
      this->Area.push_back(tree.Area[i]);
      this->MergeCost.push_back(tree.MergeCost[i]);
      this->NormalSum.insert(this->NormalSum.end(), tree.NormalSum[i].data(), tree.NormalSum[i].data() + 3);
      this->Centroid.insert(this->Centroid.end(), tree.Centroid[i].data(), tree.Centroid[i].data() + 3);
      const double* box = reinterpret_cast<const double*>(&tree.Box[i]);
      this->Box.insert(this->Box.end(), box, box + BoxComponents);
    }
    this->FaceOrder.assign(tree.FaceOrder.begin(), tree.FaceOrder.end());
    this->Arrays.Version = FaceClusterTree::Version;
    this->Arrays.FaceCount = static_cast<std::uint64_t>(tree.FaceCount);
    this->Arrays.MeshChecksum = tree.MeshChecksum;
  }

  /// The arrays over the current values (call after every edit).
  const FaceClusterTreeArrays& View()
  {
    this->Arrays.Topology = { this->Topology.data(), this->Topology.size() };
    this->Arrays.FaceOrder = { this->FaceOrder.data(), this->FaceOrder.size() };
    this->Arrays.Area = { this->Area.data(), this->Area.size() };
    this->Arrays.NormalSum = { this->NormalSum.data(), this->NormalSum.size() };
    this->Arrays.Centroid = { this->Centroid.data(), this->Centroid.size() };
    this->Arrays.Box = { this->Box.data(), this->Box.size() };
    this->Arrays.MergeCost = { this->MergeCost.data(), this->MergeCost.size() };
    return this->Arrays;
  }
};

FaceClusterTree Built(const TriangleMesh& mesh)
{
  const FaceClusterCost cost{ FaceClusterWeights() };
  FaceClusterTree tree;
  FaceClusterBuildReport report;
  FaceClusterBuilder(cost).Build(mesh, tree, report);
  return tree;
}

std::string Decoded(Flat& flat)
{
  FaceClusterTree tree;
  const std::string problem = DecodeFaceClusterTree(flat.View(), tree);
  EXPECT_EQ(problem.empty(), tree.NodeCount() > 0 || flat.Arrays.FaceCount == 0) << "the tree is emptied on refusal";
  FaceClusterTree solving;
  EXPECT_EQ(DecodeFaceClusterTree(flat.View(), solving, DecodedGeometry::ForSolving), problem)
    << "decoding for solving checks the same arrays in the same way";
  FaceClusterTree viewing;
  EXPECT_EQ(DecodeFaceClusterTree(flat.View(), viewing, DecodedGeometry::ForSolving, std::make_shared<int>(0)), problem)
    << "so does decoding views of them";
  return problem;
}

bool Has(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

class FaceClusterTreeDecoding : public ::testing::Test
{
protected:
  TriangleMesh Mesh = fixtures::Cube(3); // 108 faces, one tree
  FaceClusterTree Tree = Built(Mesh);
  Flat Arrays{ Tree };
};
} // namespace

TEST_F(FaceClusterTreeDecoding, BuiltTreesComeBackIdentical)
{
  FaceClusterTree decoded;
  ASSERT_EQ(DecodeFaceClusterTree(this->Arrays.View(), decoded), "");
  EXPECT_EQ(decoded.Parent, this->Tree.Parent);
  EXPECT_EQ(decoded.FaceOrder, this->Tree.FaceOrder);
  EXPECT_EQ(decoded.Roots, this->Tree.Roots);
  EXPECT_EQ(decoded.Area, this->Tree.Area);
  EXPECT_EQ(CheckFaceClusterTreeMesh(decoded, this->Mesh), "");

  // Meshes with zero-area faces, several pieces and a torus pass the same checks.
  TriangleMesh pieces = fixtures::Grid(4);
  fixtures::Append(pieces, fixtures::BumpyTorus(12), Vector3(3, 0, 0));
  pieces.Triangles.push_back({ 0, 1, 2 }); // collinear: zero area
  pieces.Triangles.push_back({ 3, 3, 7 }); // a repeated vertex
  const FaceClusterTree built = Built(pieces);
  ASSERT_GT(built.Roots.size(), 2u);
  Flat flat(built);
  ASSERT_EQ(DecodeFaceClusterTree(flat.View(), decoded), "");
  EXPECT_EQ(CheckFaceClusterTreeMesh(decoded, pieces), "");
}

TEST_F(FaceClusterTreeDecoding, SizesAndVersionAreNamed)
{
  this->Arrays.Arrays.Version = 1; // the layout of the FNV-1a checksum
  EXPECT_TRUE(Has(Decoded(this->Arrays), "version 1; this build reads version 2"));
  this->Arrays.Arrays.Version = 2;

  this->Arrays.Topology.pop_back();
  EXPECT_TRUE(Has(Decoded(this->Arrays), "FaceClusterHierarchyTopology has"));
  this->Arrays.Topology.resize(this->Arrays.Topology.size() - 4); // one node fewer: truncated
  EXPECT_TRUE(Has(Decoded(this->Arrays), "FaceClusterHierarchyArea has 215 tuples of 1 components, expected 214"));

  Flat flat(this->Tree);
  flat.Box.resize(flat.Box.size() / 2);
  EXPECT_TRUE(Has(Decoded(flat), "FaceClusterHierarchyBox has"));

  flat = Flat(this->Tree);
  flat.Arrays.FaceCount = std::numeric_limits<std::uint64_t>::max(); // no overflow on absurd counts
  EXPECT_TRUE(Has(Decoded(flat), "215 nodes (FaceClusterHierarchyTopology) for 18446744073709551615 faces"));
  flat.Arrays.FaceCount = 10;
  EXPECT_TRUE(Has(Decoded(flat), "215 nodes (FaceClusterHierarchyTopology) for 10 faces"));
}

TEST_F(FaceClusterTreeDecoding, EditedStructureIsRefused)
{
  this->Arrays.Topology[5 * 3 + 0] = 1; // leaf 3's parent below it
  EXPECT_TRUE(Has(Decoded(this->Arrays), "node 3 has an invalid parent 1"));

  Flat flat(this->Tree);
  flat.Topology[5 * 200 + 3] = -7; // a face range starting before the first face
  EXPECT_TRUE(Has(Decoded(flat), "node 200 has an invalid face range"));

  flat = Flat(this->Tree);
  std::swap(flat.FaceOrder[0], flat.FaceOrder[50]);
  EXPECT_TRUE(Has(Decoded(flat), "is not face"));
}

TEST_F(FaceClusterTreeDecoding, EditedGeometryIsRefusedWithACount)
{
  this->Arrays.Area[150] *= 1.5;
  EXPECT_TRUE(Has(Decoded(this->Arrays), "2 of 215 nodes have an area that is not the sum of their children's"))
    << "the node and its parent";

  Flat flat(this->Tree);
  flat.Centroid[3 * 120 + 1] = std::nan("");
  flat.Box[15 * 7 + 12] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(Has(Decoded(flat), "2 of 215 nodes have a NaN or infinite value"));

  flat = Flat(this->Tree);
  flat.Area[4] = -flat.Area[4];
  EXPECT_TRUE(Has(Decoded(flat), "1 of 215 nodes have a negative area"));

  flat = Flat(this->Tree);
  flat.Box[15 * 130 + 3] += 0.5; // an axis no longer unit length
  EXPECT_TRUE(Has(Decoded(flat), "1 of 215 nodes have box axes that are not orthonormal"));

  flat = Flat(this->Tree);
  flat.Box[15 * 214 + 12] *= 0.5; // the root's box shrunk
  EXPECT_TRUE(Has(Decoded(flat), "1 of 215 nodes have a box that does not contain their children's"));

  flat = Flat(this->Tree);
  flat.NormalSum[3 * 180 + 2] += 1.0;
  EXPECT_TRUE(Has(Decoded(flat), "nodes have a normal sum that is not the sum of their children's"));

  flat = Flat(this->Tree);
  flat.Centroid[3 * 190] += 0.25;
  EXPECT_TRUE(Has(Decoded(flat), "nodes have a centroid that is not their children's"));
}

TEST_F(FaceClusterTreeDecoding, ForSolvingKeepsWhatTheSolverReads)
{
  FaceClusterTree decoded;
  ASSERT_EQ(DecodeFaceClusterTree(this->Arrays.View(), decoded, DecodedGeometry::ForSolving), "");
  EXPECT_TRUE(decoded.Box.empty());
  EXPECT_TRUE(decoded.MergeCost.empty());
  EXPECT_EQ(decoded.Validate(), "");
  for (const auto& [kept, built] : { std::pair(&decoded.Parent, &this->Tree.Parent),
         std::pair(&decoded.FirstChild, &this->Tree.FirstChild), std::pair(&decoded.SecondChild, &this->Tree.SecondChild),
         std::pair(&decoded.FaceBegin, &this->Tree.FaceBegin), std::pair(&decoded.FaceEnd, &this->Tree.FaceEnd),
         std::pair(&decoded.FaceOrder, &this->Tree.FaceOrder) })
  {
    EXPECT_EQ(*kept, *built);
  }
  EXPECT_EQ(decoded.Roots, this->Tree.Roots);
  EXPECT_EQ(decoded.Area, this->Tree.Area);
  EXPECT_EQ(decoded.NormalSum, this->Tree.NormalSum);
  EXPECT_EQ(decoded.Centroid, this->Tree.Centroid);
  EXPECT_EQ(CheckFaceClusterTreeMesh(decoded, this->Mesh, BoxesOf(this->Arrays.View())), "");

  // The leaves' boxes are still checked against the mesh, from the arrays.
  FaceClusterTree edited = this->Tree;
  edited.Box[9].HalfExtents *= 0.5;
  Flat flat(edited);
  ASSERT_EQ(DecodeFaceClusterTree(flat.View(), decoded, DecodedGeometry::ForSolving), "");
  EXPECT_TRUE(Has(CheckFaceClusterTreeMesh(decoded, this->Mesh, BoxesOf(flat.View())), "1 of 108 leaves do not match"));
}

TEST_F(FaceClusterTreeDecoding, ForSolvingWithAnOwnerViewsTheArrays)
{
  // With an owner of the arrays' memory, nothing is copied: the tree's arrays point into the
  // field arrays (the topology a strided column of its table) and keep the owner alive.
  const auto owner = std::make_shared<int>(0);
  FaceClusterTree decoded;
  ASSERT_EQ(DecodeFaceClusterTree(this->Arrays.View(), decoded, DecodedGeometry::ForSolving, owner), "");
  const FaceClusterTree& viewed = decoded; // read only: non-const access would copy a view
  EXPECT_GT(owner.use_count(), 1);
  for (const auto* column : { &viewed.Parent, &viewed.FirstChild, &viewed.SecondChild, &viewed.FaceBegin,
         &viewed.FaceEnd, &viewed.FaceOrder })
  {
    EXPECT_TRUE(column->IsView());
  }
  EXPECT_TRUE(viewed.Area.IsView() && viewed.NormalSum.IsView() && viewed.Centroid.IsView());
  EXPECT_EQ(&viewed.Area[0], this->Arrays.Area.data());
  EXPECT_EQ(&viewed.FirstChild[7], &this->Arrays.Topology[5 * 7 + 1]);
  EXPECT_EQ(viewed.Parent, this->Tree.Parent);
  EXPECT_EQ(viewed.SecondChild, this->Tree.SecondChild);
  EXPECT_EQ(viewed.FaceEnd, this->Tree.FaceEnd);
  EXPECT_EQ(viewed.FaceOrder, this->Tree.FaceOrder);
  EXPECT_EQ(viewed.Roots, this->Tree.Roots);
  EXPECT_EQ(viewed.Centroid, this->Tree.Centroid);
  EXPECT_EQ(viewed.Validate(), "");
  EXPECT_EQ(CheckFaceClusterTreeMesh(viewed, this->Mesh, BoxesOf(this->Arrays.View())), "");
  EXPECT_THROW(viewed.Parent.data(), std::logic_error) << "a strided view has no contiguous data";

  // A copy of the tree views the same memory; writing to a view copies it first, so the field
  // arrays stay as they were.
  FaceClusterTree copy = viewed;
  EXPECT_EQ(&std::as_const(copy).Area[0], this->Arrays.Area.data());
  const Index parent = this->Arrays.Topology[5 * 3];
  copy.Parent[3] = -7;
  EXPECT_FALSE(copy.Parent.IsView());
  EXPECT_EQ(copy.Parent[3], -7);
  EXPECT_EQ(copy.Parent[4], this->Tree.Parent[4]);
  EXPECT_EQ(this->Arrays.Topology[5 * 3], parent);
  EXPECT_EQ(viewed.Parent[3], parent);

  // Dropping the trees lets the owner go.
  decoded = FaceClusterTree();
  copy = FaceClusterTree();
  EXPECT_EQ(owner.use_count(), 1);
}

// Above 16k nodes the checks run on several threads: the counts are still of all the nodes.
TEST(FaceClusterTreeDecodingLarge, CountsAreOfAllNodes)
{
  const TriangleMesh mesh = fixtures::Grid(120); // 28,800 faces, 57,599 nodes
  const FaceClusterTree tree = Built(mesh);
  Flat flat(tree);
  for (const Index node : { Index(30000), Index(45000), Index(57000) })
  {
    flat.Box[15 * node + 12] = -1.0; // a negative half extent
  }
  for (const Index leaf : { Index(10), Index(20000), Index(28000) })
  {
    flat.Centroid[3 * leaf + 2] += 1.0; // lifted off its face: the leaf and its parent disagree
  }
  EXPECT_TRUE(Has(Decoded(flat), "3 of 57599 nodes have a negative area or box extent")) << Decoded(flat);
  flat = Flat(tree);
  for (const Index leaf : { Index(10), Index(20000), Index(28000) })
  {
    flat.Centroid[3 * leaf + 2] += 1.0;
  }
  EXPECT_TRUE(Has(Decoded(flat), "3 of 57599 nodes have a centroid that is not their children's")) << Decoded(flat);
  FaceClusterTree edited = tree;
  for (const Index leaf : { Index(10), Index(20000), Index(28000) })
  {
    edited.Box[leaf].HalfExtents *= 0.5; // still inside its parent's: only the mesh check tells
  }
  flat = Flat(edited);
  FaceClusterTree decoded;
  ASSERT_EQ(DecodeFaceClusterTree(flat.View(), decoded, DecodedGeometry::ForSolving), "");
  EXPECT_TRUE(Has(CheckFaceClusterTreeMesh(decoded, mesh, BoxesOf(flat.View())), "3 of 28800 leaves do not match"));
}

// The checksum stands for the checks only while every value is as written: any edit of any
// array, the header included, changes it, and the arrays are then checked in full.
TEST(FaceClusterTreeDecodingChecksum, MatchesOnlyTheArraysAsWritten)
{
  const TriangleMesh mesh = fixtures::Grid(70); // 9,800 faces: the boxes span three 1 MiB blocks
  const FaceClusterTree tree = Built(mesh);
  Flat flat(tree);
  const std::uint64_t written = HierarchyChecksum(flat.View());
  EXPECT_EQ(HierarchyChecksum(flat.View()), written) << "the same for the same values";
  flat.Arrays.HasChecksum = true;
  flat.Arrays.Checksum = written;
  FaceClusterTree decoded;
  bool asWritten = false;
  ASSERT_EQ(DecodeFaceClusterTree(flat.View(), decoded, DecodedGeometry::ForSolving, nullptr, &asWritten), "");
  EXPECT_TRUE(asWritten);
  EXPECT_EQ(decoded.Roots, tree.Roots);
  EXPECT_EQ(CheckFaceClusterTreeMesh(decoded, mesh, BoxesOf(flat.View())), "");
  // As written, the leaves are the builder's for the mesh of the checksum: only that is compared.
  EXPECT_EQ(CheckFaceClusterTreeMesh(decoded, mesh, BoxesOf(flat.View()), true), "");
  TriangleMesh moved = mesh;
  moved.Points[5].z() += 1e-9;
  EXPECT_TRUE(Has(CheckFaceClusterTreeMesh(decoded, moved, BoxesOf(flat.View()), true), "changed since the hierarchy was built"));

  const Index last = tree.NodeCount() - 1;
  const std::vector<std::pair<const char*, std::function<void(Flat&)>>> edits = {
    { "version", [](Flat& f) { f.Arrays.Version += 1; } },
    { "face count", [](Flat& f) { f.Arrays.FaceCount += 1; } },
    { "mesh checksum", [](Flat& f) { f.Arrays.MeshChecksum ^= 1; } },
    { "topology", [](Flat& f) { f.Topology[5 * 77 + 4] += 1; } },
    { "face order", [](Flat& f) { std::swap(f.FaceOrder[3], f.FaceOrder[9000]); } },
    { "area", [](Flat& f) { f.Area[5000] = std::nextafter(f.Area[5000], 1.0); } },
    { "normal sum", [](Flat& f) { f.NormalSum[3 * 12000 + 2] *= -1.0; } },
    { "centroid", [](Flat& f) { f.Centroid[0] += 1e-12; } },
    { "box, last block", [last](Flat& f) { f.Box[15 * last + 14] += 1e-9; } },
    { "merge cost", [](Flat& f) { f.MergeCost[15000] += 1.0; } },
    { "one value fewer", [](Flat& f) { f.MergeCost.pop_back(); } },
  };
  for (const auto& [what, edit] : edits)
  {
    Flat edited(tree);
    edit(edited);
    EXPECT_NE(HierarchyChecksum(edited.View()), written) << what;
  }

  // An inconsistent edit under the old checksum is checked, and refused.
  const double area = flat.Area[150];
  flat.Area[150] *= 1.5; // a leaf: its parent no longer adds up
  const std::string refused = DecodeFaceClusterTree(flat.View(), decoded, DecodedGeometry::ForSolving, nullptr, &asWritten);
  EXPECT_TRUE(Has(refused, "1 of 19599 nodes have an area that is not the sum of their children's")) << refused;
  EXPECT_FALSE(asWritten);
  // A consistent one is checked, and accepted.
  flat.Area[150] = area;
  flat.MergeCost[15000] += 1.0;
  ASSERT_EQ(DecodeFaceClusterTree(flat.View(), decoded, DecodedGeometry::ForSolving, nullptr, &asWritten), "");
  EXPECT_FALSE(asWritten);

  // Anyone can write a checksum: one made for edited arrays hides a wrong number, never a wrong
  // structure, which is what could make the tree's users read out of bounds.
  Flat forged(tree);
  forged.Topology[5 * 3 + 0] = 1; // leaf 3's parent below it
  forged.Arrays.HasChecksum = true;
  forged.Arrays.Checksum = HierarchyChecksum(forged.View());
  EXPECT_TRUE(Has(DecodeFaceClusterTree(forged.View(), decoded, DecodedGeometry::ForSolving, nullptr, &asWritten),
    "node 3 has an invalid parent 1"));
  EXPECT_FALSE(asWritten);
  forged = Flat(tree);
  forged.Area[150] *= 1.5;
  forged.Arrays.HasChecksum = true;
  forged.Arrays.Checksum = HierarchyChecksum(forged.View());
  EXPECT_EQ(DecodeFaceClusterTree(forged.View(), decoded, DecodedGeometry::ForSolving, nullptr, &asWritten), "");
  EXPECT_TRUE(asWritten);
}

TEST_F(FaceClusterTreeDecoding, LeavesAreCheckedAgainstTheMesh)
{
  // A leaf's box shrunk: its parent still contains it, so the tree is consistent in itself,
  // but the box no longer holds the leaf's triangle.
  FaceClusterTree edited = this->Tree;
  edited.Box[9].HalfExtents *= 0.5;
  Flat flat(edited);
  FaceClusterTree decoded;
  ASSERT_EQ(DecodeFaceClusterTree(flat.View(), decoded), "");
  EXPECT_TRUE(Has(CheckFaceClusterTreeMesh(decoded, this->Mesh), "1 of 108 leaves do not match"));

  TriangleMesh moved = this->Mesh;
  moved.Points[0].x() += 1e-3;
  EXPECT_TRUE(Has(CheckFaceClusterTreeMesh(this->Tree, moved), "changed since the hierarchy was built"));
  EXPECT_TRUE(Has(CheckFaceClusterTreeMesh(this->Tree, fixtures::Grid(2)), "built for 108 faces but the mesh has 8"));
}

// Every committed fuzz input (the seed corpus and the inputs that once crashed the decoder)
// decodes without crashing; run under the sanitizer build too. The seeds, hierarchies built by
// vtkFaceClusterHierarchy, are accepted.
TEST(FaceClusterTreeFuzzInputs, DecodeWithoutCrashing)
{
  namespace fs = std::filesystem;
  const fs::path root = fs::path(FCR_TESTING_DATA_DIR) / "HierarchyFuzz";
  int seeds = 0, accepted = 0, regressions = 0;
  for (const char* folder : { "corpus", "regressions" })
  {
    if (!fs::exists(root / folder))
    {
      continue;
    }
    for (const auto& entry : fs::directory_iterator(root / folder))
    {
      std::ifstream file(entry.path(), std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
      const bool ok =
        fuzz::DecodeAndUse(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      const bool seed = std::string(folder) == "corpus";
      seeds += seed ? 1 : 0;
      regressions += seed ? 0 : 1;
      accepted += seed && ok ? 1 : 0;
    }
  }
  EXPECT_GE(seeds, 4);
  EXPECT_EQ(accepted, seeds);
  std::cout << seeds << " seeds, " << regressions << " regression inputs\n";
}
