#pragma once
/// @file ClusterCostTerms.h
/// @brief The terms of the face-cluster merge cost (Garland, Willmott, Heckbert 2001):
/// planarity, orientation and shape, and a balance term of ours. Each term is a small module, as OpenMesh's decimater
/// modules are; FaceClusterCost sums them with their weights.

#include "ClusterMoments.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fcr
{

/// What a cost term sees of a candidate merge of clusters A and B.
struct MergeCandidate
{
  const ClusterMoments& A;
  const ClusterMoments& B;
  const ClusterMoments& Merged;
  const PlaneFit& Fit; ///< least-squares plane of the merged cluster
  double ModelArea;    ///< area of the whole mesh, in the same (normalised) frame
};

class ClusterCostTerm
{
public:
  virtual ~ClusterCostTerm() = default;
  virtual std::string Name() const = 0;
  virtual double Evaluate(const MergeCandidate& candidate) const = 0;
};

/// E_fit: mean squared distance of the merged surface from its least-squares plane, in the
/// frame where the model fits a unit box.
class PlanarityCost final : public ClusterCostTerm
{
public:
  std::string Name() const override { return "Planarity"; }
  double Evaluate(const MergeCandidate& c) const override { return c.Fit.MeanSquaredDistance; }
};

/// E_dir: area-weighted mean of (1 - n . n_k)^2 of the face normals n_k against the merged
/// plane's normal n, taken over each of the two parts and the worse part counts. The mean over
/// the merged cluster alone (Garland et al.) falls as a/A when a cluster of area A absorbs a
/// piece of area a across a crease, so large clusters swallow small pieces around corners (on a
/// tessellated cube, 54 of 768 faces ended in a cluster of another side); the worse part's
/// mean does not shrink with size.
class OrientationCost final : public ClusterCostTerm
{
public:
  std::string Name() const override { return "Orientation"; }
  double Evaluate(const MergeCandidate& c) const override
  {
    const Vector3 n = c.Fit.Normal();
    return std::max(c.A.OrientationError(n), c.B.OrientationError(n));
  }
};

/// E_shape from the irregularity gamma = perimeter^2 / (4 pi area): 1 - gamma_old / gamma_merged
/// when the merge makes a more ragged cluster (gamma_old = max(gamma_A, gamma_B)), and the
/// bonus gamma_merged / gamma_old - 1 when a rounder one, so the term stays within [-1, 1] and
/// a bonus never outweighs a crease.
class ShapeCost final : public ClusterCostTerm
{
public:
  std::string Name() const override { return "Shape"; }
  double Evaluate(const MergeCandidate& c) const override
  {
    const double merged = c.Merged.Irregularity();
    const double old = std::max(c.A.Irregularity(), c.B.Irregularity());
    if (!(merged > 0.0) || !(old > 0.0))
    {
      return 0.0;
    }
    return merged >= old ? 1.0 - old / merged : merged / old - 1.0;
  }
};

/// E_balance = 1 - min(A_A, A_B) / max(A_A, A_B): lopsided merges cost up to 1. Without it, a
/// large cluster on a flat region absorbs its neighbours one face at a time (the relative
/// shape change of a big cluster is tiny), the tree degenerates into a chain of depth ~k and the
/// build grows as k^1.5 (measured: 30 s for a flat 20k-face grid). With it, merges pair
/// clusters of similar area, the tree is about log k deep, and each level costs O(k).
class BalanceCost final : public ClusterCostTerm
{
public:
  std::string Name() const override { return "Balance"; }
  double Evaluate(const MergeCandidate& c) const override
  {
    const double larger = std::max(c.A.Area, c.B.Area);
    return larger > 0.0 ? 1.0 - std::min(c.A.Area, c.B.Area) / larger : 0.0;
  }
};

/// E_size = log2(A_merged / A_model): merges of larger clusters cost more, by the same amount
/// for each doubling at every scale. A linear A_merged / A_model fades for the small clusters of
/// a large mesh: the tree deepened with the face count (mean leaf depth 42, 78, 140 at 320k, 1M,
/// 3M faces of a bumpy torus), where the logarithm keeps it near 25.
class SizeCost final : public ClusterCostTerm
{
public:
  std::string Name() const override { return "Size"; }
  double Evaluate(const MergeCandidate& c) const override
  {
    return c.ModelArea > 0.0 && c.Merged.Area > 0.0 ? std::log2(c.Merged.Area / c.ModelArea) : -64.0;
  }
};

/// E_coverage = A_merged / A_model: clusters that cover much of the model cost more. It matters
/// only near the top of the tree, where it keeps the clusters of a coarse cut of similar size
/// (on the bunny's 100-cut without it, one smooth cluster covered the whole flank).
class CoverageCost final : public ClusterCostTerm
{
public:
  std::string Name() const override { return "Coverage"; }
  double Evaluate(const MergeCandidate& c) const override
  {
    return c.ModelArea > 0.0 ? c.Merged.Area / c.ModelArea : 0.0;
  }
};

/// Weights of the standard terms, chosen by measurement (Documentation/face-cluster-hierarchy.md):
/// - Shape + Balance (0.025) stays below the orientation cost of a right-angle crease,
///   Orientation x (1 - cos 45)^2 = 0.086, so ragged or lopsided merges in a plane never outbid
///   a fold: the six sides of a tessellated cube are the 6-cut from 192 to 49k faces.
/// - Balance at most Size: above (Balance 0.007 with Size 0.005) small leftovers wait until their
///   neighbours are big and are absorbed one by one, and a flat 80k-face grid's tree became a
///   chain of mean leaf depth 235; with these weights it is 16.4, and 23.1 on a bumpy 1M-face
///   torus (a balanced tree has 16.3 and 19.9).
/// - Coverage 1 evens out coarse cuts without deepening the tree (mean depth 23.6 on the 320k
///   torus, against 25.4 without).
struct FaceClusterWeights
{
  double Planarity = 1.0;
  double Orientation = 1.0;
  double Shape = 0.02;
  double Balance = 0.005;
  double Size = 0.005;
  double Coverage = 1.0;
};

/// Weighted sum of cost terms; terms with zero weight are skipped.
class FaceClusterCost
{
public:
  /// The standard terms with the given weights.
  explicit FaceClusterCost(const FaceClusterWeights& weights);
  FaceClusterCost() = default;

  void AddTerm(double weight, std::unique_ptr<ClusterCostTerm> term);
  double Evaluate(const MergeCandidate& candidate) const;
  const std::vector<std::pair<double, std::unique_ptr<ClusterCostTerm>>>& Terms() const { return this->WeightedTerms; }

private:
  std::vector<std::pair<double, std::unique_ptr<ClusterCostTerm>>> WeightedTerms;
};

} // namespace fcr
