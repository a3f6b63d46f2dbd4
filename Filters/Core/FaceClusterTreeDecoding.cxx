#include "FaceClusterTreeDecoding.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

namespace fcr
{
namespace
{
/// Rounding allowance of the checks, relative to the size of what is compared: the builder's
/// sums are exact and its boxes off by a few ulps, an edit is off by much more.
constexpr double RelativeTolerance = 1e-7;

/// Counts nodes failing each named check and says which failed.
class Tally
{
public:
  explicit Tally(Index total)
    : Total(total)
  {
  }
  void Add(const char* what, Index failures)
  {
    if (failures > 0)
    {
      this->Text << (this->Text.tellp() > 0 ? "; " : "") << failures << " of " << this->Total << " " << what;
    }
  }
  std::string str() const { return this->Text.str(); }

private:
  Index Total;
  std::ostringstream Text;
};

bool Finite(const Vector3& v)
{
  return v.allFinite();
}

/// The extent of a box, for tolerances.
double Scale(const OrientedBox& box)
{
  return box.Center.cwiseAbs().maxCoeff() + box.HalfExtents.cwiseAbs().sum();
}

/// Whether `inner`'s projection on each of `outer`'s axes lies within `outer`.
bool BoxInside(const OrientedBox& inner, const OrientedBox& outer, double tolerance)
{
  for (int i = 0; i < 3; ++i)
  {
    double lo, hi;
    inner.Project(outer.Axes.col(i), lo, hi);
    const double center = outer.Axes.col(i).dot(outer.Center);
    if (lo < center - outer.HalfExtents[i] - tolerance || hi > center + outer.HalfExtents[i] + tolerance)
    {
      return false;
    }
  }
  return true;
}

std::string SizeProblem(const char* name, std::size_t values, std::size_t expectedTuples, int components)
{
  std::ostringstream problem;
  problem << "the array " << name << " has ";
  if (values % components != 0)
  {
    problem << values << " values, not a whole number of tuples of " << components << " components";
  }
  else
  {
    problem << values / components << " tuples of " << components << " components, expected " << expectedTuples;
  }
  return problem.str();
}

/// Geometry of a structurally valid tree that does not add up, with counts; empty if none.
std::string CheckGeometry(const FaceClusterTree& tree)
{
  const Index n = tree.NodeCount();
  Index nonFinite = 0, negativeArea = 0, badAxes = 0, badArea = 0, badNormalSum = 0, badCentroid = 0, badBox = 0;
  for (Index node = 0; node < n; ++node)
  {
    const OrientedBox& box = tree.Box[node];
    if (!std::isfinite(tree.Area[node]) || !Finite(tree.NormalSum[node]) || !Finite(tree.Centroid[node]) ||
      !Finite(box.Center) || !box.Axes.allFinite() || !Finite(box.HalfExtents))
    {
      ++nonFinite;
      continue;
    }
    negativeArea += tree.Area[node] < 0.0 || (box.HalfExtents.array() < 0.0).any() ? 1 : 0;
    const double orthonormality = (box.Axes.transpose() * box.Axes - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    badAxes += orthonormality > 1e-6 ? 1 : 0;
  }
  Tally tally(n);
  tally.Add("nodes have a NaN or infinite value", nonFinite);
  tally.Add("nodes have a negative area or box extent", negativeArea);
  tally.Add("nodes have box axes that are not orthonormal", badAxes);
  if (nonFinite + negativeArea + badAxes > 0)
  {
    return tally.str(); // the sums below would compare garbage
  }
  for (Index node = tree.FaceCount; node < n; ++node)
  {
    const Index a = tree.FirstChild[node];
    const Index b = tree.SecondChild[node];
    const double childArea = tree.Area[a] + tree.Area[b];
    const double areaTolerance = RelativeTolerance * childArea + std::numeric_limits<double>::min();
    badArea += std::abs(tree.Area[node] - childArea) > areaTolerance ? 1 : 0;
    badNormalSum +=
      (tree.NormalSum[node] - tree.NormalSum[a] - tree.NormalSum[b]).cwiseAbs().maxCoeff() > areaTolerance ? 1 : 0;
    const Vector3 centroid = childArea > 0.0
      ? Vector3((tree.Area[a] * tree.Centroid[a] + tree.Area[b] * tree.Centroid[b]) / childArea)
      : Vector3(0.5 * (tree.Centroid[a] + tree.Centroid[b]));
    const double lengthTolerance = RelativeTolerance *
        (Scale(tree.Box[node]) + Scale(tree.Box[a]) + Scale(tree.Box[b]) +
          tree.Centroid[a].cwiseAbs().maxCoeff() + tree.Centroid[b].cwiseAbs().maxCoeff()) +
      std::numeric_limits<double>::min();
    badCentroid += (tree.Centroid[node] - centroid).cwiseAbs().maxCoeff() > lengthTolerance ? 1 : 0;
    badBox += BoxInside(tree.Box[a], tree.Box[node], lengthTolerance) &&
        BoxInside(tree.Box[b], tree.Box[node], lengthTolerance)
      ? 0
      : 1;
  }
  tally.Add("nodes have an area that is not the sum of their children's", badArea);
  tally.Add("nodes have a normal sum that is not the sum of their children's", badNormalSum);
  tally.Add("nodes have a centroid that is not their children's", badCentroid);
  tally.Add("nodes have a box that does not contain their children's", badBox);
  return tally.str();
}
} // namespace

std::string DecodeFaceClusterTree(const FaceClusterTreeArrays& arrays, FaceClusterTree& tree)
{
  tree = FaceClusterTree();
  std::ostringstream problem;
  if (arrays.Version != FaceClusterTree::Version)
  {
    problem << "the hierarchy has version " << arrays.Version << "; this build reads version "
            << FaceClusterTree::Version << " (rebuild it with vtkFaceClusterHierarchy)";
    return problem.str();
  }
  if (arrays.Topology.Size % TopologyComponents != 0)
  {
    return SizeProblem("FaceClusterHierarchyTopology", arrays.Topology.Size, 0, TopologyComponents);
  }
  const std::size_t n = arrays.Topology.Size / TopologyComponents;
  const std::uint64_t k = arrays.FaceCount;
  // n <= 2k written without overflow, whatever k a file claims.
  if (k > n || n - k > k)
  {
    problem << "the hierarchy has " << n << " nodes (FaceClusterHierarchyTopology) for " << k
            << " faces (FaceClusterHierarchyMesh); a forest over k faces has k to 2k - 1";
    return problem.str();
  }
  const struct
  {
    const char* Name;
    std::size_t Values;
    std::size_t Tuples;
    int Components;
  } sizes[] = { { "FaceClusterHierarchyFaceOrder", arrays.FaceOrder.Size, k, 1 },
    { "FaceClusterHierarchyArea", arrays.Area.Size, n, 1 }, { "FaceClusterHierarchyNormalSum", arrays.NormalSum.Size, n, 3 },
    { "FaceClusterHierarchyCentroid", arrays.Centroid.Size, n, 3 },
    { "FaceClusterHierarchyBox", arrays.Box.Size, n, BoxComponents },
    { "FaceClusterHierarchyMergeCost", arrays.MergeCost.Size, n, 1 } };
  for (const auto& size : sizes)
  {
    if (size.Values != size.Tuples * size.Components)
    {
      return SizeProblem(size.Name, size.Values, size.Tuples, size.Components);
    }
  }

  tree.Resize(static_cast<Index>(k), static_cast<Index>(n));
  tree.MeshChecksum = arrays.MeshChecksum;
  const std::int64_t* t = arrays.Topology.Data;
  for (std::size_t i = 0; i < n; ++i)
  {
    tree.Parent[i] = t[5 * i + 0];
    tree.FirstChild[i] = t[5 * i + 1];
    tree.SecondChild[i] = t[5 * i + 2];
    tree.FaceBegin[i] = t[5 * i + 3];
    tree.FaceEnd[i] = t[5 * i + 4];
    if (tree.Parent[i] == -1)
    {
      tree.Roots.push_back(static_cast<Index>(i));
    }
  }
  static_assert(sizeof(Vector3) == 3 * sizeof(double), "Vector3 is 3 packed doubles");
  static_assert(sizeof(OrientedBox) == BoxComponents * sizeof(double),
    "OrientedBox is center, column-major axes, half extents: 15 packed doubles");
  if (n > 0)
  {
    std::memcpy(tree.Area.data(), arrays.Area.Data, n * sizeof(double));
    std::memcpy(tree.NormalSum.data(), arrays.NormalSum.Data, n * sizeof(Vector3));
    std::memcpy(tree.Centroid.data(), arrays.Centroid.Data, n * sizeof(Vector3));
    std::memcpy(tree.Box.data(), arrays.Box.Data, n * sizeof(OrientedBox));
    std::memcpy(tree.MergeCost.data(), arrays.MergeCost.Data, n * sizeof(double));
  }
  if (k > 0)
  {
    std::copy(arrays.FaceOrder.Data, arrays.FaceOrder.Data + k, tree.FaceOrder.begin());
  }
  std::string inconsistent = tree.Validate();
  if (inconsistent.empty())
  {
    inconsistent = CheckGeometry(tree);
  }
  if (!inconsistent.empty())
  {
    tree = FaceClusterTree();
    return "the hierarchy arrays are inconsistent: " + inconsistent;
  }
  return std::string();
}

std::string CheckFaceClusterTreeMesh(const FaceClusterTree& tree, const TriangleMesh& mesh)
{
  std::ostringstream problem;
  if (tree.FaceCount != mesh.FaceCount())
  {
    problem << "the hierarchy was built for " << tree.FaceCount << " faces but the mesh has " << mesh.FaceCount()
            << " triangles";
    return problem.str();
  }
  const std::uint64_t checksum = MeshChecksum(mesh);
  if (tree.MeshChecksum != checksum)
  {
    problem << "the mesh's points or triangles changed since the hierarchy was built (checksum " << checksum
            << ", hierarchy built for " << tree.MeshChecksum << ")";
    return problem.str();
  }
  // The checksum covers the mesh, not the hierarchy: an edited leaf would pass it.
  Index badLeaves = 0;
  for (Index f = 0; f < mesh.FaceCount(); ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    const Vector3& a = mesh.Points[t[0]];
    const Vector3& b = mesh.Points[t[1]];
    const Vector3& c = mesh.Points[t[2]];
    const Vector3 halfAreaNormal = 0.5 * (b - a).cross(c - a);
    const double extent = (b - a).cwiseAbs().maxCoeff() + (c - a).cwiseAbs().maxCoeff();
    const double areaTolerance = RelativeTolerance * extent * extent + std::numeric_limits<double>::min();
    const double lengthTolerance = RelativeTolerance * (Scale(tree.Box[f]) + a.cwiseAbs().maxCoeff() + extent) +
      std::numeric_limits<double>::min();
    const bool fits = std::abs(tree.Area[f] - halfAreaNormal.norm()) <= areaTolerance &&
      (tree.NormalSum[f] - halfAreaNormal).cwiseAbs().maxCoeff() <= areaTolerance &&
      (tree.Centroid[f] - (a + b + c) / 3.0).cwiseAbs().maxCoeff() <= lengthTolerance &&
      tree.Box[f].Contains(a, lengthTolerance) && tree.Box[f].Contains(b, lengthTolerance) &&
      tree.Box[f].Contains(c, lengthTolerance);
    badLeaves += fits ? 0 : 1;
  }
  if (badLeaves > 0)
  {
    problem << "the hierarchy arrays were edited: " << badLeaves << " of " << mesh.FaceCount()
            << " leaves do not match the area, normal, centroid or bounds of their face";
  }
  return problem.str();
}

} // namespace fcr
