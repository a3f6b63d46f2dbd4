#include "LinkEstimator.h"

#include "PointTriangleFormFactor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace fcr
{

namespace
{

constexpr double Pi = 3.14159265358979323846;

std::uint64_t Mix(std::uint64_t x)
{
  x ^= x >> 33;
  x *= 0xFF51AFD7ED558CCDull;
  x ^= x >> 33;
  x *= 0xC4CEB9FE1A85EC53ull;
  x ^= x >> 33;
  return x;
}

std::uint64_t Hash(std::uint64_t seed, Index a, Index b, std::uint64_t salt)
{
  return Mix(seed ^ Mix(static_cast<std::uint64_t>(a) * 0x9E3779B97F4A7C15ull ^
                        Mix(static_cast<std::uint64_t>(b) + 0x632BE59BD9B4E019ull * (salt + 1))));
}

/// A fixed pairing of receiver and source samples, shuffled so that the two lattices do not
/// line up.
void Pairing(int count, std::uint64_t seed, std::array<int, LinkEstimator::MaximumSamples>& order)
{
  std::iota(order.begin(), order.begin() + count, 0);
  for (int i = count - 1; i > 0; --i)
  {
    seed = Mix(seed + 0x9E3779B97F4A7C15ull);
    const int j = static_cast<int>(seed % static_cast<std::uint64_t>(i + 1));
    std::swap(order[i], order[j]);
  }
}

/// A cluster whose mean normal is shorter than this (|S| / A: its faces point every way, as the
/// leaves of a tree or a pile of pebbles) receives along a calibration on its samples' clipped
/// cosines, mean max(0, n_k . d), not along its mean normal: the post-processing shades each
/// face by max(n_f . E, 0), which for scattered faces adds far more than the mean normal's
/// cosine allows, and the tree's leaves in a closed room came out 16% too bright (per-face L2
/// 0.106). For a flat receiver the two calibrations agree; for smooth curved ones (a torus
/// patch) the clipped one fell short where light arrives from several sides, and the closed
/// torus room lost 0.5% of its light (Documentation/solver.md, "Scattered receivers").
constexpr double ScatteredNormalLength = 0.5;

/// The emission the link's visible pairs see (kernel-weighted), over `meanEmission`: the mean at the
/// source's samples (face clusters), or over the whole source (volume clusters, HRVC).
float EmissionWeight(double emittingKernelSum, double kernelSum, double meanEmission)
{
  return meanEmission > 0.0 && kernelSum > 0.0 ? static_cast<float>(emittingKernelSum / (kernelSum * meanEmission)) : 1.0f;
}

} // namespace

LinkEstimator::LinkEstimator(const TransportElements& elements, const RayCaster& rays, int samples, TransferMode mode,
  std::uint64_t seed, bool volumeClustering)
  : Elements(elements)
  , Rays(rays)
  , Samples(std::clamp(samples, 1, MaximumSamples))
  , Mode(mode)
  , Seed(seed)
  , VolumeClustering(volumeClustering)
{
}

LinkEstimate LinkEstimator::Estimate(Index receiver, Index source) const
{
  const int n = this->Samples;
  std::array<Vector3, MaximumSamples> x, nx, y, ny;
  std::array<int, MaximumSamples> order;
  // Each element's own samples, paired differently for every link.
  const Eigen::Vector3f *rp = this->Elements.SamplePoints(receiver), *rn = this->Elements.SampleNormals(receiver);
  const Eigen::Vector3f *sp = this->Elements.SamplePoints(source), *sn = this->Elements.SampleNormals(source);
  const std::int32_t* sf = this->Elements.SampleFaces(source);
  for (int k = 0; k < n; ++k)
  {
    x[k] = rp[k].cast<double>();
    nx[k] = rn[k].cast<double>();
    y[k] = sp[k].cast<double>();
    ny[k] = sn[k].cast<double>();
  }
  Pairing(n, Hash(this->Seed, receiver, source, 2), order);

  const TransportElement& r = this->Elements[receiver];
  const TransportElement& s = this->Elements[source];
  LinkEstimate estimate;
  estimate.Link.Source = source;
  if (r.Area <= 0.0 || s.Area <= 0.0)
  {
    estimate.Empty = true;
    return estimate;
  }
  const Vector3 meanNormalR = r.NormalSum / r.Area, meanNormalS = s.NormalSum / s.Area;

  // Where one end is flat (a face or sub-face), integrate over it exactly per sample point of
  // the other end (the kernel is symmetric, so either end may be the flat one): bounded where
  // surfaces meet, and free of the point-to-point estimate's heavy tail there.
  const bool flatSource = !s.IsCluster(), flatReceiver = !flatSource && !r.IsCluster();
  std::array<Vector3, 3> flat;
  Vector3 flatNormal = Vector3::Zero();
  double flatArea = 0.0;
  if (flatSource || flatReceiver)
  {
    const Index e = flatSource ? source : receiver;
    flat = this->Elements.Corners(e);
    flatNormal = this->Elements[e].Side * this->Elements.FaceNormal(this->Elements[e].Node);
    flatArea = this->Elements[e].Area;
  }

  const bool volumeSource = this->VolumeClustering && s.Kind == ElementKind::VolumeCluster;
  // A source whose samples all lie on faces of one emission sends it as it is.
  const bool evenEmission = s.EvenEmission && !volumeSource;
  const double sampledEmission = s.SampledEmission;
  std::array<double, MaximumSamples> kernels;
  double sum = 0.0, unoccludedSum = 0.0;
  double lowest = std::numeric_limits<double>::infinity(), highest = 0.0;
  int facing = 0, visible = 0;
  Vector3 directionSum = Vector3::Zero();
  Vector3 lightDirection = Vector3::Zero(); // kernel-weighted: where the light comes from
  double emissionSeen = 0.0;                 // kernel-weighted emission of the visible source samples
  // First the kernel of every pair as if nothing blocked it, then the rays of the facing pairs,
  // all together (RayCaster::OccludedSegments), then the sums in the pairs' order.
  std::array<double, MaximumSamples> unoccluded;
  std::array<Vector3, MaximumSamples> directions; // unit, receiver sample to source sample
  std::array<Vector3, MaximumSamples> from, to;
  std::array<bool, MaximumSamples> blocked;
  int cast = 0;
  for (int k = 0; k < n; ++k)
  {
    const Vector3& p = x[k];
    const Vector3& q = y[order[k]];
    const Vector3 d = q - p;
    const double r2 = d.squaredNorm();
    directions[k] = r2 > 0.0 ? Vector3(d / std::sqrt(r2)) : Vector3::Zero();
    directionSum += directions[k];
    double kernel = 0.0;
    if (flatSource || flatReceiver)
    {
      // The point of the other end, and whether it lies in front of the flat one.
      const Vector3& point = flatSource ? p : q;
      const Vector3& normal = flatSource ? nx[k] : ny[order[k]];
      if ((point - flat[0]).dot(flatNormal) > 0.0)
      {
        kernel = PointTriangleFormFactor(point, normal, flat[0], flat[1], flat[2]) / flatArea;
      }
    }
    else if (r2 > 0.0)
    {
      const Vector3& w = directions[k];
      const double cosR = nx[k].dot(w), cosS = -ny[order[k]].dot(w);
      kernel = cosR > 0.0 && cosS > 0.0 ? cosR * cosS / (Pi * r2) : 0.0;
    }
    unoccluded[k] = kernel;
    if (kernel > 0.0)
    {
      from[cast] = p;
      to[cast] = q;
      ++cast;
    }
  }
  this->Rays.OccludedSegments(cast, from.data(), to.data(), blocked.data());
  for (int k = 0, ray = 0; k < n; ++k)
  {
    double kernel = unoccluded[k];
    if (kernel > 0.0)
    {
      ++facing;
      ++estimate.Rays;
      unoccludedSum += kernel;
      if (blocked[ray++])
      {
        kernel = 0.0;
      }
      else
      {
        ++visible;
        lightDirection += kernel * directions[k];
        if (!evenEmission)
        {
          emissionSeen += kernel * this->Elements.Materials.Emission[sf[order[k]]].mean();
        }
      }
    }
    kernels[k] = kernel;
    sum += kernel;
    lowest = std::min(lowest, kernel);
    highest = std::max(highest, kernel);
  }
  if (visible == 0)
  {
    // Two flat elements are integrated exactly per point: if none faces the other, there is
    // nothing to see. Otherwise the link stays, carrying nothing, with the error of what the
    // blocked pairs would carry (a shadow the samples fell into entirely) or, where no pair
    // even faced (clusters straddling each other's planes), of the form factor the elements'
    // distance allows.
    if (facing == 0 && !r.IsCluster() && !s.IsCluster())
    {
      estimate.Empty = true;
      return estimate;
    }
    double bound = unoccludedSum / n * s.Area;
    if (facing == 0)
    {
      // None of n pairs faced: the share of pairs that do is, with high probability, below
      // about 1 / (n + 1) (for a share p, all n miss with probability (1 - p)^n), so the form
      // factor the distance allows is scaled by it rather than taken whole, which made the front
      // and back sides of two-sided surfaces refine each other down to single faces.
      const double gapDistance = std::max(0.0, (s.Centroid - r.Centroid).norm() - r.Radius - s.Radius);
      bound = std::min(std::min(1.0, s.Area / r.Area), s.Area / (Pi * gapDistance * gapDistance)) / (n + 1);
    }
    estimate.Link.Visibility = 0.0f;
    estimate.Link.PartlyOccluded = facing > 0;
    estimate.Link.ErrorFactor = static_cast<float>(r.Area * bound);
    return estimate;
  }
  const double mean = sum / n;
  const double visibility = static_cast<double>(visible) / facing;
  const double formFactorLimit = std::min(1.0, s.Area / r.Area);
  TransportLink& link = estimate.Link;
  // What the link delivers per unit radiosity (the scalar form's; the vector forms below set
  // theirs from their own prediction at the receiver's samples).
  link.FormFactor = static_cast<float>(std::min(s.Area * mean, formFactorLimit));
  link.PartlyOccluded = visible < facing;
  if (s.IsCluster() && !volumeSource)
  {
    // What the pairs saw at each of the source's samples: the gather weighs the light the
    // cluster reflects by it (TransportLink::SourceKernels).
    std::array<double, SourceKernelShares> shares{};
    for (int k = 0; k < n; ++k)
    {
      shares[order[k] % SourceKernelShares] += kernels[k];
    }
    const double largest = *std::max_element(shares.begin(), shares.end());
    for (int i = 0; i < SourceKernelShares; ++i)
    {
      link.SourceKernels[i] = static_cast<std::uint8_t>(std::lround(255.0 * shares[i] / largest));
    }
  }

  // The mean over the receiver's samples of their cosine towards `direction`, clipped at 0: how
  // the faces they stand for will be shaded by light from there.
  auto clippedCosine = [&](const Vector3& direction) {
    double clipped = 0.0;
    for (int k = 0; k < n; ++k)
    {
      clipped += std::max(0.0, nx[k].dot(direction));
    }
    return clipped / n;
  };

  // The source's mean radiosity along the light's direction, calibrated on the receiver's
  // samples clipped by their own normals (see Estimate's documentation).
  auto meanRadiosityLink = [&](double emissionWeight) {
    const Vector3 centroids = s.Centroid - r.Centroid;
    const Vector3 direction = lightDirection.norm() > 0.0 ? Vector3(lightDirection.normalized())
      : centroids.norm() > 0.0                             ? Vector3(centroids.normalized())
                                                           : Vector3::UnitZ();
    const double clipped = clippedCosine(direction);
    const double kernel = std::min(mean, formFactorLimit / s.Area);
    const double excess = mean - kernel;
    const double gain = std::min(s.Area * kernel / (visibility * std::max(clipped, 0.05)), 1.0 / visibility);
    link.Transport = gain * direction;
    link.Visibility = static_cast<float>(visibility);
    link.CarriesMeanRadiosity = true;
    link.EmissionWeight = static_cast<float>(emissionWeight);
    double shadingError = 0.0, deliveredSum = 0.0;
    for (int k = 0; k < n; ++k)
    {
      const double predicted = visibility * std::max(0.0, nx[k].dot(direction)) * gain / s.Area;
      shadingError += std::abs(predicted - kernels[k]);
      deliveredSum += predicted;
    }
    shadingError /= n;
    link.FormFactor = static_cast<float>(s.Area * deliveredSum / n);
    link.ErrorFactor = static_cast<float>(r.Area * s.Area * ((highest - lowest) + shadingError + excess));
    return estimate;
  };
  if (volumeSource)
  {
    return meanRadiosityLink(EmissionWeight(emissionSeen, sum, s.Emission.mean()));
  }

  if (this->Mode == TransferMode::Scalar)
  {
    link.Transport = Vector3(std::min(s.Area * mean, formFactorLimit), 0.0, 0.0);
    link.Visibility = 1.0f;
    link.EmissionWeight = evenEmission ? 1.0f : EmissionWeight(emissionSeen, sum, sampledEmission);
    link.ErrorFactor = static_cast<float>(r.Area * (s.Area * (highest - lowest) + std::max(0.0, s.Area * mean - formFactorLimit)));
    return estimate;
  }

  // The direction the light arrives from (kernel-weighted over the pairs), not the centroids':
  // for a face at the foot of a tall wall the centroid direction nearly grazes the wall, and
  // calibrating along it would ask for an enormous vector.
  const Vector3 centroids = s.Centroid - r.Centroid;
  const double distance = centroids.norm();
  Vector3 direction = lightDirection.norm() > 0.0 ? Vector3(lightDirection.normalized())
    : distance > 0.0                                ? Vector3(centroids / distance)
    : directionSum.norm() > 0.0                     ? Vector3(directionSum.normalized())
                                                    : Vector3::UnitZ();
  const double facingProduct = meanNormalR.dot(direction) * -meanNormalS.dot(direction);
  // The form factor is bounded as reciprocity asks (the receiver cannot take more than the
  // source sends). A sampled mean above the bound is a sign of too few samples near a close
  // pair: the link carries the bound, and the excess counts as error so it gets refined.
  const double kernel = std::min(mean, formFactorLimit / s.Area);
  const double excess = mean - kernel;
  link.EmissionWeight = evenEmission ? 1.0f : EmissionWeight(emissionSeen, sum, sampledEmission);
  double scale2 = 0.0; // |m|^2
  const double lengthR = meanNormalR.norm(), lengthS = meanNormalS.norm();
  if (lengthR > 0.05 && lengthS > 0.05 && facingProduct > 0.1 * lengthR * lengthS)
  {
    // Calibrated: between the mean normals the vector delivers exactly the sampled mean, so
    // the area-weighted mean over the receiver's faces is unbiased; max(n . E, 0) then shades
    // each face by its own orientation. A scattered receiver (ScatteredNormalLength) is
    // calibrated on its samples' own clipped cosines instead, as the faces will be shaded.
    // (Where both mean normals face away, facingProduct > 0 though, the mean normal's stays.)
    const double meanCosine = meanNormalR.dot(direction);
    const double receiverCosine = meanCosine > 0.0 && lengthR < ScatteredNormalLength
      ? std::max(meanCosine, clippedCosine(direction))
      : meanCosine;
    scale2 = kernel / (visibility * receiverCosine * -meanNormalS.dot(direction));
  }
  else if (s.IsCluster())
  {
    // The elements barely face each other on average (neighbours on a curved surface, the rim
    // of a cap seen from the side, closed or folded clusters): m^T P nearly vanishes though
    // the samples see light, and links like these sent a sphere's walls 3% too little. The
    // link carries the source's mean radiosity instead, as from a volume cluster.
    return meanRadiosityLink(link.EmissionWeight);
  }
  else if (distance > 0.0)
  {
    // A face barely facing a curved receiver (its power vector is exact: S = A n): the point
    // form; the shading error below says how far it is from the samples.
    direction = centroids / distance;
    scale2 = 1.0 / (Pi * distance * distance);
  }
  // A face along m receives |m|^2 |P| from a source of power vector P, and a leaf's |P| is at
  // most |S| max(B): |m|^2 |S| <= 1 keeps that within the source's radiosity.
  const double sourceLength = s.NormalSum.norm();
  if (sourceLength > 0.0)
  {
    scale2 = std::min(scale2, 1.0 / (visibility * sourceLength));
  }
  link.Transport = std::sqrt(scale2) * direction;
  link.Visibility = static_cast<float>(visibility);
  // What the vector delivers at each receiver sample, by that sample's own normal (as the
  // post-processing will shade it, clipped), against the sampled kernel there: the shading
  // error of the vector form over a curved or folded receiver.
  const double sourceTerm = std::max(0.0, -meanNormalS.dot(link.Transport));
  double shadingError = 0.0, deliveredSum = 0.0;
  for (int k = 0; k < n; ++k)
  {
    const double cosine = nx[k].dot(link.Transport);
    const double predicted = visibility * std::max(0.0, cosine) * sourceTerm;
    shadingError += std::abs(predicted - kernels[k]);
    deliveredSum += predicted;
  }
  shadingError /= n;
  link.FormFactor = static_cast<float>(s.Area * deliveredSum / n);

  link.ErrorFactor = static_cast<float>(r.Area * s.Area * ((highest - lowest) + shadingError + excess));
  return estimate;
}

SelfLinkEstimate LinkEstimator::SelfLink(Index element) const
{
  const TransportElement& e = this->Elements[element];
  SelfLinkEstimate estimate;
  if (e.Area <= 0.0)
  {
    return estimate;
  }
  if (e.Kind == ElementKind::VolumeCluster || e.Kind == ElementKind::BothSides)
  {
    // Separate pieces: a few samples can easily miss the pairs that see each other (a lamp
    // over a small object), so a volume cluster's self link is always refined.
    estimate.ErrorFactor = std::numeric_limits<float>::max();
    return estimate;
  }
  // Four times the samples of a link: a folded cluster's self transfer hides in the pairs that
  // cross the fold, and whether any pair faces another decides the error below. Only facing
  // pairs cast rays, so a convex cluster's pairs cost no rays at all.
  const int n = std::min(4 * this->Samples, MaximumSamples);
  std::array<Vector3, MaximumSamples> x, nx, y, ny;
  std::array<int, MaximumSamples> order;
  this->Elements.Sample(element, n, Hash(this->Seed, element, element, 3), x.data(), nx.data());
  this->Elements.Sample(element, n, Hash(this->Seed, element, element, 4), y.data(), ny.data());
  Pairing(n, Hash(this->Seed, element, element, 5), order);
  // The facing pairs' kernels, then their rays together (RayCaster::OccludedSegments).
  std::array<double, MaximumSamples> kernels;
  std::array<Vector3, MaximumSamples> from, to;
  std::array<bool, MaximumSamples> blocked;
  int cast = 0;
  for (int k = 0; k < n; ++k)
  {
    const Vector3 d = y[order[k]] - x[k];
    const double r2 = d.squaredNorm();
    if (!(r2 > 0.0))
    {
      continue;
    }
    const Vector3 w = d / std::sqrt(r2);
    const double cosR = nx[k].dot(w), cosS = -ny[order[k]].dot(w);
    if (cosR > 0.0 && cosS > 0.0)
    {
      kernels[cast] = cosR * cosS / (Pi * r2);
      from[cast] = x[k];
      to[cast] = y[order[k]];
      ++cast;
    }
  }
  this->Rays.OccludedSegments(cast, from.data(), to.data(), blocked.data());
  estimate.Rays = cast;
  double sum = 0.0;
  for (int i = 0; i < cast; ++i)
  {
    if (!blocked[i])
    {
      sum += kernels[i];
    }
  }
  // The light a cluster sends to itself never exceeds what does not leave through its
  // opening: F_self <= 1 - |S| / A. Near a fold the point pairs have a heavy tail; this keeps
  // one unlucky pair from claiming more.
  const double opening = std::max(0.0, 1.0 - e.NormalSum.norm() / e.Area);
  const double sampled = std::min(e.Area * sum / n, opening);
  estimate.Transfer = static_cast<float>(e.Area * sampled);
  // Where some pairs face each other the cluster folds towards itself, and the bound is its
  // error: the pairs across the fold are too few to trust the sample. Where none do it is
  // convex (a cap, the corner of a box), and the sample's zero stands.
  estimate.ErrorFactor = static_cast<float>(e.Area * (estimate.Rays > 0 ? opening : sampled));
  return estimate;
}

} // namespace fcr
