#include "MonteCarloReference.h"

#include "EmitterSampler.h"
#include "ParallelFor.h"
#include "SurfaceSampling.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

namespace fcr
{

/// What every path reads: unit normals, the emitters, and how far ray origins are lifted off
/// their surface (Embree's triangles are single precision: a point on one face can lie just
/// below a coplanar neighbour, whose back a grazing ray would then meet).
struct MonteCarloReference::Scene
{
  LargeVector<Vector3> Normals; ///< zero for faces without area
  std::unique_ptr<EmitterSampler> Emitters;
  double Lift = 0.0;
};

MonteCarloReference::MonteCarloReference(
  const TriangleMesh& mesh, const SurfaceMaterials& materials, const RayCaster& rays, const ReferenceSettings& settings)
  : Mesh(mesh)
  , Materials(materials)
  , Rays(rays)
  , Settings(settings)
{
}

namespace
{
/// The power heuristic (Veach 1997): the weight of a sample drawn with density `mine` when the
/// other strategy would have drawn it with density `other` (both per solid angle).
inline double PowerHeuristic(double mine, double other)
{
  const double a = mine * mine, b = other * other;
  return a > 0.0 ? a / (a + b) : 0.0;
}

/// Density per solid angle, at a receiver, of cosine-weighted directions.
inline double CosineDensity(double cosReceiver)
{
  return cosReceiver / M_PI;
}
} // namespace

Vector3 MonteCarloReference::DirectIrradiance(const Scene& scene, Index face, const Vector3& x, const Vector3& n,
  bool bounceFollows, std::mt19937_64& random, std::int64_t& rays) const
{
  const double u0 = Uniform01(random), u1 = Uniform01(random), u2 = Uniform01(random);
  const EmitterSampler::Sample light = scene.Emitters->Draw(u0, u1, u2);
  if (light.Face == face)
  {
    return Vector3::Zero(); // a flat face does not light itself (nor does a bounce ray meet it)
  }
  Vector3 w = light.Point - x;
  const double r2 = w.squaredNorm();
  if (!(r2 > 0.0))
  {
    return Vector3::Zero();
  }
  w /= std::sqrt(r2);
  const double cosReceiver = n.dot(w);
  const double facing = -scene.Normals[light.Face].dot(w); // > 0: x sees the emitter's front
  const double cosEmitter = this->Settings.TwoSided ? std::abs(facing) : facing;
  if (cosReceiver <= 0.0 || cosEmitter <= 0.0)
  {
    return Vector3::Zero();
  }
  ++rays;
  const Vector3 from = x + scene.Lift * n;
  const Vector3 to = light.Point + (facing > 0.0 ? scene.Lift : -scene.Lift) * scene.Normals[light.Face];
  if (this->Rays.Occluded(from, to, 1e-6))
  {
    return Vector3::Zero();
  }
  // Radiance e / pi times cos at x over the density per solid angle, weighed against the
  // cosine-weighted bounce that could have found the same point (if one follows).
  const double density = light.Density * r2 / cosEmitter;
  const double weight = bounceFollows ? PowerHeuristic(density, CosineDensity(cosReceiver)) : 1.0;
  return this->Materials.Emission[light.Face] * (weight * cosReceiver / (M_PI * density));
}

Vector3 MonteCarloReference::TracePath(
  const Scene& scene, Index face, int side, std::mt19937_64& random, std::int64_t& rays) const
{
  const Triangle& t = this->Mesh.Triangles[face];
  const double u1 = Uniform01(random), u2 = Uniform01(random);
  Vector3 x = UniformPointOnTriangle(this->Mesh.Points[t[0]], this->Mesh.Points[t[1]], this->Mesh.Points[t[2]], u1, u2);
  Vector3 n = side * scene.Normals[face];
  Vector3 weight = Vector3::Ones();
  Vector3 irradiance = Vector3::Zero();
  const bool lights = !scene.Emitters->Empty();
  for (int bounce = 0;; ++bounce)
  {
    const bool last = this->Settings.MaximumDepth > 0 && bounce >= this->Settings.MaximumDepth;
    if (lights)
    {
      irradiance += weight.cwiseProduct(this->DirectIrradiance(scene, face, x, n, !last, random, rays));
    }
    if (last)
    {
      break;
    }
    // With cosine-weighted directions the irradiance estimate at x is the radiosity where the
    // ray lands: its emission (weighed against next-event estimation) and rho H there.
    const double v1 = Uniform01(random), v2 = Uniform01(random);
    const Vector3 direction = CosineDirection(n, v1, v2);
    const Vector3 origin = x + scene.Lift * n;
    ++rays;
    const RayHit hit = this->Rays.ClosestHit(origin, direction, face);
    if (!hit.Hit())
    {
      break;
    }
    const Vector3& hitNormal = scene.Normals[hit.Face];
    const double facing = -direction.dot(hitNormal); // > 0: the ray meets the front
    if (facing == 0.0 || (facing < 0.0 && !this->Settings.TwoSided))
    {
      break; // a back side is black
    }
    const double emitterDensity = lights ? scene.Emitters->Density(hit.Face) : 0.0;
    if (emitterDensity > 0.0)
    {
      // The emission met, e per unit irradiance (cosine sampling cancels cos / pi), weighed
      // against next-event estimation, which draws this point with the density below.
      const double lightDensity = emitterDensity * hit.Distance * hit.Distance / std::abs(facing);
      const double w = PowerHeuristic(CosineDensity(n.dot(direction)), lightDensity);
      irradiance += weight.cwiseProduct(this->Materials.Emission[hit.Face]) * w;
    }
    const Vector3& rho = this->Materials.Reflectance[hit.Face];
    weight = weight.cwiseProduct(rho);
    const double survival = rho.maxCoeff();
    if (!(survival > 0.0))
    {
      break;
    }
    if (bounce >= this->Settings.RouletteDepth)
    {
      if (Uniform01(random) >= survival)
      {
        break;
      }
      weight /= survival;
    }
    x = origin + hit.Distance * direction;
    n = facing > 0.0 ? hitNormal : Vector3(-hitNormal);
    face = hit.Face;
  }
  return irradiance;
}

MonteCarloReference::FaceEstimate MonteCarloReference::EstimateFace(const Scene& scene, Index face, int side) const
{
  FaceEstimate estimate;
  if (scene.Normals[face].isZero())
  {
    return estimate; // no area: nothing arrives
  }
  std::mt19937_64 random = FaceStream(this->Settings.Seed, face, side);
  // Welford's running mean and sum of squared deviations, per channel.
  Vector3 mean = Vector3::Zero(), squares = Vector3::Zero();
  const int paths = std::max(1, this->Settings.PathsPerFace);
  for (int i = 1; i <= paths; ++i)
  {
    const Vector3 h = this->TracePath(scene, face, side, random, estimate.Rays);
    const Vector3 delta = h - mean;
    mean += delta / i;
    squares += delta.cwiseProduct(h - mean);
  }
  estimate.Irradiance = mean;
  // The standard error of the mean: sqrt(sample variance / paths).
  estimate.StandardError = paths > 1 ? Vector3((squares / (double(paths - 1) * paths)).cwiseSqrt()) : Vector3::Zero();
  return estimate;
}

bool MonteCarloReference::Run(const Progress& progress)
{
  const auto start = std::chrono::steady_clock::now();
  this->Stats = ReferenceStatistics();
  const Index faces = this->Mesh.FaceCount();
  Scene scene;
  scene.Normals.resize(faces);
  for (Index f = 0; f < faces; ++f)
  {
    const Vector3 n = this->Mesh.DoubleAreaNormal(f);
    const double length = n.norm();
    scene.Normals[f] = length > 0.0 ? Vector3(n / length) : Vector3::Zero();
  }
  scene.Emitters = std::make_unique<EmitterSampler>(this->Mesh, this->Materials.Emission);
  Vector3 low = Vector3::Constant(HUGE_VAL), high = Vector3::Constant(-HUGE_VAL);
  double largest = 0.0;
  for (const Vector3& p : this->Mesh.Points)
  {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
    largest = std::max(largest, p.cwiseAbs().maxCoeff());
  }
  // 1e-5 of the scene's size, but at least about 64 float steps at its largest coordinate
  // (a small scene far from the origin).
  scene.Lift = faces > 0 ? std::max(1e-5 * (high - low).norm(), 4e-6 * largest) : 0.0;

  // Tasks are (face, side) pairs, both sides of a face next to each other. They run in blocks
  // so that progress and abort are handled between blocks, from this thread; inside a block
  // threads take tasks one by one (faces cost very different amounts).
  const int sides = this->Settings.TwoSided ? 2 : 1;
  const Index tasks = faces * sides;
  std::vector<FaceEstimate> results(static_cast<std::size_t>(tasks));
  const unsigned threads =
    this->Settings.ThreadCount > 0 ? this->Settings.ThreadCount : std::max(1u, std::thread::hardware_concurrency());
  const Index block = std::max<Index>(1, (tasks + 99) / 100);
  for (Index begin = 0; begin < tasks; begin += block)
  {
    const Index end = std::min(tasks, begin + block);
    std::atomic<Index> next{ begin };
    ParallelFor(
      threads,
      [&](std::int64_t, std::int64_t) {
        for (Index task = next++; task < end; task = next++)
        {
          results[task] = this->EstimateFace(scene, task / sides, task % sides == 0 ? 1 : -1);
        }
      },
      threads, 1);
    if (progress && !progress(static_cast<double>(end) / tasks))
    {
      this->Stats.Aborted = true;
      return false;
    }
  }

  this->Radiosity.assign(faces, Vector3::Zero());
  this->Irradiance.assign(faces, Vector3::Zero());
  this->RadiosityStandardError.assign(faces, Vector3::Zero());
  this->RadiosityBack.clear();
  this->IrradianceBack.clear();
  this->RadiosityBackStandardError.clear();
  if (sides == 2)
  {
    this->RadiosityBack.assign(faces, Vector3::Zero());
    this->IrradianceBack.assign(faces, Vector3::Zero());
    this->RadiosityBackStandardError.assign(faces, Vector3::Zero());
  }
  for (Index task = 0; task < tasks; ++task)
  {
    const Index f = task / sides;
    const bool front = task % sides == 0;
    const FaceEstimate& estimate = results[task];
    const Vector3& rho = this->Materials.Reflectance[f];
    (front ? this->Irradiance : this->IrradianceBack)[f] = estimate.Irradiance;
    (front ? this->Radiosity : this->RadiosityBack)[f] =
      this->Materials.Emission[f] + rho.cwiseProduct(estimate.Irradiance);
    (front ? this->RadiosityStandardError : this->RadiosityBackStandardError)[f] =
      rho.cwiseProduct(estimate.StandardError);
    this->Stats.Rays += estimate.Rays;
    this->Stats.Paths += scene.Normals[f].isZero() ? 0 : std::max(1, this->Settings.PathsPerFace);
  }
  this->Stats.EmittingFaces = scene.Emitters->Count();
  this->Stats.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress)
  {
    progress(1.0);
  }
  return true;
}

} // namespace fcr
