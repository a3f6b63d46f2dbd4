#pragma once
/// @file LinkEstimator.h
/// @brief Estimates one link from sample point pairs (paper section 3.5): its transport vector,
/// its fractional visibility from rays between the pairs, and how wrong it may be.

#include "RadiositySettings.h"
#include "RayCaster.h"
#include "TransportElements.h"

namespace fcr
{

/// A cluster's self link: what it carries and how wrong leaving it unrefined may be.
struct SelfLinkEstimate
{
  /// A F_self: the cluster's area times its sampled self form factor.
  float Transfer = 0.0f;
  /// Per unit radiosity, the most the self transfer can be: A (1 - |S| / A).
  float ErrorFactor = 0.0f;
  std::int64_t Rays = 0;
};

struct LinkEstimate
{
  TransportLink Link;
  /// No sample pair exchanges light (facing away or all occluded): the link can be dropped.
  bool Empty = false;
  std::int64_t Rays = 0;
};

class LinkEstimator
{
public:
  static constexpr int MaximumSamples = 256;

  /// `elements` must carry `samples` sample points per element. `volumeClustering`: links from
  /// volume clusters carry their mean radiosity (RadiositySettings::VolumeClustering).
  LinkEstimator(const TransportElements& elements, const RayCaster& rays, int samples, TransferMode mode,
    std::uint64_t seed, bool volumeClustering = false);

  /// Light arriving at `receiver` from `source` (two different elements), from sample pairs
  /// (x on the receiver, y on the source). Where one end is flat, the kernel per sample point
  /// of the other end is the exact point-to-triangle form factor over the flat end, divided by
  /// its area (bounded however close the surfaces come); otherwise the point-to-point kernel
  ///   K = max(0, n_x . w) max(0, -n_y . w) / (pi r^2), w the unit direction from x to y.
  /// Rays between the pairs give the visibility. The transport vector points along the
  /// centroids and is scaled so the vector transfer between the elements' mean normals equals
  /// the pairs' mean kernel (for a scattered receiver, |S| / A < 0.5, its samples' own clipped
  /// cosines take the place of its mean normal; where they barely face each other, the point
  /// form from a face and from a cluster a mean-radiosity link as from a volume cluster, below);
  /// its form factor never exceeds min(1, A_source / A_receiver), and no face may receive more
  /// than the source's radiosity. The error factor, times the source's radiosity, is the
  /// link's error in power (BFA):  A_r A_s (max K - min K + mean |vector prediction - K|),
  /// where the vector's prediction at each receiver sample uses that sample's own normal.
  ///
  /// With volume clustering, a link from a volume cluster (and always, a link from a face
  /// cluster whose mean normal and the receiver's barely face each other, where m^T P nearly
  /// vanishes though the samples see light) instead carries m = g d, d the
  /// direction the light arrives from, and delivers E = v m B to the receiver, B the cluster's
  /// mean radiosity (its scalar power over its area): the cluster's faces' orientations enter
  /// through the sampled kernel, not through a power vector that cancels over a closed or
  /// scattered cluster. g makes the receiver's samples, each clipped by its own normal as the
  /// faces will be, receive the pairs' mean kernel; g v <= 1, so no face receives more than B.
  LinkEstimate Estimate(Index receiver, Index source) const;

  /// For a cluster's self link: A times its self form factor, sampled over pairs of its own
  /// points and at most 1 - |S| / A (what does not leave through the cluster's opening, exact
  /// for a spherical cap). The error factor is A times that bound wherever some pair faces
  /// another (the cluster folds towards itself), not the sample: the self light hides in the
  /// few pairs across the fold, and pairs that all missed them closed self links for good;
  /// in a black room a torus sent itself 2.3% of its emission instead of 12.6%
  /// (Documentation/solver.md, "Self links"). Where no pair faces another (a convex cluster)
  /// it is the sample. Volume clusters get the largest float: their self links are always refined.
  SelfLinkEstimate SelfLink(Index element) const;

private:
  const TransportElements& Elements;
  const RayCaster& Rays;
  const int Samples;
  const TransferMode Mode;
  const std::uint64_t Seed;
  const bool VolumeClustering;
};

} // namespace fcr
