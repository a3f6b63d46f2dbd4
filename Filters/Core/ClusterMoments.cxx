#include "ClusterMoments.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace fcr
{
namespace
{
Symmetric3 Outer(const Vector3& v)
{
  Symmetric3 m;
  m << v.x() * v.x(), v.x() * v.y(), v.x() * v.z(), v.y() * v.y(), v.y() * v.z(), v.z() * v.z();
  return m;
}

Eigen::Matrix3d Expand(const Symmetric3& m)
{
  Eigen::Matrix3d full;
  full << m[0], m[1], m[2], m[1], m[3], m[4], m[2], m[4], m[5];
  return full;
}

/// n^T M n for a packed symmetric M.
double Quadratic(const Symmetric3& m, const Vector3& n)
{
  return m[0] * n.x() * n.x() + m[3] * n.y() * n.y() + m[5] * n.z() * n.z() +
    2.0 * (m[1] * n.x() * n.y() + m[2] * n.x() * n.z() + m[4] * n.y() * n.z());
}

/// A unit vector spanning the null space of a symmetric matrix of rank 2, from the largest cross
/// product of two of its rows; false when the rank is below 2 (a repeated eigenvalue).
bool NullVector(const Eigen::Matrix3d& m, Vector3& out)
{
  const Vector3 c[3] = { m.row(0).cross(m.row(1)), m.row(0).cross(m.row(2)), m.row(1).cross(m.row(2)) };
  int best = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (c[i].squaredNorm() > c[best].squaredNorm())
    {
      best = i;
    }
  }
  const double scale = m.cwiseAbs().maxCoeff();
  if (!(c[best].squaredNorm() > 1e-20 * scale * scale * scale * scale))
  {
    return false;
  }
  out = c[best].normalized();
  return true;
}
} // namespace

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
  m.SecondMoment = (m.Area / 12.0) * (Outer(a) + Outer(b) + Outer(c) + Outer(sum));
  const Vector3 n = doubleAreaNormal / doubleArea;
  m.NormalSum = m.Area * n;
  m.NormalSecondMoment = m.Area * Outer(n);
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

Eigen::Matrix3d ClusterMoments::Covariance() const
{
  if (!(this->Area > 0.0))
  {
    return Eigen::Matrix3d::Zero();
  }
  return Expand(this->SecondMoment) - this->FirstMoment * this->FirstMoment.transpose() / this->Area;
}

PlaneFit ClusterMoments::FitPlane(bool principalAxes) const
{
  PlaneFit fit;
  if (!(this->Area > 0.0))
  {
    return fit;
  }
  const Eigen::Matrix3d covariance = this->Covariance();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  Vector3 normal;
  Vector3 major;
  double smallest;
  if (!principalAxes)
  {
    solver.computeDirect(covariance, Eigen::EigenvaluesOnly);
    smallest = solver.eigenvalues()[0];
    if (!NullVector(covariance - smallest * Eigen::Matrix3d::Identity(), normal))
    {
      principalAxes = true; // a repeated smallest eigenvalue: let the full solver pick
    }
    else
    {
      major = normal.unitOrthogonal();
    }
  }
  if (principalAxes)
  {
    solver.computeDirect(covariance);
    // Eigenvalues come in increasing order: column 0 is the plane normal.
    normal = solver.eigenvectors().col(0);
    major = solver.eigenvectors().col(2);
    smallest = solver.eigenvalues()[0];
  }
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
  fit.MeanSquaredDistance = std::max(0.0, smallest) / this->Area;
  return fit;
}

double ClusterMoments::OrientationError(const Vector3& n) const
{
  if (!(this->Area > 0.0))
  {
    return 0.0;
  }
  // sum w (1 - n.n_k)^2 = W - 2 n.S + n^T N n
  const double value = this->Area - 2.0 * n.dot(this->NormalSum) + Quadratic(this->NormalSecondMoment, n);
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
