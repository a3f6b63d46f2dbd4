#pragma once
/// @file TriangleMesh.h
/// @brief The plain triangle mesh the core algorithms read: points and triangles, no VTK types.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

#include "LargeArray.h"

namespace fcr
{

using Vector3 = Eigen::Vector3d;
using Index = std::int64_t;
using Triangle = std::array<Index, 3>;

struct TriangleMesh
{
  LargeVector<Vector3> Points;
  /// Vertex ids in right-hand order: the face's normal (and the side it emits from) is
  /// (p1 - p0) x (p2 - p0).
  LargeVector<Triangle> Triangles;

  Index FaceCount() const { return static_cast<Index>(this->Triangles.size()); }

  /// Twice the area times the unit normal; zero for degenerate faces.
  Vector3 DoubleAreaNormal(Index face) const
  {
    const Triangle& t = this->Triangles[face];
    const Vector3& a = this->Points[t[0]];
    return (this->Points[t[1]] - a).cross(this->Points[t[2]] - a);
  }
  double Area(Index face) const { return 0.5 * this->DoubleAreaNormal(face).norm(); }
};

/// A 64-bit checksum: XXH3 of the point and triangle counts, seeding XXH3 of the triangles'
/// vertex ids, seeding XXH3 of the exact bits of the points (all as 64-bit little-endian values).
/// A hierarchy built for one mesh is refused on a mesh with another checksum.
std::uint64_t MeshChecksum(const TriangleMesh& mesh);

/// Each face's area (TriangleMesh::Area), worked out on `threads` threads (0: all).
LargeVector<double> FaceAreas(const TriangleMesh& mesh, unsigned threads = 0);

} // namespace fcr
