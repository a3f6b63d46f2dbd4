#pragma once
/// @file RefinedVertexRadiosity.h
/// @brief The solution's refined mesh: input faces that the solver split into sub-faces are
/// replaced by those pieces, with vertex radiosity on the new points, so that a shadow edge
/// inside a big face shows. No VTK types.

#include "VertexRadiosity.h"

#include <array>
#include <vector>

namespace fcr
{

/// One sub-face of an input face: its corners as barycentric weights of the face's corners
/// (exact dyadic fractions, as the solver's regular 4-way splits make them) and its radiosity.
struct RefinedPiece
{
  Index Face;
  std::array<std::array<float, 3>, 3> Barycentric;
  Vector3 Radiosity;
};

struct RefinedMesh
{
  /// Output points: first every point of the coarse result (same ids, same values), then the
  /// pieces' new corners.
  std::vector<Vector3> Points;
  std::vector<Vector3> Radiosity;
  /// Per output point, the coarse result's point it copies, or -1 for a new point.
  std::vector<Index> CoarsePoint;
  /// Per new point (output point CoarsePointCount + i): a face it lies in and its barycentric
  /// weights there, for interpolating other point data.
  std::vector<Index> NewPointFace;
  std::vector<std::array<float, 3>> NewPointWeights;
  Index CoarsePointCount = 0;
  /// Faces in input order; a refined face's place is taken by its pieces, in their order.
  std::vector<Triangle> Triangles;
  std::vector<Index> TriangleFace;  ///< the input face of each output triangle
  std::vector<Index> TrianglePiece; ///< the piece of each output triangle, -1 for a whole face
};

/// Builds the refined mesh over `coarse` (ComputeVertexRadiosity of the same mesh). The pieces
/// of a face must tile it. A new point takes the weighted mean (settings.Weighting) of the pieces
/// around it; points on an edge are shared with the neighbouring face's pieces when the coarse
/// result joins the two faces at both ends of the edge (no crease or material edge between
/// them), else kept apart. The faces' corners keep their coarse values, so refined faces meet
/// whole neighbours without a jump at the corners. Throws std::invalid_argument, naming the
/// first bad piece, for face ids out of range, barycentric weights that do not sum to 1, or
/// pieces that do not tile their face.
RefinedMesh BuildRefinedMesh(const TriangleMesh& mesh, const VertexRadiosityResult& coarse,
  const std::vector<RefinedPiece>& pieces, const VertexRadiositySettings& settings);

} // namespace fcr
