#include "FormFactorClosure.h"

#include "SceneRandom.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

namespace fcr
{

namespace
{

constexpr double Pi = 3.14159265358979323846;
constexpr double LargestRaise = 0.25;

double Fraction(double x)
{
  return x - std::floor(x);
}

/// A unit vector perpendicular to n.
Vector3 Perpendicular(const Vector3& n)
{
  const Vector3 axis = std::abs(n.x()) < 0.6 ? Vector3::UnitX() : Vector3::UnitY();
  return n.cross(axis).normalized();
}

double ClosureChange(double formFactorSum, bool enclosed)
{
  if (!(formFactorSum >= 0.0))
  {
    return 0.0;
  }
  const double target = enclosed ? 1.0 : std::min(formFactorSum, 1.0);
  // Raised by at most a quarter of what it has: a sum far below 1 is light the links miss (a
  // face hidden under a block, a floor beside a box standing on it), not sampling error.
  return std::min(target - formFactorSum, LargestRaise * formFactorSum);
}

} // namespace

double ClosureFactorFromSums(
  double formFactorSum, double boundSum, double squareSum, double largestBound, bool enclosed, bool squared)
{
  const double change = ClosureChange(formFactorSum, enclosed);
  if (change == 0.0 || !(boundSum > 0.0) || !(squareSum > 0.0))
  {
    return 0.0;
  }
  if (!squared)
  {
    return std::clamp(change / boundSum, -1.0, 1.0);
  }
  const double factor = change / squareSum;
  return std::abs(factor) * largestBound <= 1.0 ? factor : std::numeric_limits<double>::quiet_NaN();
}

double ClosureFactor(double formFactorSum, std::vector<double>& bounds, bool enclosed, bool squared)
{
  const double change = ClosureChange(formFactorSum, enclosed);
  const double need = std::abs(change);
  bounds.erase(std::remove_if(bounds.begin(), bounds.end(), [](double b) { return !(b > 0.0); }), bounds.end());
  if (!(need > 0.0) || bounds.empty())
  {
    return 0.0;
  }
  if (!squared)
  {
    // Every link moves by the same share of its bound, at most all of it.
    double total = 0.0;
    for (double b : bounds)
    {
      total += b;
    }
    return std::clamp(change / total, -1.0, 1.0);
  }
  // Water filling: the k largest bounds move by their whole bound, the rest by s b^2, for the
  // smallest k at which the rest stay below their bounds.
  std::sort(bounds.begin(), bounds.end(), std::greater<double>());
  const std::size_t n = bounds.size();
  std::vector<double> squaresAfter(n + 1, 0.0);
  for (std::size_t i = n; i-- > 0;)
  {
    squaresAfter[i] = squaresAfter[i + 1] + bounds[i] * bounds[i];
  }
  double saturated = 0.0;
  for (std::size_t k = 0; k < n; ++k)
  {
    const double factor = (need - saturated) / squaresAfter[k];
    if (factor * bounds[k] <= 1.0)
    {
      return change > 0.0 ? factor : -factor;
    }
    saturated += bounds[k];
  }
  const double infinite = std::numeric_limits<double>::infinity();
  return change > 0.0 ? infinite : -infinite;
}

bool IsEnclosed(const TransportElements& elements, Index e, const RayCaster& caster, std::uint64_t seed,
  std::int64_t& rays)
{
  const int samples = elements.SamplesPerElement;
  const bool twoSided = elements[TransportElements::Root].Kind == ElementKind::BothSides;
  const Eigen::Vector3f* points = elements.SamplePoints(e);
  const Eigen::Vector3f* normals = elements.SampleNormals(e);
  // Rays start a hair in front of the surface, so they cannot meet the face they start on.
  const double offset = 1e-7 * std::max(elements[TransportElements::Root].Radius, 1e-300);
  // R2 lattice over the unit square, shifted per element, mapped to cosine-weighted directions.
  constexpr double alpha1 = 0.7548776662466927, alpha2 = 0.5698402909980532;
  SceneRandom random(seed ^ (static_cast<std::uint64_t>(e) * 0x9E3779B97F4A7C15ull));
  const double shift1 = random.Uniform(), shift2 = random.Uniform();
  // In packets (RayCaster::ClosestHits): the answer is that of the rays one by one, and `rays`
  // counts every ray of a packet traced. At a million faces the probes took a third less CPU.
  constexpr int Packet = 16;
  std::array<Vector3, Packet> origins, directions;
  std::array<RayHit, Packet> hits;
  for (int first = 0; first < ClosureProbeRays; first += Packet)
  {
    int count = 0;
    for (int k = first; k < std::min(ClosureProbeRays, first + Packet); ++k)
    {
      const Vector3 n = normals[k % samples].cast<double>();
      if (!(n.squaredNorm() > 0.0))
      {
        continue;
      }
      const double u = Fraction(0.5 + k * alpha1 + shift1), v = Fraction(0.5 + k * alpha2 + shift2);
      const double radius = std::sqrt(u), angle = 2.0 * Pi * v;
      const Vector3 t = Perpendicular(n), b = n.cross(t);
      directions[count] =
        radius * std::cos(angle) * t + radius * std::sin(angle) * b + std::sqrt(std::max(0.0, 1.0 - u)) * n;
      origins[count] = points[k % samples].cast<double>() + offset * n;
      ++count;
    }
    rays += count;
    caster.ClosestHits(count, origins.data(), directions.data(), hits.data());
    for (int i = 0; i < count; ++i)
    {
      // The back of a one-sided face sends nothing, so what it covers is not light the links
      // miss: the leaves of a tree of one-sided triangles see each other's backs, and closing
      // their sums to 1 doubled the error there (L1 4.6% -> 8.8% against the Monte Carlo answer).
      if (!hits[i].Hit() || (!twoSided && elements.FaceNormal(hits[i].Face).dot(directions[i]) >= 0.0))
      {
        return false;
      }
    }
  }
  return true;
}

} // namespace fcr
