#pragma once
/// @file VolumeClusterTree.h
/// @brief The top of the element hierarchy (paper section 3.3): a k-d tree of volume clusters
/// over the roots of the face cluster forest, one root per connected piece of the mesh (a loose
/// face is a root of its own). It also fixes the solver's face order: the faces of every volume
/// cluster and of every face cluster are one contiguous range of it.

#include "FaceClusterTree.h"

#include <vector>

namespace fcr
{

class VolumeClusterTree
{
public:
  /// A child of a volume cluster: another volume cluster or a root of the face cluster forest.
  struct Child
  {
    bool IsVolume = false;
    Index Id = -1;    ///< volume node or face cluster tree node
    Index Begin = 0;  ///< its faces are SolverFaces[Begin, End)
    Index End = 0;
  };

  /// Built by splitting the roots at the median of their centroids along the widest axis.
  /// `nodeRadius` bounds each face cluster tree node by a sphere around its centroid.
  VolumeClusterTree(const FaceClusterTree& tree, const LargeVector<double>& nodeRadius);

  /// A sphere around each node's centroid holding all its faces, built bottom-up from the
  /// faces' corners (tighter than the oriented boxes, which grow with each level).
  static LargeVector<double> NodeRadii(const TriangleMesh& mesh, const FaceClusterTree& tree);

  /// The whole scene: a volume cluster, or the single root when the mesh is one piece.
  Child Top;
  /// Per volume node.
  std::vector<Child> FirstChild;
  std::vector<Child> SecondChild;
  std::vector<double> Area;
  std::vector<Vector3> NormalSum;
  std::vector<Vector3> Centroid;
  /// Radius of a sphere around the centroid that holds all the node's faces.
  std::vector<double> Radius;

  /// Face ids in solver order.
  LargeVector<Index> SolverFaces;

  Index NodeCount() const { return static_cast<Index>(this->Area.size()); }

private:
  Child Build(const FaceClusterTree& tree, const LargeVector<double>& nodeRadius, std::vector<Index>& roots,
    std::size_t lo, std::size_t hi);
};

} // namespace fcr
