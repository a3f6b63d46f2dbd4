/**
 * @file vtkMuseumScene.h
 * @brief The museum scene of vtkRadiositySceneSource: the room and floor from the core
 * (MuseumScene.h) plus the parts VTK makes, the polygonised implicit podium and the subdivided
 * bunnies.
 */
#ifndef vtkMuseumScene_h
#define vtkMuseumScene_h

#include "SceneMesh.h"

#include <functional>
#include <string>

namespace vtkMuseumScene
{
/// The museum with about `targetFaces` triangles. `progress` is told the fraction done. Returns
/// false and says why when a VTK step fails.
bool Make(double targetFaces, fcr::SceneMesh& scene, const std::function<void(double)>& progress,
  std::string& problem);
}

#endif
