#pragma once
// Checks shared by the scene tests: closedness and orientation by edge counts, enclosed volume.

#include "SceneMesh.h"

#include <map>
#include <utility>

namespace fcr::fixtures
{

/// Counts of a mesh's edges: a closed, consistently wound surface has every directed edge
/// (a, b) exactly once and its reverse (b, a) exactly once.
struct EdgeCounts
{
  Index Directed = 0;  ///< distinct directed edges
  Index Repeated = 0;  ///< directed edges used by more than one face (windings that disagree)
  Index Unpaired = 0;  ///< directed edges whose reverse no face uses (boundary edges)
};

inline EdgeCounts CountEdges(const TriangleMesh& mesh, Index firstFace = 0, Index endFace = -1)
{
  if (endFace < 0)
  {
    endFace = mesh.FaceCount();
  }
  std::map<std::pair<Index, Index>, int> uses;
  for (Index f = firstFace; f < endFace; ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      ++uses[{ t[k], t[(k + 1) % 3] }];
    }
  }
  EdgeCounts counts;
  counts.Directed = static_cast<Index>(uses.size());
  for (const auto& [edge, count] : uses)
  {
    counts.Repeated += count > 1 ? 1 : 0;
    counts.Unpaired += uses.count({ edge.second, edge.first }) ? 0 : 1;
  }
  return counts;
}

/// The signed volume enclosed by faces [firstFace, endFace): positive when normals point out.
inline double SignedVolume(const TriangleMesh& mesh, Index firstFace, Index endFace)
{
  double volume = 0.0;
  for (Index f = firstFace; f < endFace; ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    volume += mesh.Points[t[0]].dot(mesh.Points[t[1]].cross(mesh.Points[t[2]])) / 6.0;
  }
  return volume;
}

} // namespace fcr::fixtures
