#include "OrientedBox.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

using fcr::OrientedBox;
using fcr::Vector3;

TEST(OrientedBox, AroundTriangleIsTight)
{
  const OrientedBox box = OrientedBox::AroundTriangle(
    Eigen::Matrix3d::Identity(), Vector3(0, 0, 0), Vector3(2, 0, 0), Vector3(0, 4, 0));
  EXPECT_TRUE(box.Center.isApprox(Vector3(1, 2, 0)));
  EXPECT_TRUE(box.HalfExtents.isApprox(Vector3(1, 2, 0)));
  EXPECT_TRUE(box.Contains(Vector3(2, 0, 0), 1e-12));
  EXPECT_FALSE(box.Contains(Vector3(2.1, 0, 0), 1e-12));
}

TEST(OrientedBox, ProjectionOfARotatedBox)
{
  // A unit cube turned 45 degrees about z spans sqrt(2) along x.
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(M_PI / 4, Vector3::UnitZ()).toRotationMatrix();
  OrientedBox box;
  box.Axes = turned;
  box.HalfExtents = Vector3(0.5, 0.5, 0.5);
  double lo, hi;
  box.Project(Vector3::UnitX(), lo, hi);
  EXPECT_NEAR(hi - lo, std::sqrt(2.0), 1e-12);
}

TEST(OrientedBox, ParentContainsEveryCornerOfItsChildren)
{
  const Eigen::Matrix3d r1 = Eigen::AngleAxisd(0.3, Vector3(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d r2 = Eigen::AngleAxisd(1.1, Vector3(-2, 1, 0.5).normalized()).toRotationMatrix();
  const Eigen::Matrix3d parentAxes = Eigen::AngleAxisd(0.7, Vector3(0, 1, 1).normalized()).toRotationMatrix();
  OrientedBox a, b;
  a.Axes = r1;
  a.Center = Vector3(1, 0, 0);
  a.HalfExtents = Vector3(0.5, 0.2, 0.1);
  b.Axes = r2;
  b.Center = Vector3(-1, 2, 0.5);
  b.HalfExtents = Vector3(0.3, 0.3, 0.05);
  const OrientedBox parent = OrientedBox::AroundBoxes(parentAxes, a, b);
  int corners = 0;
  for (const OrientedBox* child : { &a, &b })
  {
    for (int c = 0; c < 8; ++c)
    {
      const Vector3 sign((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
      const Vector3 corner = child->Center + child->Axes * sign.cwiseProduct(child->HalfExtents);
      EXPECT_TRUE(parent.Contains(corner, 1e-12));
      ++corners;
    }
  }
  EXPECT_EQ(corners, 16);
  // Tight: some corner touches every face of the parent box, so it is no larger than needed.
  const Vector3 grown = parent.HalfExtents * 0.999;
  OrientedBox smaller = parent;
  smaller.HalfExtents = grown;
  bool anyOutside = false;
  for (int c = 0; c < 8; ++c)
  {
    const Vector3 sign((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
    anyOutside |= !smaller.Contains(a.Center + a.Axes * sign.cwiseProduct(a.HalfExtents), 0.0) ||
      !smaller.Contains(b.Center + b.Axes * sign.cwiseProduct(b.HalfExtents), 0.0);
  }
  EXPECT_TRUE(anyOutside);
}
