// The Monte Carlo reference against answers nobody has to trust (../shared/DESIGN.md): the
// closed furnace, direct light under a coaxial disk (open and half blocked by a one-sided
// screen); that its standard errors are honest and fall as 1/sqrt(paths); and what users rely
// on (the same result for any thread count, two sides, progress and abort).
#include "AnalyticFormFactors.h"
#include "EmbreeRayCaster.h"
#include "MeshFixtures.h"
#include "MonteCarloReference.h"
#include "SolverFixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

using namespace fcr;
using namespace fcr::fixtures;

namespace
{

/// A lit mesh, one-sided black by default, that the reference runs on.
struct Scene : LitMesh
{
  explicit Scene(TriangleMesh mesh, const Vector3& reflectance = Vector3::Zero(), const Vector3& emission = Vector3::Zero())
    : LitMesh(std::move(mesh), reflectance, emission)
  {
  }

  std::unique_ptr<MonteCarloReference> Run(const ReferenceSettings& settings) const
  {
    auto reference = std::make_unique<MonteCarloReference>(this->Mesh, this->Materials, *this->Rays, settings);
    reference->Run();
    return reference;
  }
};

ReferenceSettings WithPaths(int paths)
{
  ReferenceSettings settings;
  settings.PathsPerFace = paths;
  return settings;
}

double LampArea(const TriangleMesh& mesh, Index faces)
{
  double area = 0.0;
  for (Index f = 0; f < faces; ++f)
  {
    area += mesh.Area(f);
  }
  return area;
}

/// Prints a measured value, so the test log keeps the numbers.
void Measured(const char* what, double value)
{
  std::printf("[ measured ] %s %.6g\n", what, value);
}

} // namespace

TEST(MonteCarloReference, ClosedFurnaceIsUniformWithHonestErrors)
{
  // Uniform emission e = 1 and reflectance rho = 0.5 inside a closed surface: B = e / (1 - rho) = 2.
  const Scene scene(InwardSphere(2), Vector3::Constant(0.5), Vector3::Constant(1.0));
  const auto reference = scene.Run(WithPaths(512));
  const Index faces = scene.Mesh.FaceCount();
  double worst = 0.0, squaredZ = 0.0, meanRelativeError = 0.0;
  int beyondThree = 0;
  for (Index f = 0; f < faces; ++f)
  {
    const double b = reference->Radiosity[f][0], error = reference->RadiosityStandardError[f][0];
    ASSERT_GT(error, 0.0);
    worst = std::max(worst, std::abs(b / 2.0 - 1.0));
    const double z = (b - 2.0) / error;
    squaredZ += z * z;
    beyondThree += std::abs(z) > 3.0 ? 1 : 0;
    meanRelativeError += error / b / faces;
    EXPECT_EQ(reference->Radiosity[f], Vector3::Constant(b)) << "grey materials, grey result";
  }
  const double rmsZ = std::sqrt(squaredZ / faces);
  Measured("furnace: worst face relative error", worst);
  Measured("furnace: mean relative standard error", meanRelativeError);
  Measured("furnace: rms of (B - 2) / standard error", rmsZ);
  EXPECT_LT(worst, 0.01) << "every face within 1% of e / (1 - rho)";
  // The errors are what they claim: deviations in units of the standard error have a
  // root mean square near 1, and at most a few faces lie beyond 3 of them (0.3% expected).
  EXPECT_GT(rmsZ, 0.8);
  EXPECT_LT(rmsZ, 1.25);
  EXPECT_LE(beyondThree, faces / 50);
  EXPECT_EQ(reference->Statistics().Paths, 512 * faces);
  EXPECT_GT(reference->Statistics().Rays, 2 * reference->Statistics().Paths) << "paths bounce";
  EXPECT_EQ(reference->Statistics().EmittingFaces, faces);
}

TEST(MonteCarloReference, StandardErrorFallsAsOneOverTheSquareRootOfThePaths)
{
  const Scene scene(InwardSphere(1), Vector3(0.7, 0.5, 0.3), Vector3::Constant(1.0));
  auto meanError = [&scene](int paths) {
    const auto reference = scene.Run(WithPaths(paths));
    double sum = 0.0;
    for (const Vector3& e : reference->RadiosityStandardError)
    {
      sum += e.sum();
    }
    return sum;
  };
  const double coarse = meanError(100), fine = meanError(1600);
  Measured("standard error at 100 paths over that at 1600 (expected 4)", coarse / fine);
  EXPECT_NEAR(coarse / fine, 4.0, 0.4);
}

