#pragma once
/// @file OrientedBox.h
/// @brief An oriented bounding box; a parent's box is built from its children's boxes projected
/// onto the parent's principal axes, so it contains every face below it (conservatively, in O(1)).

#include "TriangleMesh.h"

#include <Eigen/Core>

namespace fcr
{

struct OrientedBox
{
  Vector3 Center = Vector3::Zero();
  /// Orthonormal columns; for face clusters column 2 is the fitted plane normal.
  Eigen::Matrix3d Axes = Eigen::Matrix3d::Identity();
  Vector3 HalfExtents = Vector3::Zero();

  /// The tightest box with the given axes around the triangle (a, b, c).
  static OrientedBox AroundTriangle(const Eigen::Matrix3d& axes, const Vector3& a, const Vector3& b, const Vector3& c);

  /// The tightest box with the given axes around two boxes (exact projection of each box).
  static OrientedBox AroundBoxes(const Eigen::Matrix3d& axes, const OrientedBox& x, const OrientedBox& y);

  /// True when p lies inside, allowing a tolerance (in length units) for rounding.
  bool Contains(const Vector3& p, double tolerance) const;

  /// The interval [lo, hi] the box covers along a unit direction.
  void Project(const Vector3& direction, double& lo, double& hi) const;
};

} // namespace fcr
