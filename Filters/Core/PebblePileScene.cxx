#include "PebblePileScene.h"

#include "CubeSphere.h"
#include "SceneRandom.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fcr
{
namespace
{
constexpr double Slot = 0.06;               // pebble spacing in a layer, metres
constexpr double LayerHeight = 0.55 * Slot; // vertical spacing of the layers
constexpr double SlopeRun = LayerHeight / 0.7; // each layer's radius shrinks by this (35 degrees)
constexpr double Pi = 3.14159265358979323846;

struct SlotCentre
{
  double X, Z;
  int Layer;
};

/// The slots of a pile of base radius `radius`, bottom layer first, each layer from its middle out.
std::vector<SlotCentre> PileSlots(double radius)
{
  std::vector<SlotCentre> slots;
  for (int layer = 0;; ++layer)
  {
    const double r = radius - layer * SlopeRun;
    if (r < 0.5 * Slot)
    {
      break;
    }
    const double shift = (layer % 2) * 0.5 * Slot;
    const int reach = static_cast<int>(std::ceil(r / Slot)) + 1;
    std::vector<SlotCentre> ring;
    for (int j = -reach; j <= reach; ++j)
    {
      for (int i = -reach; i <= reach; ++i)
      {
        const double x = i * Slot + shift, z = j * Slot + shift;
        if (x * x + z * z <= r * r)
        {
          ring.push_back({ x, z, layer });
        }
      }
    }
    std::stable_sort(ring.begin(), ring.end(), [](const SlotCentre& a, const SlotCentre& b) {
      return a.X * a.X + a.Z * a.Z < b.X * b.X + b.Z * b.Z;
    });
    slots.insert(slots.end(), ring.begin(), ring.end());
  }
  return slots;
}

/// The first `count` slots of the smallest pile (radius in half slots) that has that many.
std::vector<SlotCentre> SlotsFor(std::int64_t count)
{
  for (double radius = Slot;; radius += 0.5 * Slot)
  {
    std::vector<SlotCentre> slots = PileSlots(radius);
    if (static_cast<std::int64_t>(slots.size()) >= count)
    {
      slots.resize(static_cast<std::size_t>(count));
      return slots;
    }
  }
}

Eigen::Matrix3d Rotation(double yaw, double tiltAxis, double tilt)
{
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Vector3::UnitY()).toRotationMatrix();
  const Vector3 axis(std::cos(tiltAxis), 0.0, std::sin(tiltAxis));
  return Eigen::AngleAxisd(tilt, axis).toRotationMatrix() * turn;
}
}

