#pragma once
/// @file CornellBoxScene.h
/// @brief The published Cornell box (Cornell University Program of Computer Graphics), in millimetres.

#include "SceneMesh.h"

namespace fcr
{

/// The Cornell box from the published quads (compiled in from Data/cornell_box.json at build
/// time), the same mesh Utilities/convert_cornell_box.py writes to Data/cornell_box.vtp: each quad
/// a grid of triangles with edges of about `edgeMillimetres` (corners interpolated bilinearly;
/// some published quads are slightly out of plane), faces turned to point into the room for the
/// walls, ceiling and floor and out of the blocks; the light lowered 0.5 mm below the ceiling it
/// lies in. Part i is published quad i (its name, e.g. "light", "short_block_top").
SceneMesh MakeCornellBox(double edgeMillimetres = 20.0);

} // namespace fcr
