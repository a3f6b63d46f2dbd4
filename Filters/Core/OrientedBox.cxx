#include "OrientedBox.h"

#include <algorithm>
#include <cmath>

namespace fcr
{
namespace
{
OrientedBox FromIntervals(const Eigen::Matrix3d& axes, const Vector3& lo, const Vector3& hi)
{
  OrientedBox box;
  box.Axes = axes;
  box.HalfExtents = 0.5 * (hi - lo);
  box.Center = axes * (0.5 * (hi + lo));
  return box;
}
} // namespace

OrientedBox OrientedBox::AroundTriangle(
  const Eigen::Matrix3d& axes, const Vector3& a, const Vector3& b, const Vector3& c)
{
  const Vector3 pa = axes.transpose() * a;
  const Vector3 pb = axes.transpose() * b;
  const Vector3 pc = axes.transpose() * c;
  return FromIntervals(axes, pa.cwiseMin(pb).cwiseMin(pc), pa.cwiseMax(pb).cwiseMax(pc));
}

void OrientedBox::Project(const Vector3& direction, double& lo, double& hi) const
{
  const double center = direction.dot(this->Center);
  const double radius = (this->Axes.transpose() * direction).cwiseAbs().dot(this->HalfExtents);
  lo = center - radius;
  hi = center + radius;
}

OrientedBox OrientedBox::AroundBoxes(const Eigen::Matrix3d& axes, const OrientedBox& x, const OrientedBox& y)
{
  Vector3 lo, hi;
  for (int i = 0; i < 3; ++i)
  {
    double xlo, xhi, ylo, yhi;
    x.Project(axes.col(i), xlo, xhi);
    y.Project(axes.col(i), ylo, yhi);
    lo[i] = std::min(xlo, ylo);
    hi[i] = std::max(xhi, yhi);
  }
  return FromIntervals(axes, lo, hi);
}

bool OrientedBox::Contains(const Vector3& p, double tolerance) const
{
  const Vector3 local = this->Axes.transpose() * (p - this->Center);
  return (local.cwiseAbs() - this->HalfExtents).maxCoeff() <= tolerance;
}

} // namespace fcr
