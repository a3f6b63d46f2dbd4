#include "ParallelFor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

// The chunks are ParallelFor's own, whoever runs them: the same ranges for the same thread
// count, each item visited exactly once.
TEST(ParallelFor, VisitsEveryItemOnceInTheSameChunks)
{
  for (unsigned threads : { 1u, 2u, 3u, 8u })
  {
    std::vector<int> visits(100000, 0);
    std::vector<std::pair<std::int64_t, std::int64_t>> ranges(threads, { -1, -1 });
    std::atomic<int> calls{ 0 };
    fcr::ParallelFor(
      static_cast<std::int64_t>(visits.size()),
      [&](std::int64_t begin, std::int64_t end) {
        const std::int64_t size = (static_cast<std::int64_t>(visits.size()) + threads - 1) / threads;
        ranges[begin / size] = { begin, end };
        for (std::int64_t i = begin; i < end; ++i)
        {
          ++visits[i];
        }
        ++calls;
      },
      threads, 1000);
    EXPECT_EQ(calls.load(), static_cast<int>(threads));
    EXPECT_EQ(std::count(visits.begin(), visits.end(), 1), static_cast<std::ptrdiff_t>(visits.size()));
    for (unsigned c = 0; c < threads; ++c)
    {
      const std::int64_t size = (static_cast<std::int64_t>(visits.size()) + threads - 1) / threads;
      EXPECT_EQ(ranges[c].first, c * size);
      EXPECT_EQ(ranges[c].second, std::min<std::int64_t>(visits.size(), (c + 1) * size));
    }
  }
}

TEST(ParallelFor, EachItemAndNestedLoops)
{
  std::vector<std::int64_t> sums(37, 0);
  fcr::ParallelForEachItem(static_cast<std::int64_t>(sums.size()), [&](std::int64_t i) {
    // A loop inside a loop runs on the same pool without waiting on itself.
    std::vector<std::int64_t> inner(5000, i);
    fcr::ParallelFor(static_cast<std::int64_t>(inner.size()), [&](std::int64_t begin, std::int64_t end) {
      for (std::int64_t j = begin; j < end; ++j)
      {
        inner[j] += j;
      }
    }, 0, 100);
    sums[i] = std::accumulate(inner.begin(), inner.end(), std::int64_t(0));
  });
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(sums.size()); ++i)
  {
    EXPECT_EQ(sums[i], 5000 * i + 4999 * 5000 / 2);
  }
}

TEST(ParallelFor, AnExceptionInAChunkReachesTheCaller)
{
  EXPECT_THROW(fcr::ParallelFor(
                 100000,
                 [](std::int64_t begin, std::int64_t) {
                   if (begin > 0)
                   {
                     throw std::runtime_error("chunk failed");
                   }
                 },
                 4, 1000),
    std::runtime_error);
}

// `here` runs on the calling thread (it may report to a GUI); both have ended on return, and an
// exception of either reaches the caller only then.
TEST(ParallelFor, RunAlongsideRunsHereOnTheCallingThread)
{
  const std::thread::id caller = std::this_thread::get_id();
  std::thread::id ranHere;
  std::atomic<bool> elsewhereDone{ false };
  fcr::RunAlongside([&]() { elsewhereDone = true; }, [&]() { ranHere = std::this_thread::get_id(); });
  EXPECT_TRUE(elsewhereDone.load());
  EXPECT_EQ(ranHere, caller);

  std::atomic<bool> finished{ false };
  EXPECT_THROW(fcr::RunAlongside(
                 [&]() {
                   std::this_thread::sleep_for(std::chrono::milliseconds(20));
                   finished = true;
                 },
                 []() { throw std::invalid_argument("here failed"); }),
    std::invalid_argument);
  EXPECT_TRUE(finished.load()); // waited for, not left running on a dead frame
  EXPECT_THROW(fcr::RunAlongside([]() { throw std::runtime_error("elsewhere failed"); }, []() {}), std::runtime_error);
}
