#include "ClusterMoments.h"

#include <gtest/gtest.h>

#include <cmath>

using fcr::ClusterMoments;
using fcr::Vector3;

namespace
{
// Unit square in the plane z = 0 as two triangles, and one in the plane x = 0 sharing the
// edge along y.
ClusterMoments FloorSquare()
{
  const auto a = ClusterMoments::FromTriangle(Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(1, 1, 0));
  const auto b = ClusterMoments::FromTriangle(Vector3(0, 0, 0), Vector3(1, 1, 0), Vector3(0, 1, 0));
  return ClusterMoments::Merge(a, b, std::sqrt(2.0));
}
ClusterMoments WallSquare()
{
  // Normal +x: the two squares make a concave corner, consistently oriented.
  const auto a = ClusterMoments::FromTriangle(Vector3(0, 0, 0), Vector3(0, 1, 0), Vector3(0, 1, 1));
  const auto b = ClusterMoments::FromTriangle(Vector3(0, 0, 0), Vector3(0, 1, 1), Vector3(0, 0, 1));
  return ClusterMoments::Merge(a, b, std::sqrt(2.0));
}
} // namespace

TEST(ClusterMoments, TriangleAreaCentroidAndNormal)
{
  const auto m = ClusterMoments::FromTriangle(Vector3(0, 0, 0), Vector3(2, 0, 0), Vector3(0, 3, 0));
  EXPECT_DOUBLE_EQ(m.Area, 3.0);
  EXPECT_TRUE(m.Centroid().isApprox(Vector3(2.0 / 3.0, 1.0, 0.0)));
  EXPECT_TRUE(m.NormalSum.isApprox(Vector3(0, 0, 3.0)));
  EXPECT_DOUBLE_EQ(m.Perimeter, 2.0 + 3.0 + std::sqrt(13.0));
}

TEST(ClusterMoments, SecondMomentIsTheExactIntegral)
{
  // Integral of x^2 over the triangle (0,0),(1,0),(0,1) is 1/12; of x y is 1/24.
  const auto m = ClusterMoments::FromTriangle(Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0));
  EXPECT_NEAR(m.Covariance()(0, 0) + m.FirstMoment.x() * m.FirstMoment.x() / m.Area, 1.0 / 12.0, 1e-15);
  EXPECT_NEAR(m.Covariance()(0, 1) + m.FirstMoment.x() * m.FirstMoment.y() / m.Area, 1.0 / 24.0, 1e-15);
  EXPECT_NEAR(m.Covariance()(2, 2), 0.0, 1e-15);
}

TEST(ClusterMoments, CoplanarFacesFitExactly)
{
  const ClusterMoments square = FloorSquare();
  const fcr::PlaneFit fit = square.FitPlane();
  EXPECT_NEAR(fit.MeanSquaredDistance, 0.0, 1e-15);
  EXPECT_NEAR(fit.Normal().dot(Vector3(0, 0, 1)), 1.0, 1e-12); // oriented along S
  EXPECT_NEAR(square.OrientationError(fit.Normal()), 0.0, 1e-15);
  EXPECT_NEAR(square.Perimeter, 4.0, 1e-12);
  // gamma of a square: 4^2 / (4 pi) = 4 / pi.
  EXPECT_NEAR(square.Irregularity(), 4.0 / M_PI, 1e-12);
}

TEST(ClusterMoments, RightAngleFoldMatchesHandComputedFit)
{
  // Two unit squares meeting at a right angle: the covariance in (x, z) is
  // [[5/48, -3/48], [-3/48, 5/48]] (and 1/12 in y), so the least-squares plane is at 45 degrees
  // with mean squared distance 2/48, and every face normal is 45 degrees off it.
  const ClusterMoments fold = ClusterMoments::Merge(FloorSquare(), WallSquare(), 1.0);
  const fcr::PlaneFit fit = fold.FitPlane();
  EXPECT_NEAR(fit.MeanSquaredDistance, 2.0 / 48.0, 1e-12);
  EXPECT_NEAR(std::abs(fit.Normal().dot(Vector3(1, 0, 1).normalized())), 1.0, 1e-12);
  EXPECT_GT(fit.Normal().dot(fold.NormalSum), 0.0);
  const double expected = std::pow(1.0 - std::sqrt(0.5), 2);
  EXPECT_NEAR(fold.OrientationError(fit.Normal()), expected, 1e-12);
  EXPECT_NEAR(fold.Perimeter, 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(fold.Area, 2.0);
}

TEST(ClusterMoments, DegenerateTriangleAddsNoSurface)
{
  const auto m = ClusterMoments::FromTriangle(Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(2, 0, 0));
  EXPECT_EQ(m.Area, 0.0);
  EXPECT_EQ(m.Irregularity(), 0.0);
  EXPECT_EQ(m.FitPlane().MeanSquaredDistance, 0.0);
  EXPECT_DOUBLE_EQ(m.Perimeter, 4.0);
}

TEST(ClusterMoments, NormalOnlyFitAgreesWithTheFullSolve)
{
  const ClusterMoments fold = ClusterMoments::Merge(FloorSquare(), WallSquare(), 1.0);
  const ClusterMoments bent = ClusterMoments::Merge(
    fold, ClusterMoments::FromTriangle(Vector3(1, 0, 0), Vector3(1.5, 0.2, 0.7), Vector3(1, 1, 0)), 1.0);
  for (const ClusterMoments* m : { &fold, &bent })
  {
    const fcr::PlaneFit full = m->FitPlane();
    const fcr::PlaneFit quick = m->FitPlane(false);
    EXPECT_NEAR(quick.Normal().dot(full.Normal()), 1.0, 1e-12);
    EXPECT_NEAR(quick.MeanSquaredDistance, full.MeanSquaredDistance, 1e-14);
    EXPECT_TRUE((quick.Axes.transpose() * quick.Axes).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  }
  // A single triangle's in-plane eigenvalues may repeat; the smallest (0) does not.
  const auto single = ClusterMoments::FromTriangle(Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0.5, 0.866, 0));
  EXPECT_NEAR(std::abs(single.FitPlane(false).Normal().z()), 1.0, 1e-12);
}

TEST(ClusterMoments, FitAxesAreRightHandedAndOrthonormal)
{
  const ClusterMoments fold = ClusterMoments::Merge(FloorSquare(), WallSquare(), 1.0);
  const Eigen::Matrix3d axes = fold.FitPlane().Axes;
  EXPECT_TRUE((axes.transpose() * axes).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_NEAR(axes.determinant(), 1.0, 1e-12);
}
