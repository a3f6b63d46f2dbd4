#pragma once
/// @file EmbreeRayCaster.h
/// @brief RayCaster over Embree 3: one static triangle scene (single precision, as Embree
/// stores it), occlusion rays with rtcOccluded1 or, for the sample pairs of a link, in packets of 16 with
/// rtcOccluded16; closest hits with rtcIntersect1 or, for the closure's enclosure probes, in
/// packets of 16 with rtcIntersect16.

#include "RayCaster.h"

#include <memory>

namespace fcr
{

/// How Embree builds the scene's bounding volume hierarchy: Balanced is its default (a binned
/// SAH build, RTC_BUILD_QUALITY_MEDIUM); FastBuild its Morton-code build (RTC_BUILD_QUALITY_LOW),
/// built in about 0.6 of the time and traced about 10% slower (AdaptiveRayScene).
enum class RaySceneQuality
{
  Balanced,
  FastBuild
};

class EmbreeRayCaster final : public RayCaster
{
public:
  /// Builds the scene of `mesh`'s triangles (faces with zero area are left out).
  explicit EmbreeRayCaster(const TriangleMesh& mesh, RaySceneQuality quality = RaySceneQuality::Balanced);
  ~EmbreeRayCaster() override;
  EmbreeRayCaster(const EmbreeRayCaster&) = delete;
  EmbreeRayCaster& operator=(const EmbreeRayCaster&) = delete;

  bool Occluded(const Vector3& from, const Vector3& to, double margin = 1e-4) const override;

  void OccludedSegments(
    int count, const Vector3* from, const Vector3* to, bool* occluded, double margin = 1e-4) const override;

  void ClosestHits(int count, const Vector3* origins, const Vector3* directions, RayHit* hits) const override;
  RayHit ClosestHit(const Vector3& origin, const Vector3& direction, Index ignore = -1,
    double far = std::numeric_limits<double>::infinity()) const override;

private:
  struct Scene;
  std::unique_ptr<Scene> Impl;
};

} // namespace fcr
