#include "DirectionalIrradiance.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

using fcr::DirectionalIrradiance;
using fcr::Vector3;

namespace
{
DirectionalIrradiance Random(std::mt19937_64& random, int adds)
{
  std::normal_distribution<double> normal;
  DirectionalIrradiance d;
  for (int i = 0; i < adds; ++i)
  {
    d.Add(Vector3(normal(random), normal(random), normal(random)), Vector3(normal(random), normal(random), normal(random)));
  }
  return d;
}

bool SameBits(const DirectionalIrradiance& a, const DirectionalIrradiance& b)
{
  for (int k = 0; k < DirectionalIrradiance::Classes; ++k)
  {
    if (std::memcmp(a.Vectors[k].data(), b.Vectors[k].data(), sizeof(float) * 9) != 0)
    {
      return false;
    }
  }
  return a.Used == b.Used;
}
} // namespace

// Replace writes only the classes either side uses, and leaves exactly what a whole copy leaves.
TEST(DirectionalIrradiance, ReplaceIsAWholeCopy)
{
  std::mt19937_64 random(7);
  for (int trial = 0; trial < 200; ++trial)
  {
    DirectionalIrradiance target = Random(random, trial % 9);
    const DirectionalIrradiance source = Random(random, (trial / 9) % 7);
    DirectionalIrradiance copied = target;
    copied = source;
    target.Replace(source);
    ASSERT_TRUE(SameBits(target, copied)) << "trial " << trial;
  }
  DirectionalIrradiance lit = Random(random, 20);
  ASSERT_NE(lit.Used, 0u);
  lit.Replace(DirectionalIrradiance());
  EXPECT_TRUE(SameBits(lit, DirectionalIrradiance()));
}
