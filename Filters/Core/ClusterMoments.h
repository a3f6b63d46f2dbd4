#pragma once
/// @file ClusterMoments.h
/// @brief The summed moments of a face cluster (Garland, Willmott, Heckbert 2001, section 4):
/// everything a merge cost needs, added in O(1) when two clusters merge.

#include "TriangleMesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fcr
{

/// The least-squares plane of a cluster's surface, with its principal axes.
struct PlaneFit
{
  /// Columns: major axis, minor axis, plane normal (right-handed; the normal is oriented
  /// along the cluster's area-weighted normal sum, since the eigenvector's sign is arbitrary).
  Eigen::Matrix3d Axes = Eigen::Matrix3d::Identity();
  /// Mean squared distance of the surface from the plane (the smallest eigenvalue over area).
  double MeanSquaredDistance = 0.0;
  Vector3 Normal() const { return this->Axes.col(2); }
};

/// A symmetric 3x3 matrix as its six distinct entries: xx, xy, xz, yy, yz, zz.
using Symmetric3 = Eigen::Matrix<double, 6, 1>;

/// Moments integrated over the surface of a cluster's faces (area-weighted, so they do not
/// depend on how finely a region is tessellated). Points are taken in a frame where the model
/// fits a unit box, so fit errors mean the same on every model.
struct ClusterMoments
{
  double Area = 0.0;                                          ///< sum A_k
  Vector3 FirstMoment = Vector3::Zero();                      ///< integral of p dA
  Symmetric3 SecondMoment = Symmetric3::Zero();               ///< integral of p p^T dA
  Vector3 NormalSum = Vector3::Zero();                        ///< S = sum A_k n_k (paper eq. 1)
  Symmetric3 NormalSecondMoment = Symmetric3::Zero();         ///< sum A_k n_k n_k^T
  double Perimeter = 0.0; ///< boundary length; merges subtract twice the shared length

  /// Moments of one triangle with corners a, b, c (already in the normalised frame).
  static ClusterMoments FromTriangle(const Vector3& a, const Vector3& b, const Vector3& c);

  /// Moments of the union of two adjacent clusters that share boundary of length sharedLength.
  static ClusterMoments Merge(const ClusterMoments& x, const ClusterMoments& y, double sharedLength);

  Vector3 Centroid() const;

  /// Least-squares plane and principal axes (Eigen's closed-form 3x3 symmetric eigen solver).
  /// With principalAxes false, only the normal and the fit error are solved for (what a merge
  /// cost needs, at a third of the work) and the first two axes are some orthonormal
  /// completion of the normal.
  PlaneFit FitPlane(bool principalAxes = true) const;

  /// The covariance of the surface's points (times the area).
  Eigen::Matrix3d Covariance() const;

  /// E_dir: area-weighted mean of (1 - n . n_k)^2 for a unit normal n, as a quadric in n.
  double OrientationError(const Vector3& n) const;

  /// Irregularity gamma = perimeter^2 / (4 pi area): 1 for a disc, larger for ragged shapes.
  double Irregularity() const;
};

} // namespace fcr
