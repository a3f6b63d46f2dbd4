#pragma once
/// @file SurfaceSampling.h
/// @brief Random numbers and the two samplings of the Monte Carlo reference: uniform points on a
/// triangle and cosine-weighted directions over a hemisphere.

#include "TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace fcr
{

/// One independent random stream per (seed, face, side), so a face's estimate depends neither
/// on the order faces are visited in nor on the number of threads.
inline std::mt19937_64 FaceStream(std::uint64_t seed, Index face, int side)
{
  const auto f = static_cast<std::uint64_t>(face);
  std::seed_seq words{ static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
    static_cast<std::uint32_t>(f), static_cast<std::uint32_t>(f >> 32), static_cast<std::uint32_t>(side > 0 ? 1 : 2) };
  return std::mt19937_64(words);
}

/// Uniform in [0, 1) from the top 53 bits: the same numbers on every platform (the standard
/// distributions' algorithms are left to the library).
inline double Uniform01(std::mt19937_64& random)
{
  return static_cast<double>(random() >> 11) * 0x1.0p-53;
}

/// A point uniformly distributed by area on the triangle abc, from two uniform numbers.
inline Vector3 UniformPointOnTriangle(const Vector3& a, const Vector3& b, const Vector3& c, double u1, double u2)
{
  const double s = std::sqrt(u1);
  return (1.0 - s) * a + s * (1.0 - u2) * b + s * u2 * c;
}

/// A unit direction around the unit normal n with density cos(theta) / pi (Malley's method:
/// a uniform point on the unit disk lifted onto the hemisphere).
inline Vector3 CosineDirection(const Vector3& n, double u1, double u2)
{
  const Vector3 t = n.unitOrthogonal();
  const Vector3 b = n.cross(t);
  const double r = std::sqrt(u1);
  const double phi = 2.0 * M_PI * u2;
  return r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0, 1.0 - u1)) * n;
}

} // namespace fcr