/// The receiver's mean irradiance (channel c) over faces [begin, end) of equal area, and the
/// standard error of that mean from the faces' own.
struct ReceiverMean
{
  double Value = 0.0, StandardError = 0.0;
};
ReceiverMean MeanIrradiance(const LargeVector<Vector3>& irradiance, const LargeVector<Vector3>& radiosityError,
  double reflectance, Index begin, Index end, int c = 0)
{
  ReceiverMean mean;
  const double n = static_cast<double>(end - begin);
  for (Index f = begin; f < end; ++f)
  {
    mean.Value += irradiance[f][c] / n;
    const double error = radiosityError[f][c] / reflectance; // of the irradiance
    mean.StandardError += error * error / (n * n);
  }
  mean.StandardError = std::sqrt(mean.StandardError);
  return mean;
}

TEST(MonteCarloReference, DirectLightUnderACoaxialDisk)
{
  // Irradiance M R^2 / (R^2 + h^2) under a lamp of exitance M and radius R at height h, on a
  // receiver 0.02 wide (32 faces): their mean within 3 standard errors and 1%, each face within
  // 4 of its standard errors.
  for (const double h : { 0.5, 1.0, 2.0 })
  {
    TriangleMesh mesh = Disk(1.0, 8, h, true);
    const Index lampFaces = mesh.FaceCount();
    const double formFactor = analytic::PointToCoaxialDisk(std::sqrt(LampArea(mesh, lampFaces) / M_PI), h);
    Append(mesh, Grid(4, 0.02), Vector3(-0.01, -0.01, 0.0));
    Scene scene(std::move(mesh));
    const Vector3 exitance(2.0, 1.0, 0.5);
    for (Index f = 0; f < lampFaces; ++f)
    {
      scene.Materials.Emission[f] = exitance;
    }
    for (Index f = lampFaces; f < scene.Mesh.FaceCount(); ++f)
    {
      scene.Materials.Reflectance[f] = Vector3::Constant(0.5);
    }
    const auto reference = scene.Run(WithPaths(2048));
    for (int c = 0; c < 3; ++c)
    {
      const double expected = exitance[c] * formFactor;
      const ReceiverMean mean = MeanIrradiance(
        reference->Irradiance, reference->RadiosityStandardError, 0.5, lampFaces, scene.Mesh.FaceCount(), c);
      EXPECT_NEAR(mean.Value / expected, 1.0, 0.01) << "h = " << h;
      EXPECT_LT(std::abs(mean.Value - expected), 3.0 * mean.StandardError) << "h = " << h;
      if (c == 0)
      {
        std::printf("[ measured ] coaxial disk, h = %.1f: mean irradiance over the expected %.5f, standard error %.5f\n",
          h, mean.Value / expected, mean.StandardError / expected);
      }
    }
    for (Index f = lampFaces; f < scene.Mesh.FaceCount(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double expected = exitance[c] * formFactor;
        const double error = reference->RadiosityStandardError[f][c] / 0.5;
        EXPECT_LT(std::abs(reference->Irradiance[f][c] - expected), 4.0 * error) << "h = " << h << " face " << f;
        EXPECT_NEAR(reference->Radiosity[f][c], 0.5 * reference->Irradiance[f][c], 1e-12);
      }
    }
    for (Index f = 0; f < lampFaces; ++f)
    {
      EXPECT_EQ(reference->Radiosity[f], exitance) << "the lamp reflects nothing";
    }
  }
}

TEST(MonteCarloReference, BackOfAOneSidedScreenIsBlack)
{
  // A lamp (radius 1, height 1, exitance 1) over the receiver; halfway up, a screen of radius
  // 0.25 facing up to the lamp with reflectance 0.9. It hides the lamp's middle (radius 0.5)
  // and shows the receiver its back, which is black: H = F(1, 1) - F(0.5, 1) = 0.3. Were the
  // back to shine like the front, the receiver would get 0.9 * 0.8 * F(0.25, 0.5) = 0.144 more.
  TriangleMesh mesh = Disk(1.0, 8, 1.0, true);
  const Index lampFaces = mesh.FaceCount();
  const double lampRadius = std::sqrt(LampArea(mesh, lampFaces) / M_PI);
  Append(mesh, Disk(0.25, 4, 0.5, false), Vector3::Zero());
  const Index screenEnd = mesh.FaceCount();
  const double screenRadius = std::sqrt((LampArea(mesh, screenEnd) - LampArea(mesh, lampFaces)) / M_PI);
  Append(mesh, Grid(4, 0.02), Vector3(-0.01, -0.01, 0.0));
  Scene scene(std::move(mesh));
  for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
  {
    scene.Materials.Emission[f] = Vector3::Constant(f < lampFaces ? 1.0 : 0.0);
    scene.Materials.Reflectance[f] = Vector3::Constant(f < lampFaces ? 0.0 : (f < screenEnd ? 0.9 : 0.5));
  }
  const double expected =
    analytic::PointToCoaxialDisk(lampRadius, 1.0) - analytic::PointToCoaxialDisk(2.0 * screenRadius, 1.0);
  const auto reference = scene.Run(WithPaths(2048));
  const ReceiverMean mean =
    MeanIrradiance(reference->Irradiance, reference->RadiosityStandardError, 0.5, screenEnd, scene.Mesh.FaceCount());
  Measured("half-blocked disk: mean irradiance over the expected", mean.Value / expected);
  EXPECT_NEAR(mean.Value / expected, 1.0, 0.015);
  EXPECT_LT(std::abs(mean.Value - expected), 3.0 * mean.StandardError);
}

