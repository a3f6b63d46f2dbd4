#pragma once
/// @file SceneRandom.h
/// @brief Seeded random numbers that come out the same on every platform and library.
///
/// std::mt19937_64 is specified bit for bit by the standard; the standard distributions are not,
/// so the conversion to [0, 1) is written out here.

#include <cstdint>
#include <random>

namespace fcr
{

class SceneRandom
{
public:
  explicit SceneRandom(std::uint64_t seed)
    : Engine(seed)
  {
  }
  /// Uniform in [0, 1): the top 53 bits of the engine's output.
  double Uniform() { return static_cast<double>(this->Engine() >> 11) * 0x1.0p-53; }
  double Uniform(double low, double high) { return low + (high - low) * this->Uniform(); }

private:
  std::mt19937_64 Engine;
};

} // namespace fcr
