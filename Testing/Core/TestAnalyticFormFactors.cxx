// The closed forms the solver will be tested against, checked against the published values in
// ../shared/DESIGN.md and against each other, so a typo in a formula cannot hide there.
#include "AnalyticFormFactors.h"

#include <gtest/gtest.h>

using namespace fcr::analytic;

TEST(AnalyticFormFactors, PublishedValues)
{
  EXPECT_NEAR(ParallelRectangles(1, 1, 1), 0.19982, 5e-6);
  EXPECT_NEAR(PerpendicularRectangles(1, 1, 1), 0.20004, 5e-6);
  EXPECT_DOUBLE_EQ(PointToCoaxialDisk(1, 1), 0.5);
}

TEST(AnalyticFormFactors, LimitsAndSymmetries)
{
  // Far apart, the parallel plates approach the point-to-point kernel A / (pi d^2).
  EXPECT_NEAR(ParallelRectangles(1, 1, 50) / (1.0 / (M_PI * 2500.0)), 1.0, 1e-3);
  // Very close, they see each other entirely.
  EXPECT_NEAR(ParallelRectangles(1, 1, 1e-4), 1.0, 1e-3);
  // Four corner pieces make a point under the centre of a 2 x 2 square at height 1; it sees
  // about what it sees of the coaxial disk of equal area (within 2%).
  const double centre = 4.0 * PointUnderRectangleCorner(1, 1, 1);
  EXPECT_NEAR(centre / PointToCoaxialDisk(std::sqrt(4.0 / M_PI), 1.0), 1.0, 0.02);
  // Reciprocity for perpendicular plates of different sizes: A1 F12 = A2 F21.
  EXPECT_NEAR(2.0 * PerpendicularRectangles(2, 1, 1), 1.0 * PerpendicularRectangles(1, 2, 1), 1e-12);
  // A thin strip along the foot of a huge wall sees the wall fill half its hemisphere: F -> 0.5.
  EXPECT_NEAR(PerpendicularRectangles(1e-3, 1e3, 1e3), 0.5, 1e-3);
}
