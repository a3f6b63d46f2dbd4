#include "PointTriangleFormFactor.h"

#include <array>
#include <cmath>

namespace fcr
{

double PointTriangleFormFactor(const Vector3& x, const Vector3& n, const Vector3& a, const Vector3& b, const Vector3& c)
{
  // Clip the triangle to the half-space in front of x (Sutherland-Hodgman; at most 4 corners).
  const std::array<Vector3, 3> corners{ a - x, b - x, c - x };
  std::array<Vector3, 4> polygon;
  int count = 0;
  for (int i = 0; i < 3; ++i)
  {
    const Vector3& p = corners[i];
    const Vector3& q = corners[(i + 1) % 3];
    const double dp = p.dot(n), dq = q.dot(n);
    if (dp > 0.0)
    {
      polygon[count++] = p;
    }
    if ((dp > 0.0) != (dq > 0.0) && count < 4)
    {
      const double t = dp / (dp - dq);
      polygon[count++] = p + t * (q - p);
    }
  }
  if (count < 3)
  {
    return 0.0;
  }
  double sum = 0.0;
  for (int i = 0; i < count; ++i)
  {
    const double lp = polygon[i].norm(), lq = polygon[(i + 1) % count].norm();
    if (!(lp > 0.0) || !(lq > 0.0))
    {
      continue;
    }
    const Vector3 u = polygon[i] / lp, v = polygon[(i + 1) % count] / lq;
    const Vector3 g = u.cross(v);
    const double s = g.norm();
    if (s > 0.0)
    {
      sum += std::atan2(s, u.dot(v)) * g.dot(n) / s;
    }
  }
  constexpr double twoPi = 6.28318530717958647692;
  return std::min(1.0, std::abs(sum) / twoPi);
}

} // namespace fcr
