#pragma once
/// @file FurnaceSphereScene.h
/// @brief The furnace test: a closed sphere seen from inside, uniform emission and reflectance.

#include "SceneMesh.h"

namespace fcr
{

/// A sphere of radius `radius` centred at the origin, triangulated as MakeCubeSphere with about
/// `targetFaces` faces (12 n^2), normals pointing inwards (the side that emits and reflects),
/// every face with the grey reflectance `reflectance` and emission `emission` (part "sphere").
/// The closed-form answer: B = emission / (1 - reflectance) on every face.
SceneMesh MakeFurnaceSphere(double targetFaces, float reflectance, float emission, double radius = 1.0);

} // namespace fcr
