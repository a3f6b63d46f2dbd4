#include "TriangleMesh.h"

#include <cstring>

namespace fcr
{
namespace
{
constexpr std::uint64_t FnvOffset = 14695981039346656037ull;
constexpr std::uint64_t FnvPrime = 1099511628211ull;

inline void Mix(std::uint64_t& hash, std::uint64_t word)
{
  for (int byte = 0; byte < 8; ++byte)
  {
    hash ^= (word >> (8 * byte)) & 0xffu;
    hash *= FnvPrime;
  }
}
} // namespace

std::uint64_t MeshChecksum(const TriangleMesh& mesh)
{
  std::uint64_t hash = FnvOffset;
  Mix(hash, mesh.Points.size());
  Mix(hash, mesh.Triangles.size());
  for (const Triangle& t : mesh.Triangles)
  {
    for (Index v : t)
    {
      Mix(hash, static_cast<std::uint64_t>(v));
    }
  }
  for (const Vector3& p : mesh.Points)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      std::uint64_t bits;
      const double value = p[axis];
      std::memcpy(&bits, &value, sizeof bits);
      Mix(hash, bits);
    }
  }
  return hash;
}

} // namespace fcr
