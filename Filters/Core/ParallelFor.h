#pragma once
/// @file ParallelFor.h
/// @brief Runs body(begin, end) over [0, n) split into one contiguous chunk per hardware thread.
///
/// For the per-face work of the hierarchy build, where every item is independent and writes
/// only its own slots: the result is the same for any number of threads. The core stays free of
/// VTK, so the chunks run as tasks on oneTBB's thread pool (the one Embree builds its scenes
/// on) rather than through vtkSMPTools. The chunks are ours, not TBB's, so each body sees the
/// same ranges as before: only who runs them changed.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>

namespace fcr
{

namespace detail
{
/// How many threads `threads` asks for (0: one per hardware thread).
inline std::int64_t ThreadsFor(unsigned threads)
{
  return threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
}

/// Runs work(c) once for each c in [0, count), as tasks on the shared thread pool (the calling
/// thread takes part), and returns when all are done. An exception in one is rethrown here.
///
/// A thread pool and not a std::thread per chunk: the bunny box's solve at Epsilon 1e-2 calls
/// this about 84 times, and with threads started and joined each time a 200k-item loop took
/// 102 to 108 us on two threads against 65 to 91 us on one (40 to 53 us on the pool).
void RunTasks(std::int64_t count, const std::function<void(std::int64_t)>& work);
} // namespace detail

/// Runs `elsewhere` as a task on the shared thread pool while `here` runs on the calling thread
/// (so that `here` may report to a GUI), and returns when both are done. Each may use
/// ParallelFor or Embree's own threads: the pool shares its threads out between them. An
/// exception from either is rethrown here, after both have ended.
void RunAlongside(const std::function<void()>& elsewhere, const std::function<void()>& here);

/// threads = 0: one per hardware thread.
template <typename Body>
void ParallelFor(std::int64_t n, const Body& body, unsigned threads = 0, std::int64_t grain = 16384)
{
  const std::int64_t chunks = std::min(detail::ThreadsFor(threads), std::max<std::int64_t>(1, n / grain));
  if (chunks <= 1)
  {
    body(std::int64_t(0), n);
    return;
  }
  const std::int64_t size = (n + chunks - 1) / chunks;
  detail::RunTasks(chunks, [&](std::int64_t c) {
    const std::int64_t begin = c * size, end = std::min(n, begin + size);
    if (begin < end)
    {
      body(begin, end);
    }
  });
}

/// Runs body(i) for every i in [0, n), each thread taking the next i as it finishes one: for a
/// few items of very different cost (subtrees of the element hierarchy). Each item must write
/// only its own slots, so the result does not depend on the order or the thread count.
template <typename Body>
void ParallelForEachItem(std::int64_t n, const Body& body, unsigned threads = 0)
{
  const std::int64_t count = std::min(detail::ThreadsFor(threads), n);
  if (count <= 1)
  {
    for (std::int64_t i = 0; i < n; ++i)
    {
      body(i);
    }
    return;
  }
  std::atomic<std::int64_t> next(0);
  detail::RunTasks(count, [&](std::int64_t) {
    for (std::int64_t i = next.fetch_add(1); i < n; i = next.fetch_add(1))
    {
      body(i);
    }
  });
}

/// Runs body(begin, end) over [0, n) in blocks of `block` items, each thread taking the next
/// block as it finishes one: for items of very different cost in runs (the solver's elements,
/// whose link counts differ by orders of magnitude; contiguous halves of them had one thread
/// gathering over 78% to 92% of the links). Each item must write only its own slots.
template <typename Body>
void ParallelForBlocks(std::int64_t n, std::int64_t block, const Body& body, unsigned threads = 0)
{
  const std::int64_t blocks = (n + block - 1) / block;
  ParallelForEachItem(
    blocks, [&](std::int64_t b) { body(b * block, std::min(n, (b + 1) * block)); }, threads);
}

} // namespace fcr
