#pragma once
/// @file ProgressiveRadiosity.h
/// @brief Progressive (shooting) radiosity on the input faces (Cohen, Chen, Wallace and
/// Greenberg 1988): the baseline face cluster radiosity is compared against.
///
///   B = e, unshot = e
///   repeat { s = the face with the most unshot power A_s mean(unshot_s)
///            for every other face j (in parallel): H_j += F_js unshot_s, B_j += rho_j F_js unshot_s,
///                                                  unshot_j += rho_j F_js unshot_s
///            unshot_s = 0 }
///   until the unshot power is below Tolerance times the emitted power, or MaximumShots
///
/// F_js, the form factor from face j to the shooting face s, is ray cast: at each of j's sample
/// points x (its centroid, or several points spread over it) the exact unoccluded point to
/// triangle form factor of s (PointTriangleFormFactor) times the fraction of visibility rays
/// from x to points on s that nothing blocks. A face emits and reflects only on the side its
/// normal points to, like RadiositySolver's default. No ambient term: the result at any shot
/// is the light actually shot so far (the unshot rest is reported, not guessed), so the
/// radiosity converges to the solution from below.

#include "RayCaster.h"
#include "TransportElements.h"

#include <cstdint>
#include <functional>

namespace fcr
{

struct ProgressiveSettings
{
  /// The shooting stops when the unshot power is below this fraction of the emitted power.
  double Tolerance = 1e-3;
  /// Shots at most; 0 for no limit but the tolerance.
  std::int64_t MaximumShots = 100000;
  /// Points on each receiving face where its form factor is evaluated: 1 is the centroid,
  /// more are spread over the face (stratified, the same for every shot).
  int ReceiverSamples = 1;
  /// Visibility rays per receiver point, to points spread over the shooting face.
  int VisibilityRays = 4;
  /// 0: one thread per core. The result does not depend on it.
  unsigned ThreadCount = 0;
  /// Seeds the sample points; the same seed gives the same result bit for bit.
  std::uint64_t Seed = 1999;
};

struct ProgressiveStatistics
{
  std::int64_t Shots = 0;
  std::int64_t RaysCast = 0;
  bool Converged = false; ///< the unshot power fell below the tolerance
  bool Aborted = false;
  double Seconds = 0.0;
  double EmittedPower = 0.0;  ///< sum A e over faces (mean of the channels)
  double AbsorbedPower = 0.0; ///< sum A (1 - rho) H over faces (mean of the channels)
  /// Unshot power left at the end, as a fraction of the emitted power.
  double UnshotFraction = 0.0;
  /// |absorbed - emitted| / emitted; in a closed scene near the unshot fraction.
  double EnergyResidual = 0.0;
};

class ProgressiveRadiosity
{
public:
  /// Receives the fraction done in [0, 1]; returning false aborts.
  using Progress = std::function<bool(double)>;

  /// The ray caster must hold `mesh`'s triangles, the materials one entry per face; all
  /// referenced objects must outlive the solver.
  ProgressiveRadiosity(const TriangleMesh& mesh, const SurfaceMaterials& materials, const RayCaster& rays,
    const ProgressiveSettings& settings);

  /// Returns false when aborted (the results are then left empty). Progress is called from
  /// the calling thread, once per shot.
  bool Solve(const Progress& progress = {});

  /// Per face and colour channel, on the side the normal points to: radiosity B and
  /// irradiance H (W per unit area).
  LargeVector<Vector3> Radiosity, Irradiance;

  const ProgressiveStatistics& Statistics() const { return this->Stats; }

private:
  /// Shoots face s's unshot radiosity to every other face; returns the rays cast.
  std::int64_t Shoot(Index s, const Vector3& unshot, LargeVector<Vector3>& unshotRadiosity);

  const TriangleMesh& Mesh;
  const SurfaceMaterials& Materials;
  const RayCaster& Rays;
  const ProgressiveSettings Settings;
  LargeVector<Vector3> Normals;
  /// ReceiverSamples points per face, face after face.
  LargeVector<Vector3> SamplePoints;
  ProgressiveStatistics Stats;
};

} // namespace fcr
