#pragma once
/// @file LargeArray.h
/// @brief std::vector with an allocator that backs large arrays by transparent huge pages.
///
/// The hierarchy build touches several arrays of hundreds of bytes per face once, at random;
/// with 4 KiB pages a good part of its time went to page faults and TLB misses. Asking the
/// kernel for 2 MiB pages (madvise MADV_HUGEPAGE; Debian's default THP mode is "madvise")
/// made a 320k-face build about 15% faster (measured: 3.4-3.8 s against 2.95 s).

#include <sys/mman.h>

#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

namespace fcr
{

/// Memory for `bytes` bytes, backed by huge pages when large; release it with std::free (so a
/// VTK array can take it over with VTK_DATA_ARRAY_FREE).
inline void* AllocateLarge(std::size_t bytes)
{
  constexpr std::size_t hugePage = std::size_t(2) << 20;
  if (bytes < (std::size_t(4) << 20))
  {
    void* memory = std::malloc(bytes > 0 ? bytes : 1);
    if (!memory)
    {
      throw std::bad_alloc();
    }
    return memory;
  }
  const std::size_t rounded = (bytes + hugePage - 1) / hugePage * hugePage;
  void* memory = std::aligned_alloc(hugePage, rounded);
  if (!memory)
  {
    throw std::bad_alloc();
  }
  madvise(memory, rounded, MADV_HUGEPAGE); // advice only: without THP it is plain memory
  return memory;
}

template <typename T>
struct LargeArrayAllocator
{
  using value_type = T;
  static constexpr std::size_t HugePage = std::size_t(2) << 20;
  static constexpr std::size_t Threshold = std::size_t(4) << 20; // smaller arrays: plain new

  LargeArrayAllocator() noexcept = default;
  template <typename U>
  LargeArrayAllocator(const LargeArrayAllocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t n)
  {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < Threshold)
    {
      return std::allocator<T>().allocate(n);
    }
    return static_cast<T*>(AllocateLarge(bytes));
  }

  void deallocate(T* memory, std::size_t n) noexcept
  {
    if (n * sizeof(T) < Threshold)
    {
      std::allocator<T>().deallocate(memory, n);
    }
    else
    {
      std::free(memory);
    }
  }

  template <typename U>
  bool operator==(const LargeArrayAllocator<U>&) const noexcept
  {
    return true;
  }
  template <typename U>
  bool operator!=(const LargeArrayAllocator<U>&) const noexcept
  {
    return false;
  }
};

/// A vector for arrays of a size proportional to the mesh.
template <typename T>
using LargeVector = std::vector<T, LargeArrayAllocator<T>>;

} // namespace fcr
