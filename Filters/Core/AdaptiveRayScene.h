#pragma once
/// @file AdaptiveRayScene.h
/// @brief The ray scene of a hierarchical solve, built for the rays the solve turns out to cast.
///
/// A face cluster solve casts about as many rays at a million faces as at 100k (the lighting,
/// not the mesh, decides how far it refines), while building the bounding volume hierarchy
/// costs in proportion to the faces: at coarse Epsilon the build is most of the ray work.
/// Embree's Morton build (RaySceneQuality::FastBuild) takes about 0.6 of the time of its
/// default SAH build and traces about 10% slower. So the scene starts with the fast build, and
/// once the solve has cast four rays per face (where the slower tracing has cost about what a
/// rebuild costs: at most twice the better choice, the ski-rental rule) it is rebuilt with the
/// default build for the rest. The bunny box (96,664 faces) at Epsilon 7e-3 casts 55k rays and
/// is never rebuilt: the filter 41.1 ms -> 32.2 ms. The museum at 1M faces casts 3.1 per face,
/// all slower: its solve 1.068x. So vtkVectorRadiositySolve uses it only with FastRayScene on
/// (Documentation/solver.md, "The ray scene").

#include "EmbreeRayCaster.h"

#include <memory>

namespace fcr
{

class AdaptiveRayScene final : public RayCaster
{
public:
  /// Builds the fast scene of `mesh`, which must outlive this object.
  explicit AdaptiveRayScene(const TriangleMesh& mesh);

  bool Occluded(const Vector3& from, const Vector3& to, double margin = 1e-4) const override;
  void OccludedSegments(
    int count, const Vector3* from, const Vector3* to, bool* occluded, double margin = 1e-4) const override;
  void ClosestHits(int count, const Vector3* origins, const Vector3* directions, RayHit* hits) const override;
  RayHit ClosestHit(const Vector3& origin, const Vector3& direction, Index ignore = -1,
    double far = std::numeric_limits<double>::infinity()) const override;

  /// Rebuilds the scene with the default build once `raysCast` reaches the mesh's face count.
  /// Only where no ray is in flight (RayCaster::Checkpoint).
  double Checkpoint(std::int64_t raysCast) const override;

  /// Whether the scene was rebuilt, and how long that took (seconds).
  bool Rebuilt() const { return this->Quality == RaySceneQuality::Balanced; }
  double RebuildSeconds() const { return this->Seconds; }

  /// The rebuild waits for this many rays per face: the point where the fast scene's slower
  /// tracing has cost what a rebuild would (Documentation/solver.md, "The ray scene").
  static constexpr std::int64_t RebuildAfterRaysPerFace = 4;

private:
  const TriangleMesh& Mesh;
  // Mutable: a rebuild changes how the scene answers, not what it answers (both builds hold
  // the same triangles; at most a ray grazing an edge may be told otherwise).
  mutable std::unique_ptr<const EmbreeRayCaster> Scene;
  mutable RaySceneQuality Quality = RaySceneQuality::FastBuild;
  mutable double Seconds = 0.0;
};

} // namespace fcr
