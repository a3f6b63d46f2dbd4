#include "ClusterCostTerms.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace fcr;

namespace
{
ClusterMoments Square(const Vector3& origin, const Vector3& u, const Vector3& v)
{
  const auto a = ClusterMoments::FromTriangle(origin, origin + u, origin + u + v);
  const auto b = ClusterMoments::FromTriangle(origin, origin + u + v, origin + v);
  return ClusterMoments::Merge(a, b, (u + v).norm());
}
} // namespace

TEST(ClusterCostTerms, ShapeRewardsRounderAndPenalisesLongerClusters)
{
  // Two unit squares side by side make a 2 x 1 rectangle: gamma goes from 4/pi to 36/(8 pi).
  const ClusterMoments left = Square(Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0));
  const ClusterMoments right = Square(Vector3(1, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0));
  const ClusterMoments merged = ClusterMoments::Merge(left, right, 1.0);
  const PlaneFit fit = merged.FitPlane();
  const MergeCandidate candidate{ left, right, merged, fit, 10.0 };
  EXPECT_NEAR(ShapeCost().Evaluate(candidate), 1.0 - (16.0 / 4.0) / (36.0 / 8.0), 1e-12);
  EXPECT_NEAR(PlanarityCost().Evaluate(candidate), 0.0, 1e-15);
  EXPECT_NEAR(OrientationCost().Evaluate(candidate), 0.0, 1e-15);

  // A 2 x 1 rectangle joined by a second one along its long side becomes a 2 x 2 square: a bonus.
  const ClusterMoments top = ClusterMoments::Merge(Square(Vector3(0, 1, 0), Vector3(1, 0, 0), Vector3(0, 1, 0)),
    Square(Vector3(1, 1, 0), Vector3(1, 0, 0), Vector3(0, 1, 0)), 1.0);
  const ClusterMoments square = ClusterMoments::Merge(merged, top, 2.0);
  const PlaneFit squareFit = square.FitPlane();
  EXPECT_NEAR(square.Perimeter, 8.0, 1e-12);
  EXPECT_LT(ShapeCost().Evaluate({ merged, top, square, squareFit }), 0.0);
}

TEST(ClusterCostTerms, WeightedSumOfTerms)
{
  const ClusterMoments floor = Square(Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0));
  const ClusterMoments wall = Square(Vector3(0, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1)); // normal +x
  const ClusterMoments fold = ClusterMoments::Merge(floor, wall, 1.0);
  const PlaneFit fit = fold.FitPlane();
  const MergeCandidate candidate{ floor, wall, fold, fit, 8.0 };
  const double fitError = 2.0 / 48.0;
  const double dirError = std::pow(1.0 - std::sqrt(0.5), 2);
  const double shape = ShapeCost().Evaluate(candidate);
  auto weighted = [&candidate](double planarity, double orientation, double shapeWeight, double balance,
                    double size, double coverage = 0.0) {
    return FaceClusterCost(FaceClusterWeights{ planarity, orientation, shapeWeight, balance, size, coverage })
      .Evaluate(candidate);
  };
  EXPECT_NEAR(weighted(1, 0, 0, 0, 0), fitError, 1e-12);
  EXPECT_NEAR(weighted(0, 1, 0, 0, 0), dirError, 1e-12);
  EXPECT_NEAR(weighted(0, 0, 0, 1, 0), 0.0, 1e-12);      // equal areas: balanced
  EXPECT_NEAR(weighted(0, 0, 0, 0, 1), -2.0, 1e-12); // log2 of merged area 2 over model area 8
  EXPECT_NEAR(weighted(0, 0, 0, 0, 0, 1), 0.25, 1e-12); // merged area over model area
  EXPECT_NEAR(
    weighted(2, 3, 5, 7, 11, 13), 2 * fitError + 3 * dirError + 5 * shape - 11 * 2.0 + 13 * 0.25, 1e-12);
  EXPECT_EQ(FaceClusterCost(FaceClusterWeights{ 0, 0, 0, 0, 0, 0 }).Terms().size(), 0u);
  EXPECT_EQ(FaceClusterCost(FaceClusterWeights()).Terms().size(), 6u);
}

TEST(ClusterCostTerms, SmallPieceAcrossACreaseIsNeverCheap)
{
  // A 4 x 4 floor absorbing a 0.1 x 0.1 wall square at its edge: the merged plane is nearly
  // the floor, so the wall piece is ~90 degrees off and the worse part's error is ~1, although
  // the area-weighted mean over the merged cluster would be ~a/A = 6e-4.
  const ClusterMoments floor = Square(Vector3(0, 0, 0), Vector3(4, 0, 0), Vector3(0, 4, 0));
  const ClusterMoments piece = Square(Vector3(0, 0, 0), Vector3(0, 0.1, 0), Vector3(0, 0, 0.1));
  const ClusterMoments merged = ClusterMoments::Merge(floor, piece, 0.1);
  const PlaneFit fit = merged.FitPlane();
  EXPECT_LT(merged.OrientationError(fit.Normal()), 1e-3);
  EXPECT_GT(OrientationCost().Evaluate({ floor, piece, merged, fit, 16.0 }), 0.9);
}

TEST(ClusterCostTerms, BalancePenalisesLopsidedMerges)
{
  const ClusterMoments big = Square(Vector3(0, 0, 0), Vector3(3, 0, 0), Vector3(0, 1, 0));
  const ClusterMoments small = Square(Vector3(3, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0));
  const ClusterMoments merged = ClusterMoments::Merge(big, small, 1.0);
  EXPECT_NEAR(BalanceCost().Evaluate({ big, small, merged, merged.FitPlane(), 4.0 }), 1.0 - 1.0 / 3.0, 1e-12);
}

TEST(ClusterCostTerms, ShapeTermIsBounded)
{
  // A long 8 x 1 strip closed into a 8 x 2 strip (rounder) and a 1 x 1 square stretched by a
  // 20 x 1 strip (more ragged): the term stays within [-1, 1].
  const ClusterMoments strip = Square(Vector3(0, 0, 0), Vector3(8, 0, 0), Vector3(0, 1, 0));
  const ClusterMoments other = Square(Vector3(0, 1, 0), Vector3(8, 0, 0), Vector3(0, 1, 0));
  const ClusterMoments rounder = ClusterMoments::Merge(strip, other, 8.0);
  const double bonus = ShapeCost().Evaluate({ strip, other, rounder, rounder.FitPlane(), 16.0 });
  // gamma 18^2 / (32 pi) -> 20^2 / (64 pi)
  EXPECT_NEAR(bonus, (400.0 / 64.0) / (324.0 / 32.0) - 1.0, 1e-12);
  const ClusterMoments unit = Square(Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0));
  const ClusterMoments longStrip = Square(Vector3(1, 0, 0), Vector3(20, 0, 0), Vector3(0, 1, 0));
  const ClusterMoments ragged = ClusterMoments::Merge(unit, longStrip, 1.0);
  const double penalty = ShapeCost().Evaluate({ unit, longStrip, ragged, ragged.FitPlane(), 21.0 });
  EXPECT_GT(penalty, 0.0);
  EXPECT_LE(penalty, 1.0);
  EXPECT_GE(bonus, -1.0);
}
