#pragma once
/// @file CubeSphere.h
/// @brief A closed triangulated unit sphere from a subdivided cube, with near-uniform faces.

#include "TriangleMesh.h"

namespace fcr
{

/// The unit sphere centred at the origin: each side of the cube [-1, 1]^3 cut into n x n cells
/// of two triangles (12 n^2 faces, 6 n^2 + 2 points), the points moved onto the sphere along
/// the tangent-adjusted ("equal-angle") map so that faces have similar sizes. Points on the
/// cube's edges are shared, so the mesh is closed and every edge has exactly two faces; normals
/// point outwards. n is at least 1.
TriangleMesh MakeCubeSphere(int n);

/// The n of MakeCubeSphere whose 12 n^2 faces come closest to `faces` (at least 1).
int CubeSphereCellsForFaces(double faces);

/// Turns every triangle around (normals the other way).
void ReverseTriangles(TriangleMesh& mesh);

} // namespace fcr
