#pragma once
/// @file RayCaster.h
/// @brief The seam for visibility: does anything of the scene block the open segment between
/// two points? The solver asks this for sample pairs of a link; EmbreeRayCaster answers it.
/// Paths of the Monte Carlo reference also ask which face a ray meets first.

#include "TriangleMesh.h"

#include <cstdint>
#include <limits>

namespace fcr
{

/// The first face a ray meets: Face is -1 when it meets none.
struct RayHit
{
  Index Face = -1;
  /// The ray parameter t of the hit point origin + t direction.
  double Distance = std::numeric_limits<double>::infinity();
  bool Hit() const { return this->Face >= 0; }
};

class RayCaster
{
public:
  virtual ~RayCaster() = default;

  /// True when a triangle of the scene crosses the segment from `from` to `to`, leaving out a
  /// fraction `margin` of its length at both ends (so points on the surfaces themselves do not
  /// occlude themselves). Safe to call from several threads at once.
  virtual bool Occluded(const Vector3& from, const Vector3& to, double margin = 1e-4) const = 0;

  /// Occluded for `count` segments at once, from[i] to to[i], into occluded[i]. The sample
  /// pairs of one link run between the same two elements, so a caster can trace them together
  /// (EmbreeRayCaster: packets of 16); the answers are those of Occluded one by one.
  virtual void OccludedSegments(
    int count, const Vector3* from, const Vector3* to, bool* occluded, double margin = 1e-4) const
  {
    for (int i = 0; i < count; ++i)
    {
      occluded[i] = this->Occluded(from[i], to[i], margin);
    }
  }

  /// ClosestHit for `count` rays at once, origins[i] + t directions[i] for t in (0, infinity),
  /// no face left out, into hits[i]. The probe rays of one element start close together, so a
  /// caster can trace them together (EmbreeRayCaster: packets of 16); the answers are those of
  /// ClosestHit one by one.
  virtual void ClosestHits(int count, const Vector3* origins, const Vector3* directions, RayHit* hits) const
  {
    for (int i = 0; i < count; ++i)
    {
      hits[i] = this->ClosestHit(origins[i], directions[i]);
    }
  }

  /// The nearest face (an index of the mesh the caster was built from) that the ray
  /// origin + t direction meets for t in (0, far), from either side, leaving out the face
  /// `ignore` (the one the ray starts on; -1 for none). Safe to call from several threads.
  virtual RayHit ClosestHit(const Vector3& origin, const Vector3& direction, Index ignore = -1,
    double far = std::numeric_limits<double>::infinity()) const = 0;

  /// Told by a solver, where no ray is in flight (between generations of new links), how many
  /// rays it has cast so far: a caster may then rebuild its acceleration structure for the rays
  /// still to come (AdaptiveRayScene). Returns the seconds that took; nothing by default.
  virtual double Checkpoint(std::int64_t raysCast) const
  {
    (void)raysCast;
    return 0.0;
  }
};

} // namespace fcr