TEST(MonteCarloReference, TwoSidedFacesReceiveOnBothSides)
{
  // A small two-sided plate between a lamp above (M = 2) and a lamp below (M = 1).
  TriangleMesh mesh = Disk(1.0, 8, 1.0, true);
  const Index top = mesh.FaceCount();
  Append(mesh, Disk(1.0, 8, -1.0, false), Vector3::Zero());
  const Index bottom = mesh.FaceCount();
  const double formFactor = analytic::PointToCoaxialDisk(std::sqrt(LampArea(mesh, top) / M_PI), 1.0);
  Append(mesh, Grid(4, 0.02), Vector3(-0.01, -0.01, 0.0));
  Scene scene(std::move(mesh));
  for (Index f = 0; f < bottom; ++f)
  {
    scene.Materials.Emission[f] = Vector3::Constant(f < top ? 2.0 : 1.0);
  }
  for (Index f = bottom; f < scene.Mesh.FaceCount(); ++f)
  {
    scene.Materials.Reflectance[f] = Vector3::Constant(0.5);
  }
  ReferenceSettings settings = WithPaths(1024);
  settings.TwoSided = true;
  const auto twoSided = scene.Run(settings);
  ASSERT_EQ(twoSided->IrradianceBack.size(), twoSided->Irradiance.size());
  ASSERT_EQ(twoSided->RadiosityBackStandardError.size(), twoSided->Irradiance.size());
  const ReceiverMean front =
    MeanIrradiance(twoSided->Irradiance, twoSided->RadiosityStandardError, 0.5, bottom, scene.Mesh.FaceCount());
  const ReceiverMean back =
    MeanIrradiance(twoSided->IrradianceBack, twoSided->RadiosityBackStandardError, 0.5, bottom, scene.Mesh.FaceCount());
  EXPECT_NEAR(front.Value / (2.0 * formFactor), 1.0, 0.02);
  EXPECT_LT(std::abs(front.Value - 2.0 * formFactor), 3.0 * front.StandardError);
  EXPECT_NEAR(back.Value / (1.0 * formFactor), 1.0, 0.02);
  EXPECT_LT(std::abs(back.Value - 1.0 * formFactor), 3.0 * back.StandardError);
  for (Index f = bottom; f < scene.Mesh.FaceCount(); ++f)
  {
    EXPECT_NEAR(twoSided->RadiosityBack[f][0], 0.5 * twoSided->IrradianceBack[f][0], 1e-12);
  }
  EXPECT_EQ(twoSided->Statistics().Paths, 2 * 1024 * scene.Mesh.FaceCount());
  // Two-sided lamps shine from their backs too (the upper one up, the lower one down: away).
  for (Index f = 0; f < top; ++f)
  {
    EXPECT_EQ(twoSided->RadiosityBack[f], Vector3::Constant(2.0));
  }
  settings.TwoSided = false;
  const auto oneSided = scene.Run(settings);
  EXPECT_TRUE(oneSided->IrradianceBack.empty());
  const ReceiverMean oneSidedFront =
    MeanIrradiance(oneSided->Irradiance, oneSided->RadiosityStandardError, 0.5, bottom, scene.Mesh.FaceCount());
  EXPECT_NEAR(oneSidedFront.Value / (2.0 * formFactor), 1.0, 0.02);
}