SceneMesh MakePebblePile(const PebblePileSettings& settings, const std::function<void(double)>& progress)
{
  const std::int64_t count = std::max<std::int64_t>(1, settings.PebbleCount);
  const std::vector<SlotCentre> slots = SlotsFor(count);
  double radius = 0.0;
  int layers = 0;
  for (const SlotCentre& s : slots)
  {
    radius = std::max(radius, std::hypot(s.X, s.Z));
    layers = std::max(layers, s.Layer + 1);
  }
  radius += Slot;
  SceneMesh scene;
  const double floorHalf = 1.6 * radius + Slot;
  // Pebbles come in steps of 12 n^2 faces: take the largest n within nine tenths of the budget
  // and give the floor what is left, so the total lands near the target.
  const double perPebble = 0.9 * settings.TargetFaces / static_cast<double>(count);
  const int n = std::max(1, static_cast<int>(std::floor(std::sqrt(perPebble / 12.0))));
  const double pebbleFaces = 12.0 * n * n * static_cast<double>(count);
  const double lightFaces = 8.0;
  const double floorFaces = std::max(2.0, settings.TargetFaces - pebbleFaces - lightFaces);
  const auto floorCells = GridCellsForFaces(2 * floorHalf, 2 * floorHalf, floorFaces);
  Material floor;
  floor.Reflectance = { 0.50f, 0.46f, 0.40f };
  scene.AddQuadGridFacing({ Vector3(-floorHalf, 0, -floorHalf), Vector3(-floorHalf, 0, floorHalf),
                      Vector3(floorHalf, 0, floorHalf), Vector3(floorHalf, 0, -floorHalf) },
    floorCells[0], floorCells[1], floor, "floor", Vector3::UnitY());
  const double lightHeight = layers * LayerHeight + 2.0 * radius;
  const double lightHalf = 0.5 * radius;
  Material light;
  light.Reflectance = { 0.0f, 0.0f, 0.0f };
  light.Emission = { 20.0f, 19.0f, 17.0f };
  scene.AddQuadGridFacing({ Vector3(lightHalf, lightHeight, -lightHalf), Vector3(lightHalf, lightHeight, lightHalf),
                      Vector3(-lightHalf, lightHeight, lightHalf), Vector3(-lightHalf, lightHeight, -lightHalf) },
    2, 2, light, "light", -Vector3::UnitY());

  const TriangleMesh unit = MakeCubeSphere(n);
  const std::int32_t part = scene.Part("pebbles");
  scene.Mesh.Points.reserve(scene.Mesh.Points.size() + unit.Points.size() * count);
  scene.Mesh.Triangles.reserve(scene.Mesh.Triangles.size() + unit.Triangles.size() * count);
  SceneRandom random(settings.Seed);
  TriangleMesh pebble = unit;
  for (std::int64_t k = 0; k < count; ++k)
  {
    const SlotCentre& slot = slots[static_cast<std::size_t>(k)];
    // Semi-axes: long and wide across the slot, thin upright; bumps add at most 6% to a radius,
    // and a tilt of at most 5 degrees, so a pebble stays inside its slot of its layer.
    const double across = random.Uniform(0.26, 0.40) * Slot;
    const Vector3 axes(across, random.Uniform(0.35, 0.75) * 0.22 * Slot, across * random.Uniform(0.6, 1.0));
    Vector3 bumpDirections[3];
    double bumpFrequencies[3], bumpPhases[3];
    for (int b = 0; b < 3; ++b)
    {
      const double polar = std::acos(random.Uniform(-1.0, 1.0)), azimuth = random.Uniform(0.0, 2 * Pi);
      bumpDirections[b] = Vector3(std::sin(polar) * std::cos(azimuth), std::cos(polar), std::sin(polar) * std::sin(azimuth));
      bumpFrequencies[b] = random.Uniform(1.5, 3.5);
      bumpPhases[b] = random.Uniform(0.0, 2 * Pi);
    }
    const Eigen::Matrix3d turn = Rotation(random.Uniform(0.0, 2 * Pi), random.Uniform(0.0, 2 * Pi),
      random.Uniform(0.0, 5.0 * Pi / 180.0));
    const double slack = 0.5 * Slot - 1.06 * axes[0];
    const Vector3 centre(slot.X + random.Uniform(-slack, slack), slot.Layer * LayerHeight + 0.5 * LayerHeight,
      slot.Z + random.Uniform(-slack, slack));
    const float grey = static_cast<float>(random.Uniform(0.25, 0.65));
    Material stone;
    stone.Reflectance = { std::min(0.95f, grey * static_cast<float>(random.Uniform(1.0, 1.15))), grey,
      grey * static_cast<float>(random.Uniform(0.8, 1.0)) };
    for (std::size_t p = 0; p < unit.Points.size(); ++p)
    {
      const Vector3& u = unit.Points[p];
      double bump = 1.0;
      for (int b = 0; b < 3; ++b)
      {
        bump += 0.02 * std::sin(bumpFrequencies[b] * bumpDirections[b].dot(u) + bumpPhases[b]);
      }
      pebble.Points[p] = centre + turn * (bump * u.cwiseProduct(axes));
    }
    const Index base = static_cast<Index>(scene.Mesh.Points.size());
    scene.Mesh.Points.insert(scene.Mesh.Points.end(), pebble.Points.begin(), pebble.Points.end());
    for (const Triangle& t : unit.Triangles)
    {
      scene.Mesh.Triangles.push_back({ t[0] + base, t[1] + base, t[2] + base });
    }
    scene.Reflectance.resize(scene.Mesh.Triangles.size(), stone.Reflectance);
    scene.Emission.resize(scene.Mesh.Triangles.size(), stone.Emission);
    scene.PartIds.resize(scene.Mesh.Triangles.size(), part);
    if (progress && (k + 1) % 1000 == 0)
    {
      progress(static_cast<double>(k + 1) / count);
    }
  }
  return scene;
}

} // namespace fcr
