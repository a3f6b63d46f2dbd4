#pragma once
/// @file ClusterCostTerms.h
/// @brief The terms of the face-cluster merge cost (Garland, Willmott, Heckbert 2001):
/// planarity, orientation and shape. Each term is a small module, as OpenMesh's decimater
/// modules are; FaceClusterCost sums them with their weights.

#include "ClusterMoments.h"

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

/// E_dir: area-weighted mean of (1 - n . n_k)^2 of the faces' normals against the plane's.
class OrientationCost final : public ClusterCostTerm
{
public:
  std::string Name() const override { return "Orientation"; }
  double Evaluate(const MergeCandidate& c) const override
  {
    return c.Merged.OrientationError(c.Fit.Normal());
  }
};

/// E_shape = 1 - max(gamma_A, gamma_B) / gamma_merged with gamma = perimeter^2 / (4 pi area):
/// positive when the merge makes a more ragged cluster, negative (a bonus) when a rounder one.
class ShapeCost final : public ClusterCostTerm
{
public:
  std::string Name() const override { return "Shape"; }
  double Evaluate(const MergeCandidate& c) const override
  {
    const double merged = c.Merged.Irregularity();
    if (!(merged > 0.0))
    {
      return 0.0;
    }
    return 1.0 - std::max(c.A.Irregularity(), c.B.Irregularity()) / merged;
  }
};

/// Weighted sum of cost terms; terms with zero weight are skipped.
class FaceClusterCost
{
public:
  /// The standard three terms with the given weights.
  FaceClusterCost(double planarityWeight, double orientationWeight, double shapeWeight);
  FaceClusterCost() = default;

  void AddTerm(double weight, std::unique_ptr<ClusterCostTerm> term);
  double Evaluate(const MergeCandidate& candidate) const;
  const std::vector<std::pair<double, std::unique_ptr<ClusterCostTerm>>>& Terms() const { return this->WeightedTerms; }

private:
  std::vector<std::pair<double, std::unique_ptr<ClusterCostTerm>>> WeightedTerms;
};

} // namespace fcr
