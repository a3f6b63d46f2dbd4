#pragma once
/// @file MonteCarloReference.h
/// @brief An unbiased Monte Carlo estimate of every face's radiosity, with its standard error:
/// the reference other methods are measured against (DESIGN.md, "Monte Carlo reference").
///
/// For face f, B_f = e_f + rho_f H_f, H_f the irradiance averaged over the face. Each path
/// starts at a uniform point x0 of f and estimates the irradiance there:
///
///   H(x0) = D(x0) + rho1 D(x1) + rho1 rho2 D(x2) + ...
///
/// D(xk) the direct irradiance at vertex k, x(k+1) where a cosine-weighted ray from xk first
/// meets the scene (with that density each bounce weighs exactly rho). D is estimated twice
/// and the two combined by multiple importance sampling (Veach's power heuristic): by
/// next-event estimation (one point on the emitters drawn by emitted power, and a shadow ray)
/// and by the emission the bounce ray meets. Neither alone is enough: next-event estimation
/// has unbounded variance where surfaces meet at a corner (1/r^2 near the edge), the bounce
/// rays are noisy under small lamps. Each light path is counted once, with weights that sum to
/// one. After RouletteDepth bounces a path goes on with probability q = max channel of rho
/// (and weighs 1/q more), so it ends without bias. The mean over the paths of a face estimates
/// H_f; their sample variance gives the standard error, which falls as 1/sqrt(paths).
///
/// Orientation as in the solver: a face emits and reflects only on the side its normal points
/// to; a ray meeting a back side finds black and the path ends. TwoSided: both sides act, each
/// with the face's materials, and both sides get an estimate.

#include "RayCaster.h"
#include "TransportElements.h"

#include <cstdint>
#include <functional>
#include <random>

namespace fcr
{

struct ReferenceSettings
{
  /// Paths started on each face (per side when TwoSided); at least 2 for a standard error
  /// (with 1 it is reported as 0).
  int PathsPerFace = 256;
  /// Reflections every path takes (unless it leaves the scene) before Russian roulette may end it.
  int RouletteDepth = 3;
  /// Bounces at most; 0 for no limit (unbiased). A limit of d leaves out light that needs more
  /// than d reflections to arrive, a bias below (max rho)^d of the result.
  int MaximumDepth = 0;
  /// Faces emit and reflect on both sides.
  bool TwoSided = false;
  /// 0: one thread per core. The result does not depend on it.
  unsigned ThreadCount = 0;
  /// The same seed gives the same result bit for bit; each face and side draws from its own
  /// stream seeded from (Seed, face, side).
  std::uint64_t Seed = 1999;
};

struct ReferenceStatistics
{
  std::int64_t Paths = 0;
  std::int64_t Rays = 0; ///< bounce rays and shadow rays
  std::int64_t EmittingFaces = 0;
  double Seconds = 0.0;
  bool Aborted = false;
};

class MonteCarloReference
{
public:
  /// Receives the fraction done in [0, 1]; returning false aborts.
  using Progress = std::function<bool(double)>;

  /// The ray caster must hold `mesh`'s triangles; the materials one entry per face (reflectance
  /// below 1). All referenced objects must outlive the estimator.
  MonteCarloReference(const TriangleMesh& mesh, const SurfaceMaterials& materials, const RayCaster& rays,
    const ReferenceSettings& settings);

  /// Returns false when aborted (the results are then left empty). Progress is called from
  /// the calling thread only.
  bool Run(const Progress& progress = {});

  /// Per face and colour channel, on the side the normal points to (the Back arrays: the other
  /// side, when TwoSided): the estimated radiosity, irradiance and the standard error of the
  /// radiosity (rho times that of the irradiance). Faces of zero area get B = e, H = 0.
  LargeVector<Vector3> Radiosity, Irradiance, RadiosityStandardError;
  LargeVector<Vector3> RadiosityBack, IrradianceBack, RadiosityBackStandardError;

  const ReferenceStatistics& Statistics() const { return this->Stats; }

private:
  struct FaceEstimate
  {
    Vector3 Irradiance = Vector3::Zero();
    Vector3 StandardError = Vector3::Zero();
    std::int64_t Rays = 0;
  };
  struct Scene;

  FaceEstimate EstimateFace(const Scene& scene, Index face, int side) const;
  /// One path's estimate of the irradiance at a uniform point of `face` (on `side`).
  Vector3 TracePath(const Scene& scene, Index face, int side, std::mt19937_64& random, std::int64_t& rays) const;
  /// Next-event estimation: the direct irradiance at x (on `face`, facing n) from one point
  /// drawn on the emitters, zero when that point is hidden or faces away; with its multiple
  /// importance weight when a bounce ray from x follows, else whole.
  Vector3 DirectIrradiance(const Scene& scene, Index face, const Vector3& x, const Vector3& n, bool bounceFollows,
    std::mt19937_64& random, std::int64_t& rays) const;

  const TriangleMesh& Mesh;
  const SurfaceMaterials& Materials;
  const RayCaster& Rays;
  const ReferenceSettings Settings;
  ReferenceStatistics Stats;
};

} // namespace fcr
