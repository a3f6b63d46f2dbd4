#include "ClusterCostTerms.h"

namespace fcr
{

FaceClusterCost::FaceClusterCost(double planarityWeight, double orientationWeight, double shapeWeight)
{
  this->AddTerm(planarityWeight, std::make_unique<PlanarityCost>());
  this->AddTerm(orientationWeight, std::make_unique<OrientationCost>());
  this->AddTerm(shapeWeight, std::make_unique<ShapeCost>());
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
