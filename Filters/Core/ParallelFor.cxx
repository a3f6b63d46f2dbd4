#include "ParallelFor.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_group.h>

#include <exception>

namespace fcr
{
namespace detail
{
void RunTasks(std::int64_t count, const std::function<void(std::int64_t)>& work)
{
  if (count <= 1)
  {
    for (std::int64_t c = 0; c < count; ++c)
    {
      work(c);
    }
    return;
  }
  // One task per index (grain 1, never split further or merged): the callers size their chunks
  // and count their workers themselves.
  tbb::parallel_for(
    tbb::blocked_range<std::int64_t>(0, count, 1),
    [&work](const tbb::blocked_range<std::int64_t>& range) {
      for (std::int64_t c = range.begin(); c < range.end(); ++c)
      {
        work(c);
      }
    },
    tbb::simple_partitioner());
}
} // namespace detail

void RunAlongside(const std::function<void()>& elsewhere, const std::function<void()>& here)
{
  tbb::task_group group;
  group.run(elsewhere);
  std::exception_ptr failed;
  try
  {
    here();
  }
  catch (...)
  {
    failed = std::current_exception();
  }
  group.wait(); // rethrows what `elsewhere` threw
  if (failed)
  {
    std::rethrow_exception(failed);
  }
}
} // namespace fcr
