#pragma once
/// @file FormFactorClosure.h
/// @brief Closure of the form factors: a receiver's form factors sum to the part of its
/// hemisphere that the scene covers, 1 where it is enclosed (view-factor closure, as thermal
/// radiation codes enforce it).
///
/// Each link's form factor is an estimate from a few sample pairs, accepted while its error is
/// below Epsilon; over a receiver's links those errors add up to several percent (in a closed
/// cube room at Epsilon 1e-4 the faces' sums ranged from 0.86 to 1.13). With high reflectance the
/// light goes round many times and the largest sums win: the room's brightness follows the
/// dominant eigenvalue of the estimated transport, not its mean, and at rho 0.95 a sum 0.5% too
/// high makes the room 9% too bright. So every leaf gets a scale for the irradiance it receives:
/// where probe rays from it all meet the scene (it is enclosed), the one that makes its form
/// factors sum to 1; elsewhere one that only keeps the sum from exceeding 1.

#include "RayCaster.h"
#include "TransportElements.h"

#include <cstdint>

namespace fcr
{

/// Probe rays per leaf, cosine-distributed over the hemispheres of its sample points.
constexpr int ClosureProbeRays = 32;

/// The scale of a leaf whose form factors sum to `formFactorSum`; `enclosed`: every probe ray
/// from it met the scene. 1 / sum, within [1/4, 5/4]: a sum above 1 is always scaled down, one
/// below 1 (an enclosed leaf only) is raised by at most 25%, so that light its links miss near
/// a contact is not made up for by brightening all the rest.
double ClosureScale(double formFactorSum, bool enclosed);

/// Whether every one of ClosureProbeRays cosine-distributed rays from the element's sample
/// points meets a face of the scene; `rays` counts the rays cast.
bool IsEnclosed(const TransportElements& elements, Index e, const RayCaster& caster, std::uint64_t seed,
  std::int64_t& rays);

} // namespace fcr