TEST(MonteCarloReference, ResultDoesNotDependOnTheThreadCount)
{
  // A closed room with a lamp, a red wall and a floating box: shadows and colour bleeding.
  TriangleMesh room = Cube(4);
  Flip(room);
  const Index walls = room.FaceCount();
  TriangleMesh box = Cube(1);
  for (Vector3& p : box.Points)
  {
    p = Vector3(0.35, 0.35, 0.3) + 0.3 * p;
  }
  Append(room, box, Vector3::Zero());
  Scene scene(std::move(room), Vector3(0.7, 0.5, 0.3));
  for (Index f = 0; f < walls; ++f)
  {
    const Vector3 c = (scene.Mesh.Points[scene.Mesh.Triangles[f][0]] + scene.Mesh.Points[scene.Mesh.Triangles[f][1]] +
                        scene.Mesh.Points[scene.Mesh.Triangles[f][2]]) / 3.0;
    if (c.z() > 0.999 && std::abs(c.x() - 0.5) < 0.3 && std::abs(c.y() - 0.5) < 0.3)
    {
      scene.Materials.Emission[f] = Vector3(10.0, 9.0, 8.0);
    }
    if (c.x() < 1e-3)
    {
      scene.Materials.Reflectance[f] = Vector3(0.8, 0.1, 0.1);
    }
  }
  ReferenceSettings settings = WithPaths(64);
  settings.ThreadCount = 1;
  const auto one = scene.Run(settings);
  for (const unsigned threads : { 2u, 3u })
  {
    settings.ThreadCount = threads;
    const auto many = scene.Run(settings);
    EXPECT_TRUE(one->Radiosity == many->Radiosity) << threads << " threads";
    EXPECT_TRUE(one->RadiosityStandardError == many->RadiosityStandardError) << threads << " threads";
    EXPECT_EQ(one->Statistics().Rays, many->Statistics().Rays);
  }
  settings.Seed = 7;
  const auto other = scene.Run(settings);
  EXPECT_FALSE(one->Radiosity == other->Radiosity) << "another seed, other samples";
  // Energy in a closed room: absorbed power A (1 - rho) H equals emitted power A e.
  double emitted = 0.0, absorbed = 0.0;
  for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
  {
    emitted += scene.Mesh.Area(f) * scene.Materials.Emission[f].mean();
    absorbed += scene.Mesh.Area(f) * (Vector3::Ones() - scene.Materials.Reflectance[f]).cwiseProduct(one->Irradiance[f]).mean();
  }
  Measured("closed room: absorbed over emitted power", absorbed / emitted);
  EXPECT_NEAR(absorbed / emitted, 1.0, 0.03);
}

TEST(MonteCarloReference, MaximumDepthCutsInterreflection)
{
  // In the furnace, paths of at most d bounces give H = e (1 + rho + ... + rho^d): without
  // roulette before d, exactly that up to the sphere's small deviation from the kernel 1/(4 pi R^2).
  const Scene scene(InwardSphere(2), Vector3::Constant(0.5), Vector3::Constant(1.0));
  ReferenceSettings settings = WithPaths(64);
  settings.MaximumDepth = 1;
  settings.RouletteDepth = 10;
  const auto reference = scene.Run(settings);
  double mean = 0.0;
  for (const Vector3& h : reference->Irradiance)
  {
    mean += h[0] / scene.Mesh.FaceCount();
  }
  Measured("furnace at most 1 bounce: mean irradiance (expected about 1.5)", mean);
  EXPECT_NEAR(mean, 1.5, 0.03);
}

TEST(MonteCarloReference, NoEmitterGivesZero)
{
  const Scene scene(InwardSphere(1), Vector3::Constant(0.5));
  const auto reference = scene.Run(WithPaths(8));
  for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
  {
    EXPECT_EQ(reference->Radiosity[f], Vector3::Zero());
    EXPECT_EQ(reference->RadiosityStandardError[f], Vector3::Zero());
  }
  EXPECT_EQ(reference->Statistics().EmittingFaces, 0);
}

TEST(MonteCarloReference, ProgressRisesToOneAndAbortStops)
{
  const Scene scene(InwardSphere(2), Vector3::Constant(0.5), Vector3::Constant(1.0));
  MonteCarloReference reference(scene.Mesh, scene.Materials, *scene.Rays, WithPaths(4));
  std::vector<double> seen;
  EXPECT_TRUE(reference.Run([&](double p) {
    seen.push_back(p);
    return true;
  }));
  ASSERT_GE(seen.size(), 50u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
  int calls = 0;
  MonteCarloReference aborted(scene.Mesh, scene.Materials, *scene.Rays, WithPaths(4));
  EXPECT_FALSE(aborted.Run([&](double) { return ++calls < 3; }));
  EXPECT_TRUE(aborted.Statistics().Aborted);
  EXPECT_TRUE(aborted.Radiosity.empty());
}
