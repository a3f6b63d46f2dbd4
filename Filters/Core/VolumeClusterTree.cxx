#include "VolumeClusterTree.h"

#include "ParallelFor.h"

#include <algorithm>

namespace fcr
{

LargeVector<double> VolumeClusterTree::NodeRadii(const TriangleMesh& mesh, const FaceClusterTree& tree)
{
  LargeVector<double> radius(tree.NodeCount(), 0.0);
  ParallelFor(tree.FaceCount, [&](std::int64_t begin, std::int64_t end) {
    for (Index f = begin; f < end; ++f)
    {
      for (const Index p : mesh.Triangles[f])
      {
        radius[f] = std::max(radius[f], (mesh.Points[p] - tree.Centroid[f]).norm());
      }
    }
  });
  // Merges are numbered after their children.
  for (Index node = tree.FaceCount; node < tree.NodeCount(); ++node)
  {
    for (const Index child : { tree.FirstChild[node], tree.SecondChild[node] })
    {
      radius[node] = std::max(radius[node], (tree.Centroid[child] - tree.Centroid[node]).norm() + radius[child]);
    }
  }
  return radius;
}

VolumeClusterTree::VolumeClusterTree(const FaceClusterTree& tree, const LargeVector<double>& nodeRadius)
{
  this->SolverFaces.reserve(tree.FaceCount);
  std::vector<Index> roots = tree.Roots;
  if (!roots.empty())
  {
    this->Top = this->Build(tree, nodeRadius, roots, 0, roots.size());
  }
}

VolumeClusterTree::Child VolumeClusterTree::Build(const FaceClusterTree& tree, const LargeVector<double>& nodeRadius,
  std::vector<Index>& roots, std::size_t lo, std::size_t hi)
{
  if (hi - lo == 1)
  {
    const Index root = roots[lo];
    Child leaf;
    leaf.Id = root;
    leaf.Begin = static_cast<Index>(this->SolverFaces.size());
    for (Index i = tree.FaceBegin[root]; i < tree.FaceEnd[root]; ++i)
    {
      this->SolverFaces.push_back(tree.FaceOrder[i]);
    }
    leaf.End = static_cast<Index>(this->SolverFaces.size());
    return leaf;
  }
  Eigen::AlignedBox3d bounds;
  for (std::size_t i = lo; i < hi; ++i)
  {
    bounds.extend(tree.Centroid[roots[i]]);
  }
  int axis = 0;
  bounds.sizes().maxCoeff(&axis);
  const std::size_t mid = lo + (hi - lo) / 2;
  // Ties broken by node id so the tree does not depend on the standard library's nth_element.
  std::nth_element(roots.begin() + lo, roots.begin() + mid, roots.begin() + hi, [&](Index a, Index b) {
    const double ca = tree.Centroid[a][axis], cb = tree.Centroid[b][axis];
    return ca < cb || (ca == cb && a < b);
  });
  const Child first = this->Build(tree, nodeRadius, roots, lo, mid);
  const Child second = this->Build(tree, nodeRadius, roots, mid, hi);

  auto area = [&](const Child& c) { return c.IsVolume ? this->Area[c.Id] : tree.Area[c.Id]; };
  auto normalSum = [&](const Child& c) { return c.IsVolume ? this->NormalSum[c.Id] : tree.NormalSum[c.Id]; };
  auto centroid = [&](const Child& c) { return c.IsVolume ? this->Centroid[c.Id] : tree.Centroid[c.Id]; };
  auto radius = [&](const Child& c) { return c.IsVolume ? this->Radius[c.Id] : nodeRadius[c.Id]; };
  const double a = area(first) + area(second);
  Child node;
  node.IsVolume = true;
  node.Id = this->NodeCount();
  node.Begin = first.Begin;
  node.End = second.End;
  this->FirstChild.push_back(first);
  this->SecondChild.push_back(second);
  this->Area.push_back(a);
  this->NormalSum.push_back(normalSum(first) + normalSum(second));
  this->Centroid.push_back(a > 0.0 ? Vector3((area(first) * centroid(first) + area(second) * centroid(second)) / a)
                                   : Vector3(0.5 * (centroid(first) + centroid(second))));
  const Vector3& c = this->Centroid.back();
  this->Radius.push_back(std::max((centroid(first) - c).norm() + radius(first), (centroid(second) - c).norm() + radius(second)));
  return node;
}

} // namespace fcr
