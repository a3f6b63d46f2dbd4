#pragma once
/// @file HierarchyFuzzInput.h
/// @brief Bytes to the hierarchy's flat arrays, for the fuzz target and its regression test.
///
/// Layout (little-endian): int64 version, uint64 face count, uint64 mesh checksum, uint32 cut
/// size, seven uint32 value counts (topology, face order, area, normal sum, centroid, box,
/// merge cost), then the values in that order (int64 for the first two, double for the rest).
/// A count larger than the bytes that follow is cut to what is there, as a truncated file would be.

#include "FaceClusterTreeDecoding.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace fcr
{
namespace fuzz
{

struct HierarchyInput
{
  FaceClusterTreeArrays Arrays;
  std::uint32_t CutSize = 0;
  // Aligned copies of the values (fuzzer bytes have no alignment).
  std::vector<std::int64_t> Integers[2];
  std::vector<double> Reals[5];
};

inline bool Take(const std::uint8_t*& data, std::size_t& size, void* out, std::size_t bytes)
{
  if (size < bytes)
  {
    return false;
  }
  if (bytes > 0)
  {
    std::memcpy(out, data, bytes);
  }
  data += bytes;
  size -= bytes;
  return true;
}

template <typename T>
void TakeValues(const std::uint8_t*& data, std::size_t& size, std::uint32_t count, std::vector<T>& values)
{
  const std::size_t available = size / sizeof(T);
  values.resize(count < available ? count : available);
  Take(data, size, values.data(), values.size() * sizeof(T));
}

/// Parses `data`; false when even the header is incomplete.
inline bool ParseHierarchyInput(const std::uint8_t* data, std::size_t size, HierarchyInput& input)
{
  FaceClusterTreeArrays& a = input.Arrays;
  std::uint32_t counts[7];
  if (!Take(data, size, &a.Version, 8) || !Take(data, size, &a.FaceCount, 8) || !Take(data, size, &a.MeshChecksum, 8) ||
    !Take(data, size, &input.CutSize, 4) || !Take(data, size, counts, sizeof counts))
  {
    return false;
  }
  for (int i = 0; i < 2; ++i)
  {
    TakeValues(data, size, counts[i], input.Integers[i]);
  }
  for (int i = 0; i < 5; ++i)
  {
    TakeValues(data, size, counts[2 + i], input.Reals[i]);
  }
  a.Topology = { input.Integers[0].data(), input.Integers[0].size() };
  a.FaceOrder = { input.Integers[1].data(), input.Integers[1].size() };
  ValueSpan<double>* reals[5] = { &a.Area, &a.NormalSum, &a.Centroid, &a.Box, &a.MergeCost };
  for (int i = 0; i < 5; ++i)
  {
    *reals[i] = { input.Reals[i].data(), input.Reals[i].size() };
  }
  return true;
}

/// Decodes the input and, when the tree is accepted, uses it as the filters do (cuts, cluster
/// ids): what passes the checks must be safe to use. Returns whether it was accepted.
inline bool DecodeAndUse(const std::uint8_t* data, std::size_t size)
{
  HierarchyInput input;
  if (!ParseHierarchyInput(data, size, input))
  {
    return false;
  }
  FaceClusterTree tree;
  if (!DecodeFaceClusterTree(input.Arrays, tree).empty())
  {
    return false;
  }
  const Index clusters = static_cast<Index>(input.CutSize);
  const Index cutSize = static_cast<Index>(tree.Cut(clusters).size());
  for (Index id : tree.ClusterIdsAtCut(clusters))
  {
    if (id < 0 || id >= cutSize)
    {
      __builtin_trap(); // a face outside every cluster of the cut
    }
  }
  return true;
}

} // namespace fuzz
} // namespace fcr
