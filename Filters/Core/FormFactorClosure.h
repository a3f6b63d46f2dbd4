#pragma once
/// @file FormFactorClosure.h
/// @brief Closure of the form factors: a receiver's form factors sum to the part of its
/// hemisphere that the scene covers, 1 where it is enclosed (view-factor closure, as thermal
/// radiation codes enforce it).
///
/// Each link's form factor is an estimate from a few sample pairs, accepted while its error is
/// below Epsilon; over a receiver's links those errors add up to several percent (in a closed
/// cube room at Epsilon 1e-4 the faces' sums ranged from 0.86 to 1.14). With high reflectance the
/// light goes round many times and the largest sums win: the room's brightness follows the
/// dominant eigenvalue of the estimated transport, not its mean, and at rho 0.95 a sum 0.5% too
/// high makes the room 9% too bright. So every leaf's form factor sum is corrected: where probe
/// rays from it all meet the scene (it is enclosed) to 1; elsewhere only down to 1, if above.
/// The correction is shared among the leaf's links (its own and its ancestors') in proportion
/// to their error bounds squared, the least-squares adjustment when the bounds are the
/// uncertainties (standard deviations), and no link moves by more than its bound: links from
/// bright sources are refined until their bounds are small, so it is mostly the dim
/// neighbours' coarse links that move. Scaling all of a leaf's light instead (tried first) put
/// the error of those neighbours onto the lamp: in a room lit directly only, 2.6% more light
/// was absorbed than emitted (0.7% without closure). Sharing in proportion to the bounds
/// themselves (tried second) still gave the refined lamp links too much: with rho 0 everywhere
/// and a box in the room, 1.9% more light was absorbed than emitted (-0.2% now and without
/// the closure).

#include "RayCaster.h"
#include "TransportElements.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace fcr
{

/// Source closure (RadiositySolver::CloseSources). The sums above close what each leaf
/// receives; what it sends was left to the links, and where those lean low the light is lost
/// although every receiver's sum is 1: the closure moves the receivers' missing share onto the
/// links with the largest bounds, which at an emitting torus in a black room were the black
/// walls' coarse links (carrying nothing), so the torus lost 5.0% of its light to the
/// near-field links between its bumps, a sphere 1.1%. So each leaf's links (its own and its
/// ancestors') are also moved, by least squares on their bounds at the source, until what
/// they deliver comes to what its faces leave with (where the leaf is enclosed; elsewhere only
/// lowered, and raised by at most a quarter), alternately with the receivers' closure for
/// this many rounds, ending on the receivers (closing one side moves the other). A source
/// move never makes a link carry less than nothing. One round: the emitting torus -0.13%,
/// the sphere 0.00%; two rounds gave +0.10% and 0.00% for one more unit-radiosity gather
/// per refinement pass, and left a closed room's face sums up to 0.4% off 1 (0.00% now).
constexpr int SourceClosureRounds = 1;

/// The source closure moves only links into receivers whose mean normal is at least this long
/// (|S| / A): it delivers its light along each link's vector, shaded at the receiver's samples
/// one link at a time, which a curved receiver lit from several sides does not receive (the
/// faces clip the sum of the vectors). Moving them all made the per-face L2 of the tree of
/// one-sided leaves 0.082 (0.076 without the source closure; `TestSpaceFilling`), at 0.9 0.077.
constexpr double SourceClosureFlatness = 0.9;

/// Probe rays per leaf, cosine-distributed over the hemispheres of its sample points.
constexpr int ClosureProbeRays = 32;

/// With the closure, refinement judges a link as if its source's radiosity were at least this
/// fraction of its receiver's mean irradiance (the light the closure could move onto it). A
/// link's error is its source's radiosity times its form factor's error, so a link from a black
/// object was never refined: a closed black box stayed one link to the whole room, carrying
/// nothing, and every wall's form factor sum looked short by the box's share. The closure then
/// raised the sums with the other links' light: a closed room with a black box absorbed 9.6%
/// more than its lamp emitted (-0.3% with the floor; Room and contact scenes kept their link
/// counts within 1%). Not covered: receivers that reflect nothing (their irradiance is not
/// known from their power), so in a scene lit directly only, with rho 0 everywhere, the
/// closure still adds light behind an occluder (1.5% in the mesh-independence room).
constexpr double ClosureRadiosityFloor = 0.1;

/// The factor s of a leaf whose links' form factors sum to `formFactorSum`, their error bounds
/// (as form factors) being `bounds` (reordered), for which moving every link by
/// ClosureMove(s, bound, squared) closes the sum; `enclosed`: every probe ray from it met the scene.
/// The sum is moved to 1 where the leaf is enclosed, and down to 1 where it is above (never
/// physical); elsewhere it is left. It is raised by at most a quarter of itself (a sum far below
/// 1 is light its links miss, such as a face hidden under a block, not sampling error). When
/// even every link at its bound falls short, s is infinite: each link moves by its bound.
double ClosureFactor(double formFactorSum, std::vector<double>& bounds, bool enclosed, bool squared = true);

/// ClosureFactor from the sum of the bounds, the sum of their squares and the largest bound;
/// NaN where a link would reach its bound before the sum closes (then ClosureFactor needs the
/// bounds themselves).
double ClosureFactorFromSums(
  double formFactorSum, double boundSum, double squareSum, double largestBound, bool enclosed, bool squared = true);

/// How far a link of error bound `bound` moves its form factor for the factor s: s bound^2 (the
/// least-squares share when the bounds are standard deviations), or with `squared` false
/// s bound (the share of volume clustering, below); at most the bound itself.
inline double ClosureMove(double factor, double bound, bool squared = true)
{
  if (!(bound > 0.0) || factor == 0.0)
  {
    return 0.0;
  }
  const double move = std::min(std::abs(factor) * bound * (squared ? bound : 1.0), bound);
  return factor > 0.0 ? move : -move;
}

/// Whether every one of ClosureProbeRays cosine-distributed rays from the element's sample
/// points meets a face of the scene on a side that sends light (the front of a one-sided face,
/// either side of a two-sided one); `rays` counts the rays cast.
bool IsEnclosed(const TransportElements& elements, Index e, const RayCaster& caster, std::uint64_t seed,
  std::int64_t& rays);

} // namespace fcr
