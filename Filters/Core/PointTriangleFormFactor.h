#pragma once
/// @file PointTriangleFormFactor.h
/// @brief The exact form factor from a differential area at x (unit normal n) to a triangle,
/// without occlusion: Lambert's contour integral F = (1/2 pi) |sum_edges angle_e (n . g_e)|,
/// g_e the unit normal of the plane through x and edge e, over the part of the triangle in
/// front of x's tangent plane. It stays bounded (F <= 1) however close x is to the triangle,
/// which is what keeps links between touching or adjacent elements from blowing up.

#include "TriangleMesh.h"

namespace fcr
{

double PointTriangleFormFactor(const Vector3& x, const Vector3& n, const Vector3& a, const Vector3& b, const Vector3& c);

} // namespace fcr
