#include "ClusterCostTerms.h"

namespace fcr
{

FaceClusterCost::FaceClusterCost(const FaceClusterWeights& weights)
{
  this->AddTerm(weights.Planarity, std::make_unique<PlanarityCost>());
  this->AddTerm(weights.Orientation, std::make_unique<OrientationCost>());
  this->AddTerm(weights.Shape, std::make_unique<ShapeCost>());
  this->AddTerm(weights.Balance, std::make_unique<BalanceCost>());
  this->AddTerm(weights.Size, std::make_unique<SizeCost>());
  this->AddTerm(weights.Coverage, std::make_unique<CoverageCost>());
}

void FaceClusterCost::AddTerm(double weight, std::unique_ptr<ClusterCostTerm> term)
{
  if (weight != 0.0 && term)
  {
    this->WeightedTerms.emplace_back(weight, std::move(term));
  }
}

double FaceClusterCost::Evaluate(const MergeCandidate& candidate) const
{
  double cost = 0.0;
  for (const auto& weighted : this->WeightedTerms)
  {
    cost += weighted.first * weighted.second->Evaluate(candidate);
  }
  return cost;
}

} // namespace fcr
