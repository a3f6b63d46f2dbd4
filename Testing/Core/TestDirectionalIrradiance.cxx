#include "DirectionalIrradiance.h"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <random>

using fcr::DirectionalIrradiance;
using fcr::Vector3;

namespace
{
/// The same sums kept the eager way: every class stored, zero until light arrives.
struct WholeArray
{
  std::array<Eigen::Matrix3f, DirectionalIrradiance::Classes> Vectors;
  std::uint32_t Used = 0;
  WholeArray()
  {
    for (Eigen::Matrix3f& v : this->Vectors)
    {
      v.setZero();
    }
  }
  void Add(const Vector3& direction, const Vector3& amount)
  {
    const int k = DirectionalIrradiance::ClassOf(direction);
    this->Vectors[k] += (direction * amount.transpose()).cast<float>();
    this->Used |= std::uint32_t(1) << k;
  }
  void Add(const WholeArray& other)
  {
    for (int k = 0; k < DirectionalIrradiance::Classes; ++k)
    {
      if ((other.Used >> k) & 1u)
      {
        this->Vectors[k] += other.Vectors[k];
      }
    }
    this->Used |= other.Used;
  }
};

/// Adds `adds` random links to both.
void AddRandom(std::mt19937_64& random, DirectionalIrradiance& lazy, WholeArray& whole, int adds)
{
  std::normal_distribution<double> normal;
  for (int i = 0; i < adds; ++i)
  {
    const Vector3 direction(normal(random), normal(random), normal(random));
    const Vector3 amount(normal(random), normal(random), normal(random));
    lazy.Add(direction, amount);
    whole.Add(direction, amount);
  }
}

bool SameBits(const Eigen::Matrix3f& a, const Eigen::Matrix3f& b)
{
  return std::memcmp(a.data(), b.data(), sizeof(float) * 9) == 0;
}

/// Every class of `lazy` as read through Class is `whole`'s, to the bit.
bool SameBits(const DirectionalIrradiance& lazy, const WholeArray& whole)
{
  for (int k = 0; k < DirectionalIrradiance::Classes; ++k)
  {
    if (!SameBits(lazy.Class(k), whole.Vectors[k]))
    {
      return false;
    }
  }
  return lazy.Used == whole.Used;
}

bool SameBits(const DirectionalIrradiance& a, const DirectionalIrradiance& b)
{
  for (int k = 0; k < DirectionalIrradiance::Classes; ++k)
  {
    if (!SameBits(a.Class(k), b.Class(k)))
    {
      return false;
    }
  }
  return a.Used == b.Used;
}
} // namespace

// Classes outside Used are never written: what Add, += and Received give is still what a whole
// array of classes, zero until used, gives, to the bit.
TEST(DirectionalIrradiance, LazyClassesSumAsAWholeArray)
{
  std::mt19937_64 random(11);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial)
  {
    DirectionalIrradiance a, b;
    WholeArray wholeA, wholeB;
    AddRandom(random, a, wholeA, trial % 9);
    AddRandom(random, b, wholeB, (trial / 9) % 7);
    ASSERT_TRUE(SameBits(a, wholeA)) << "trial " << trial;
    a += b;
    wholeA.Add(wholeB);
    ASSERT_TRUE(SameBits(a, wholeA)) << "trial " << trial;
    const Vector3 n = Vector3(normal(random), normal(random), normal(random)).normalized();
    Vector3 received = Vector3::Zero();
    for (int k = 0; k < DirectionalIrradiance::Classes; ++k)
    {
      if ((wholeA.Used >> k) & 1u)
      {
        received += (wholeA.Vectors[k].cast<double>().transpose() * n).cwiseMax(0.0);
      }
    }
    ASSERT_EQ(a.Received(n), received) << "trial " << trial;
  }
}

// Copies, assignments and Replace leave the source's classes and nothing of the target's.
TEST(DirectionalIrradiance, ReplaceIsAWholeCopy)
{
  std::mt19937_64 random(7);
  for (int trial = 0; trial < 200; ++trial)
  {
    DirectionalIrradiance target, source;
    WholeArray wholeTarget, wholeSource;
    AddRandom(random, target, wholeTarget, trial % 9);
    AddRandom(random, source, wholeSource, (trial / 9) % 7);
    DirectionalIrradiance assigned = target;
    assigned = source;
    const DirectionalIrradiance copied(source);
    target.Replace(source);
    ASSERT_TRUE(SameBits(target, wholeSource)) << "trial " << trial;
    ASSERT_TRUE(SameBits(assigned, wholeSource)) << "trial " << trial;
    ASSERT_TRUE(SameBits(copied, wholeSource)) << "trial " << trial;
  }
  DirectionalIrradiance lit;
  WholeArray whole;
  AddRandom(random, lit, whole, 20);
  ASSERT_NE(lit.Used, 0u);
  lit.Replace(DirectionalIrradiance());
  EXPECT_TRUE(SameBits(lit, DirectionalIrradiance()));
  EXPECT_EQ(lit.Used, 0u);
  EXPECT_TRUE(SameBits(lit.Class(3), Eigen::Matrix3f::Zero()));
}

// Touch zeroes a class the first time only.
TEST(DirectionalIrradiance, TouchStartsFromZero)
{
  DirectionalIrradiance d;
  d.Vectors[0].setConstant(5.0f); // what an unused class may hold
  d.Touch(0)(0, 1) += 2.0f;
  d.Touch(0)(0, 1) += 1.0f;
  EXPECT_EQ(d.Used, 1u);
  EXPECT_EQ(d.Class(0)(0, 1), 3.0f);
  EXPECT_EQ(d.Class(0)(1, 1), 0.0f);
  d.Replace(DirectionalIrradiance()); // emptied: the stale value is no longer read
  EXPECT_EQ(d.Used, 0u);
  EXPECT_EQ(d.Class(0)(0, 1), 0.0f);
}
