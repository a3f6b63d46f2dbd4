#pragma once
/// @file FaceClusterBuilder.h
/// @brief Greedy bottom-up face clustering (Garland, Willmott, Heckbert, I3D 2001): a heap of
/// dual edges keyed by merge cost; pop the cheapest, merge its two clusters, relink the
/// neighbours (parallel dual edges fuse, their lengths add) and price the merged cluster's
/// edges anew. Every merge is O(1) in moments, so the build is O(k log k).

#include "ClusterCostTerms.h"
#include "DualGraph.h"
#include "FaceClusterTree.h"

#include <functional>

namespace fcr
{

struct FaceClusterBuildReport
{
  DualGraph::Statistics Graph; ///< what the dual graph found odd in the mesh
  Index Merges = 0;
  Index Roots = 0;
  Index ZeroAreaFaces = 0;
  Index CandidatesPriced = 0; ///< merge costs evaluated
  Index StaleCandidates = 0;  ///< cheapest merges popped after the partner had merged elsewhere
  double DualGraphSeconds = 0.0;
  double LeafSeconds = 0.0; ///< moments, boxes and first prices of the faces
  double ContractionSeconds = 0.0;
  double LayoutSeconds = 0.0;
};

class FaceClusterBuilder
{
public:
  /// Called now and then with the fraction done (0..1); return false to abort the build.
  using ProgressObserver = std::function<bool(double)>;

  explicit FaceClusterBuilder(const FaceClusterCost& cost) : Cost(cost) {}

  void SetProgressObserver(ProgressObserver observer) { this->Observer = std::move(observer); }

  /// Threads for the per-face work (0, the default: one per hardware thread). The tree is the
  /// same for any number.
  void SetThreadCount(unsigned threads) { this->Threads = threads; }

  /// Builds the forest for `mesh` into `tree`. Returns false when the observer aborted (the
  /// tree is then left empty). Throws std::length_error beyond 2^30 faces.
  bool Build(const TriangleMesh& mesh, FaceClusterTree& tree, FaceClusterBuildReport& report) const;

private:
  const FaceClusterCost& Cost;
  ProgressObserver Observer;
  unsigned Threads = 0;
};

} // namespace fcr
