#include "AdaptiveRayScene.h"

#include <chrono>
#include <exception>

namespace fcr
{

AdaptiveRayScene::AdaptiveRayScene(const TriangleMesh& mesh)
  : Mesh(mesh)
  , Scene(std::make_unique<const EmbreeRayCaster>(mesh, RaySceneQuality::FastBuild))
{
}

bool AdaptiveRayScene::Occluded(const Vector3& from, const Vector3& to, double margin) const
{
  return this->Scene->Occluded(from, to, margin);
}

void AdaptiveRayScene::OccludedSegments(
  int count, const Vector3* from, const Vector3* to, bool* occluded, double margin) const
{
  this->Scene->OccludedSegments(count, from, to, occluded, margin);
}

void AdaptiveRayScene::ClosestHits(int count, const Vector3* origins, const Vector3* directions, RayHit* hits) const
{
  this->Scene->ClosestHits(count, origins, directions, hits);
}

RayHit AdaptiveRayScene::ClosestHit(const Vector3& origin, const Vector3& direction, Index ignore, double far) const
{
  return this->Scene->ClosestHit(origin, direction, ignore, far);
}

double AdaptiveRayScene::Checkpoint(std::int64_t raysCast) const
{
  if (this->Quality == RaySceneQuality::Balanced || raysCast < RebuildAfterRaysPerFace * this->Mesh.FaceCount())
  {
    return 0.0;
  }
  const auto start = std::chrono::steady_clock::now();
  this->Scene.reset(); // both at once would hold two hierarchies at the peak
  try
  {
    this->Scene = std::make_unique<const EmbreeRayCaster>(this->Mesh, RaySceneQuality::Balanced);
    this->Quality = RaySceneQuality::Balanced;
  }
  catch (const std::exception&)
  {
    // Out of memory, say: go on with the fast scene (it fitted before).
    this->Scene = std::make_unique<const EmbreeRayCaster>(this->Mesh, RaySceneQuality::FastBuild);
  }
  this->Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return this->Seconds;
}

} // namespace fcr
