#pragma once
/// @file DualGraph.h
/// @brief The dual graph of a triangle mesh: a node per face, an edge per mesh edge shared by
/// exactly two faces, weighted by the shared edge's length. Built over OpenMesh's half-edge
/// connectivity.

#include "TriangleMesh.h"

#include <vector>

namespace fcr
{

struct DualEdge
{
  Index FaceA;
  Index FaceB;
  double Length; ///< length of the mesh edge(s) the two faces share
};

struct DualGraph
{
  /// One edge per pair of adjacent faces (parallel mesh edges between the same two faces are
  /// fused and their lengths added), FaceA < FaceB, sorted.
  HugePageVector<DualEdge> Edges;

  /// What the build found odd in the mesh.
  struct Statistics
  {
    /// Faces that name one vertex twice: they stay in the hierarchy as lone roots.
    Index RepeatedVertexFaces = 0;
    /// Faces OpenMesh refused (orientation opposite to a neighbour's, a duplicate, or a
    /// non-manifold edge or vertex). They are connected afterwards along every edge that still
    /// has one free side; ReattachedFaces of them found at least one such edge.
    Index RefusedFaces = 0;
    Index ReattachedFaces = 0;
    /// Face-edge incidences beyond the second on one mesh edge (non-manifold edges): ignored,
    /// as in the original face-clustering code.
    Index IgnoredNonManifoldIncidences = 0;
  };
  Statistics Stats;

  static DualGraph Build(const TriangleMesh& mesh);
};

} // namespace fcr
