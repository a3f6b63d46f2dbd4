#pragma once
/// @file RayCaster.h
/// @brief The seam for visibility: does anything of the scene block the open segment between
/// two points? The solver asks this for sample pairs of a link; EmbreeRayCaster answers it.

#include "TriangleMesh.h"

namespace fcr
{

class RayCaster
{
public:
  virtual ~RayCaster() = default;

  /// True when a triangle of the scene crosses the segment from `from` to `to`, leaving out a
  /// fraction `margin` of its length at both ends (so points on the surfaces themselves do not
  /// occlude themselves). Safe to call from several threads at once.
  virtual bool Occluded(const Vector3& from, const Vector3& to, double margin = 1e-4) const = 0;
};

} // namespace fcr
