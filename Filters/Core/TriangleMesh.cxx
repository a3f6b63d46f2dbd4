#include "TriangleMesh.h"

#include "ParallelFor.h"

// Header-only: the hash is inlined, nothing to link.
#define XXH_INLINE_ALL
#include <xxhash.h>

namespace fcr
{

std::uint64_t MeshChecksum(const TriangleMesh& mesh)
{
  // XXH3 runs at memory speed; the byte-wise FNV-1a of hierarchy version 1 took 4 ms of each
  // solve at 100k faces, one dependent multiply per byte.
  static_assert(sizeof(Triangle) == 3 * sizeof(std::int64_t) && sizeof(Vector3) == 3 * sizeof(double),
    "triangles and points are packed 64-bit values");
  const std::uint64_t counts[2] = { mesh.Points.size(), mesh.Triangles.size() };
  std::uint64_t hash = XXH3_64bits(counts, sizeof counts);
  hash = XXH3_64bits_withSeed(mesh.Triangles.data(), mesh.Triangles.size() * sizeof(Triangle), hash);
  return XXH3_64bits_withSeed(mesh.Points.data(), mesh.Points.size() * sizeof(Vector3), hash);
}

LargeVector<double> FaceAreas(const TriangleMesh& mesh, unsigned threads)
{
  LargeVector<double> areas(static_cast<std::size_t>(mesh.FaceCount()));
  ParallelFor(mesh.FaceCount(), [&](std::int64_t begin, std::int64_t end) {
    for (Index f = begin; f < end; ++f)
    {
      areas[f] = mesh.Area(f);
    }
  }, threads);
  return areas;
}

} // namespace fcr
