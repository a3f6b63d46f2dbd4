#pragma once
/// @file DirectionalIrradiance.h
/// @brief Irradiance vectors kept apart by the direction the light arrives from.
///
/// The paper gives every element one irradiance vector E per colour channel, and a face takes
/// max(n . E, 0). Light from opposite sides then cancels before any face clips it: a ball in the
/// middle of a uniformly bright room gets E = 0 and goes black, however finely the walls are
/// linked. So each element keeps one vector per direction class of its links (26 classes, the
/// faces, edges and corners of a cube around it), and a face receives the sum over the classes
/// of max(n . E_class, 0); for light from one direction that is the paper's rule. Measured on a
/// ball in a uniformly emitting room (true irradiance 1 everywhere): mean 0.27 with one vector,
/// 0.88 with 6 classes, 0.90 with 14, 1.00 with 26 (Epsilon 1e-4). Stored in single precision:
/// about 1 KB per element.

#include "TriangleMesh.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>

namespace fcr
{

struct DirectionalIrradiance
{
  static constexpr int Classes = 27;
  /// Per class, one irradiance vector per colour channel (the columns). In Scalar transfer
  /// mode, row 0 of class 0 holds the scalar irradiance per channel. Only the classes in Used
  /// hold values (read them through Used, Class or Touch); the others are left unwritten, so
  /// that making, copying and replacing cost what the classes in use do, not 1 KB: the gather,
  /// push-pull and the closures' walks make or copy one per element and pass.
  std::array<Eigen::Matrix3f, Classes> Vectors;
  /// Bit k set: class k holds a value (most elements see light from a few classes only).
  std::uint32_t Used = 0;

  DirectionalIrradiance() = default;
  DirectionalIrradiance(const DirectionalIrradiance& other) { this->Replace(other); }
  DirectionalIrradiance& operator=(const DirectionalIrradiance& other)
  {
    this->Replace(other);
    return *this;
  }

  /// The same as *this = other, writing only the classes other uses.
  void Replace(const DirectionalIrradiance& other)
  {
    for (std::uint32_t used = other.Used; used != 0; used &= used - 1)
    {
      const int k = __builtin_ctz(used);
      this->Vectors[k] = other.Vectors[k];
    }
    this->Used = other.Used;
  }

  /// Class k, zero when not in use.
  Eigen::Matrix3f Class(int k) const
  {
    return (this->Used >> k) & 1u ? this->Vectors[k] : Eigen::Matrix3f::Zero();
  }

  /// Class k to add to: set to zero and marked used the first time.
  Eigen::Matrix3f& Touch(int k)
  {
    const std::uint32_t bit = std::uint32_t(1) << k;
    if (!(this->Used & bit))
    {
      this->Vectors[k].setZero();
      this->Used |= bit;
    }
    return this->Vectors[k];
  }

  /// The class of light arriving along `towardSource`.
  static int ClassOf(const Vector3& towardSource)
  {
    // Each axis splits into three at 22.5 degrees (tan = 0.414) from the largest component:
    // 26 classes around the sphere (the 27th, all zero, never happens).
    const double largest = towardSource.cwiseAbs().maxCoeff();
    int index = 0;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double d = towardSource[axis];
      index = 3 * index + (d > 0.414 * largest ? 2 : d < -0.414 * largest ? 0 : 1);
    }
    return index;
  }

  /// Adds the irradiance vector direction * amount[c] for each channel c.
  void Add(const Vector3& direction, const Vector3& amount)
  {
    this->Touch(ClassOf(direction)) += (direction * amount.transpose()).cast<float>();
  }

  /// What a surface of unit normal n receives, per channel: sum over classes of max(n . E, 0).
  Vector3 Received(const Vector3& normal) const
  {
    Vector3 sum = Vector3::Zero();
    for (std::uint32_t used = this->Used; used != 0; used &= used - 1)
    {
      const Eigen::Matrix3f& v = this->Vectors[__builtin_ctz(used)];
      sum += (v.cast<double>().transpose() * normal).cwiseMax(0.0);
    }
    return sum;
  }

  /// Sum over classes of |E| per channel: what a surface facing each class's light would receive.
  Vector3 Magnitude() const
  {
    Vector3 sum = Vector3::Zero();
    for (std::uint32_t used = this->Used; used != 0; used &= used - 1)
    {
      sum += this->Vectors[__builtin_ctz(used)].cast<double>().colwise().norm().transpose();
    }
    return sum;
  }

  DirectionalIrradiance& operator+=(const DirectionalIrradiance& other)
  {
    for (std::uint32_t used = other.Used; used != 0; used &= used - 1)
    {
      const int k = __builtin_ctz(used);
      this->Touch(k) += other.Vectors[k]; // zero plus the value, as before the lazy classes (-0 too)
    }
    return *this;
  }
};

} // namespace fcr
