#pragma once
/// @file VertexRadiosity.h
/// @brief Per-vertex radiosity from per-face radiosity, with vertices split across creases and
/// material boundaries, and the display mapping of radiosity to 8-bit colours. No VTK types.

#include "TriangleMesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace fcr
{

/// How the faces around a vertex are weighed: by their area or by their corner angle there.
enum class VertexWeighting
{
  Area = 0,
  Angle = 1
};

struct VertexRadiositySettings
{
  /// Faces meeting at a larger dihedral angle (between their normals), in degrees, are not
  /// averaged across: the vertex is split there.
  double FeatureAngleDegrees = 30.0;
  VertexWeighting Weighting = VertexWeighting::Angle;
};

/// The split mesh and its vertex values. Output point p < input point count is input point p
/// (the first group of faces around it, in face order; an unused input point keeps its id and
/// gets zero radiosity); further groups are appended as new points.
struct VertexRadiosityResult
{
  std::vector<Index> PointSource;    ///< per output point, the input point it copies
  std::vector<Triangle> Triangles;   ///< the input triangles, in order, on the output points
  std::vector<Vector3> Radiosity;    ///< per output point, the weighted mean of its faces
  std::vector<Index> PointFace;      ///< per output point, one face of its group (-1 if unused)
  Index SplitPoints = 0;             ///< output points added by splitting
};

/// Computes vertex radiosity. `faceRadiosity` has one value per triangle. `material` is empty
/// (creases alone split) or one id per triangle; faces with different ids are never averaged.
/// Two faces are joined at a vertex only across an edge that they, and no other face, share,
/// traversed in opposite directions (consistently oriented), whose dihedral angle is at most the
/// feature angle and whose faces share a material. Each class of face corners so connected is one
/// output point. Degenerate (zero-area) faces join no one and weigh nothing when others do.
VertexRadiosityResult ComputeVertexRadiosity(const TriangleMesh& mesh, const std::vector<Vector3>& faceRadiosity,
  const std::vector<std::int64_t>& material, const VertexRadiositySettings& settings);

/// Rec. 709 / sRGB luminance of linear RGB.
inline double Luminance(const Vector3& rgb)
{
  return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}

/// The exposure rule of fcr.rendering (Wrapping/Python/fcr/rendering.py, radiosity_exposure),
/// with every value weighing the same: the factor that brings the `percentile`-th percentile of
/// the luminance of the values not marked emitting (all values when every one is marked, or when
/// `emitting` is empty) to 1. Non-finite luminances are skipped; 1 when the level is not positive.
double AutomaticExposure(const std::vector<Vector3>& radiosity, const std::vector<char>& emitting,
  double percentile = 99.0);

enum class GammaMode
{
  SRGB = 0,  ///< the sRGB transfer curve
  Power = 1  ///< linear^(1 / GammaValue)
};

/// Radiosity times exposure, clamped to [0, 1], encoded by the gamma mode, times 255, rounded.
std::array<std::uint8_t, 3> DisplayColour(const Vector3& radiosity, double exposure, GammaMode mode,
  double gammaValue = 2.2);

} // namespace fcr
