// The exact point-to-triangle form factor against the closed forms, and its behaviour where
// the point touches or lies behind the triangle.
#include "AnalyticFormFactors.h"
#include "PointTriangleFormFactor.h"

#include <gtest/gtest.h>

using namespace fcr;

namespace
{

/// A point at the origin facing +z, and an x by y rectangle at height c with a corner above it,
/// as two triangles (both winding orders give the same value).
double UnderCorner(double x, double y, double c)
{
  const Vector3 o = Vector3::Zero(), n = Vector3::UnitZ();
  const Vector3 a(0, 0, c), b(x, 0, c), d(x, y, c), e(0, y, c);
  return PointTriangleFormFactor(o, n, a, b, d) + PointTriangleFormFactor(o, n, a, e, d);
}

} // namespace

TEST(PointTriangleFormFactor, MatchesThePointUnderARectangleCorner)
{
  for (const double c : { 0.1, 0.5, 1.0, 3.0 })
  {
    EXPECT_NEAR(UnderCorner(1.0, 2.0, c), analytic::PointUnderRectangleCorner(1.0, 2.0, c), 1e-12) << "c = " << c;
  }
}

TEST(PointTriangleFormFactor, MatchesACoaxialDiskAsAFan)
{
  // A 720-gon fan of triangles: its area is within 1.3e-5 of the disk's.
  const int segments = 720;
  const double radius = 1.0, h = 0.7;
  double sum = 0.0;
  for (int i = 0; i < segments; ++i)
  {
    const double a = 2.0 * M_PI * i / segments, b = 2.0 * M_PI * (i + 1) / segments;
    sum += PointTriangleFormFactor(Vector3::Zero(), Vector3::UnitZ(), Vector3(0, 0, h),
      Vector3(radius * std::cos(a), radius * std::sin(a), h), Vector3(radius * std::cos(b), radius * std::sin(b), h));
  }
  EXPECT_NEAR(sum, analytic::PointToCoaxialDisk(radius, h), 2e-5);
}

TEST(PointTriangleFormFactor, StaysBoundedWhereSurfacesMeet)
{
  // A point on the floor right at the foot of a huge wall sees it fill half its hemisphere.
  const Vector3 p(1e-9, 0, 0), n = Vector3::UnitZ();
  const double wall = PointTriangleFormFactor(p, n, Vector3(0, -1e3, 0), Vector3(0, 1e3, 0), Vector3(0, 0, 1e3)) +
    PointTriangleFormFactor(p, n, Vector3(0, -1e3, 0), Vector3(0, 1e3, 1e3), Vector3(0, 0, 1e3)) ;
  EXPECT_GT(wall, 0.49);
  EXPECT_LE(wall, 0.5 + 1e-9);
  // A huge triangle just above the point fills its hemisphere: F -> 1, never more.
  const double cap = PointTriangleFormFactor(Vector3::Zero(), n, Vector3(-1e4, -1e4, 1e-3), Vector3(1e4, -1e4, 1e-3),
    Vector3(0, 1e4, 1e-3));
  EXPECT_GT(cap, 0.999);
  EXPECT_LE(cap, 1.0);
}

TEST(PointTriangleFormFactor, CountsOnlyWhatLiesInFront)
{
  const Vector3 o = Vector3::Zero(), n = Vector3::UnitZ();
  // Entirely behind the tangent plane: nothing.
  EXPECT_EQ(PointTriangleFormFactor(o, n, Vector3(0, 0, -1), Vector3(1, 0, -1), Vector3(0, 1, -1)), 0.0);
  // A vertical square straddling the plane counts as its upper half.
  const Vector3 a(1, -1, -1), b(1, 1, -1), c(1, 1, 1), d(1, -1, 1);
  const double whole = PointTriangleFormFactor(o, n, a, b, c) + PointTriangleFormFactor(o, n, a, c, d);
  const Vector3 e(1, -1, 0), f(1, 1, 0);
  const double upper = PointTriangleFormFactor(o, n, e, f, c) + PointTriangleFormFactor(o, n, e, c, d);
  EXPECT_GT(upper, 0.0);
  EXPECT_NEAR(whole, upper, 1e-12);
}
