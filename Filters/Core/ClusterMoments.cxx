#include "ClusterMoments.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace fcr
{

ClusterMoments ClusterMoments::FromTriangle(const Vector3& a, const Vector3& b, const Vector3& c)
{
  ClusterMoments m;
  const Vector3 doubleAreaNormal = (b - a).cross(c - a);
  const double doubleArea = doubleAreaNormal.norm();
  m.Perimeter = (b - a).norm() + (c - b).norm() + (a - c).norm();
  if (!(doubleArea > 0.0))
  {
    return m; // a degenerate face adds length to the boundary but no surface
  }
  m.Area = 0.5 * doubleArea;
  const Vector3 sum = a + b + c;
  m.FirstMoment = m.Area * sum / 3.0;
  // Exact integral over the triangle: A/12 (sum_i v_i v_i^T + s s^T).
  m.SecondMoment =
    (m.Area / 12.0) * (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
  const Vector3 n = doubleAreaNormal / doubleArea;
  m.NormalSum = m.Area * n;
  m.NormalSecondMoment = m.Area * n * n.transpose();
  return m;
}

ClusterMoments ClusterMoments::Merge(const ClusterMoments& x, const ClusterMoments& y, double sharedLength)
{
  ClusterMoments m;
  m.Area = x.Area + y.Area;
  m.FirstMoment = x.FirstMoment + y.FirstMoment;
  m.SecondMoment = x.SecondMoment + y.SecondMoment;
  m.NormalSum = x.NormalSum + y.NormalSum;
  m.NormalSecondMoment = x.NormalSecondMoment + y.NormalSecondMoment;
  m.Perimeter = std::max(0.0, x.Perimeter + y.Perimeter - 2.0 * sharedLength);
  return m;
}

Vector3 ClusterMoments::Centroid() const
{
  return this->Area > 0.0 ? Vector3(this->FirstMoment / this->Area) : Vector3::Zero();
}

PlaneFit ClusterMoments::FitPlane() const
{
  PlaneFit fit;
  if (!(this->Area > 0.0))
  {
    return fit;
  }
  const Eigen::Matrix3d covariance =
    this->SecondMoment - this->FirstMoment * this->FirstMoment.transpose() / this->Area;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  // Eigenvalues come in increasing order: column 0 is the plane normal.
  Vector3 normal = solver.eigenvectors().col(0);
  Vector3 major = solver.eigenvectors().col(2);
  if (!normal.allFinite() || !major.allFinite() || normal.squaredNorm() < 0.5)
  {
    return fit;
  }
  if (normal.dot(this->NormalSum) < 0.0)
  {
    normal = -normal;
  }
  major = (major - major.dot(normal) * normal).normalized();
  fit.Axes.col(0) = major;
  fit.Axes.col(1) = normal.cross(major);
  fit.Axes.col(2) = normal;
  fit.MeanSquaredDistance = std::max(0.0, solver.eigenvalues()[0]) / this->Area;
  return fit;
}

double ClusterMoments::OrientationError(const Vector3& n) const
{
  if (!(this->Area > 0.0))
  {
    return 0.0;
  }
  // sum w (1 - n.n_k)^2 = W - 2 n.S + n^T N n
  const double value = this->Area - 2.0 * n.dot(this->NormalSum) + n.dot(this->NormalSecondMoment * n);
  return std::max(0.0, value / this->Area);
}

double ClusterMoments::Irregularity() const
{
  if (!(this->Area > 0.0))
  {
    return 0.0;
  }
  return this->Perimeter * this->Perimeter / (4.0 * M_PI * this->Area);
}

} // namespace fcr
