#pragma once
// Form factors with closed forms (Howell's catalogue; ../shared/DESIGN.md, "Answers nobody has
// to trust"), for the solver's tests to check against.

#include <cmath>

namespace fcr::analytic
{

/// Differential area facing a coaxial disk of radius r at height h: F = r^2 / (r^2 + h^2).
inline double PointToCoaxialDisk(double r, double h)
{
  return r * r / (r * r + h * h);
}

/// Parallel, directly opposed a x b rectangles at distance c (Howell C-11).
inline double ParallelRectangles(double a, double b, double c)
{
  const double X = a / c, Y = b / c;
  const double X2 = X * X, Y2 = Y * Y;
  return 2.0 / (M_PI * X * Y) *
    (std::log(std::sqrt((1.0 + X2) * (1.0 + Y2) / (1.0 + X2 + Y2))) + X * std::sqrt(1.0 + Y2) * std::atan(X / std::sqrt(1.0 + Y2)) +
      Y * std::sqrt(1.0 + X2) * std::atan(Y / std::sqrt(1.0 + X2)) - X * std::atan(X) - Y * std::atan(Y));
}

/// From a w x l rectangle to an h x l rectangle perpendicular to it along their common edge of
/// length l (Howell C-14).
inline double PerpendicularRectangles(double w, double h, double l)
{
  const double W = w / l, H = h / l;
  const double W2 = W * W, H2 = H * H, S = W2 + H2;
  const double a = (1.0 + W2) * (1.0 + H2) / (1.0 + S);
  const double b = std::pow(W2 * (1.0 + S) / ((1.0 + W2) * S), W2);
  const double c = std::pow(H2 * (1.0 + S) / ((1.0 + H2) * S), H2);
  return 1.0 / (M_PI * W) *
    (W * std::atan(1.0 / W) + H * std::atan(1.0 / H) - std::sqrt(S) * std::atan(1.0 / std::sqrt(S)) +
      0.25 * std::log(a * b * c));
}

/// Differential area under the corner of a parallel x by y rectangle at height c.
inline double PointUnderRectangleCorner(double x, double y, double c)
{
  const double X = x / c, Y = y / c;
  return 1.0 / (2.0 * M_PI) *
    (X / std::sqrt(1.0 + X * X) * std::atan(Y / std::sqrt(1.0 + X * X)) +
      Y / std::sqrt(1.0 + Y * Y) * std::atan(X / std::sqrt(1.0 + Y * Y)));
}

} // namespace fcr::analytic
