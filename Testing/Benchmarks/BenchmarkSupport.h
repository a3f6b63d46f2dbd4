#pragma once
// What the benchmark programs share: each measurement runs in a fresh child process (so its
// peak memory is its own) and sends back a plain struct through a pipe; the median of the
// runs is reported.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace benchmark
{

/// A line of /proc/self/status in kB (VmRSS, VmHWM).
inline long StatusKilobytes(const char* key)
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind(key, 0) == 0)
    {
      return std::atol(line.c_str() + std::strlen(key) + 1);
    }
  }
  return -1;
}

/// Processor seconds (user and system, all threads) this process has used.
inline double CpuSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

/// Runs `work()` (returning a trivially copyable Measurement) in a child process. Exits the
/// program, naming `what`, when the child fails.
template <typename Measurement, typename Work>
Measurement InChild(const Work& work, const std::string& what)
{
  static_assert(std::is_trivially_copyable<Measurement>::value, "sent through a pipe");
  int channel[2];
  if (pipe(channel) != 0)
  {
    std::perror("pipe");
    std::exit(1);
  }
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(channel[0]);
    const Measurement m = work();
    if (write(channel[1], &m, sizeof m) != sizeof m)
    {
      _exit(1);
    }
    _exit(0);
  }
  close(channel[1]);
  Measurement m;
  const ssize_t got = read(channel[0], &m, sizeof m);
  close(channel[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (got != sizeof m || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    std::fprintf(stderr, "measurement failed (%s)\n", what.c_str());
    std::exit(1);
  }
  return m;
}

/// The run with the median `Seconds`.
template <typename Measurement>
Measurement Median(std::vector<Measurement> runs)
{
  std::sort(runs.begin(), runs.end(), [](const Measurement& a, const Measurement& b) { return a.Seconds < b.Seconds; });
  return runs[runs.size() / 2];
}

/// "a,b,c" as numbers.
inline std::vector<long> NumberList(const char* text)
{
  std::vector<long> values;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ','))
  {
    values.push_back(std::atol(item.c_str()));
  }
  return values;
}

} // namespace benchmark
