// The baselines where radiosity methods fail (issue 6), beside the face cluster solver's own
// cases in TestSolverStability.cxx: volume clustering (HRVC) and progressive radiosity on the
// same scenes, light leaks, contact and corners, high reflectance, units and mesh independence.
// Each prints what it measured; Documentation/stability.md tabulates the three methods.
#include "ProgressiveRadiosity.h"
#include "SolverFixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace fcr;
using namespace fcr::fixtures;

namespace
{

ProgressiveRadiosity Shoot(const LitMesh& scene, double tolerance)
{
  ProgressiveSettings settings;
  settings.Tolerance = tolerance;
  ProgressiveRadiosity solver(scene.Mesh, scene.Materials, *scene.Rays, settings);
  solver.Solve();
  return solver;
}

/// Two closed rooms back to back, `gap` apart, a lamp in the first's ceiling; the first room's
/// faces come first (`lit` of them).
SolvedScene TwoRooms(double gap, Index& lit)
{
  TriangleMesh mesh = RoomAt(8, Vector3::Zero());
  lit = mesh.FaceCount();
  Append(mesh, RoomAt(8, Vector3::Zero()), Vector3(1.0 + gap, 0.0, 0.0));
  SolvedScene scene(std::move(mesh), Vector3::Constant(0.7));
  LightTheCeiling(scene, Vector3::Zero(), 0, lit);
  return scene;
}

/// Largest irradiance and largest radiosity of any face (H <= max B: no face receives more than
/// the brightest surface sends).
std::pair<double, double> MostIrradianceAndRadiosity(const LargeVector<Vector3>& h, const LargeVector<Vector3>& b)
{
  double mostH = 0.0, mostB = 0.0;
  for (std::size_t f = 0; f < h.size(); ++f)
  {
    mostH = std::max(mostH, h[f].maxCoeff());
    mostB = std::max(mostB, b[f].maxCoeff());
  }
  return { mostH, mostB };
}

} // namespace

TEST(MethodStability, NoLightLeaksThroughAThinWall)
{
  Index lit = 0;
  SolvedScene scene = TwoRooms(0.01, lit);
  auto darkShare = [&](const LargeVector<Vector3>& b) {
    return MeanRadiosity(scene.Mesh, b, [&](Index f) { return f >= lit; }) /
      MeanRadiosity(scene.Mesh, b, [&](Index f) { return f < lit; });
  };
  const double volume = darkShare(scene.SolveWithVolumeClusters().Radiosity);
  const double progressive = darkShare(Shoot(scene, 1e-2).Radiosity);
  std::printf("[ measured ] wall gap 0.01: dark room's share of the lit room's radiosity, VolumeCluster %.3g, "
              "Progressive %.3g\n",
    volume, progressive);
  EXPECT_LT(volume, 1e-3);
  EXPECT_LT(progressive, 1e-3);
}

TEST(MethodStability, ContactAndCornersStayBounded)
{
  Index walls = 0;
  SolvedScene scene = BoxInARoom(12, walls);
  std::vector<double> residuals;
  for (const double epsilon : { 1e-4, 3e-5 })
  {
    const RadiositySolver& solver = scene.SolveWithVolumeClusters(WithEpsilon(epsilon));
    const auto [mostH, mostB] = MostIrradianceAndRadiosity(solver.Irradiance, solver.Radiosity);
    residuals.push_back(solver.Statistics().EnergyResidual);
    std::printf("[ measured ] VolumeCluster, Epsilon %.0e: most irradiance %.3f, brightest radiosity %.3f, energy "
                "residual %.4f\n",
      epsilon, mostH, mostB, residuals.back());
    EXPECT_LE(mostH, 1.001 * mostB);
    EXPECT_TRUE(solver.Statistics().Converged);
  }
  // With the form factor closure the residual no longer falls in order (measured 0.20% and 0.65%),
  // as for face clusters; it stays small.
  EXPECT_LT(std::max(residuals[0], residuals[1]), 0.02);
  const ProgressiveRadiosity shot = Shoot(scene, 1e-2);
  const auto [mostH, mostB] = MostIrradianceAndRadiosity(shot.Irradiance, shot.Radiosity);
  std::printf("[ measured ] Progressive: most irradiance %.3f, brightest radiosity %.3f, energy residual %.4f\n", mostH,
    mostB, shot.Statistics().EnergyResidual);
  EXPECT_LE(mostH, 1.001 * mostB);
}

TEST(MethodStability, HighReflectanceFurnace)
{
  // rho = 0.95 in a closed room: B = 20 e.
  SolvedScene scene(RoomAt(6, Vector3::Zero()), Vector3::Constant(0.95), Vector3::Constant(1.0));
  auto meanAndWorst = [](const LargeVector<Vector3>& b) {
    double worst = 0.0, mean = 0.0;
    for (const Vector3& value : b)
    {
      worst = std::max(worst, std::abs(value.mean() / 20.0 - 1.0));
      mean += value.mean() / 20.0 / static_cast<double>(b.size());
    }
    return std::make_pair(mean, worst);
  };
  const RadiositySolver& volume = scene.SolveWithVolumeClusters();
  const auto [volumeMean, volumeWorst] = meanAndWorst(volume.Radiosity);
  std::printf("[ measured ] rho 0.95, VolumeCluster: mean %.4f of e/(1 - rho), worst face %.4f off, %d iterations\n",
    volumeMean, volumeWorst, volume.Statistics().Iterations);
  EXPECT_TRUE(volume.Statistics().Converged);
  EXPECT_LT(volume.Statistics().Iterations, 200);
  // Measured 8.5% bright, worst face 13% (face clusters 9.2% and 15%): the 1% is not met, as
  // for face clusters; this guards the size of the error.
  EXPECT_LT(std::abs(volumeMean - 1.0), 0.12);
  EXPECT_LT(volumeWorst, 0.2);
  // Progressive shoots to a small unshot share, so it converges from below to the exact form
  // factors' answer (a smaller room: the answer does not depend on it, the shots do).
  const LitMesh small(RoomAt(4, Vector3::Zero()), Vector3::Constant(0.95), Vector3::Constant(1.0));
  const ProgressiveRadiosity shot = Shoot(small, 3e-3);
  const auto [shotMean, shotWorst] = meanAndWorst(shot.Radiosity);
  std::printf("[ measured ] rho 0.95, Progressive: mean %.4f of e/(1 - rho), worst face %.4f off, %lld shots\n",
    shotMean, shotWorst, (long long)shot.Statistics().Shots);
  EXPECT_TRUE(shot.Statistics().Converged);
  EXPECT_LT(std::abs(shotMean - 1.0), 0.01) << "the furnace answer within 1%";
  EXPECT_LT(shotWorst, 0.02);

}

TEST(MethodStability, UnitsDoNotChangeTheRadiosity)
{
  Index walls = 0;
  SolvedScene metres = BoxInARoom(8, walls, 0.2);
  const std::vector<double> a = Regions(metres, metres.SolveWithVolumeClusters().Radiosity, walls);
  SolvedScene kilometres = BoxInARoom(8, walls, 0.2, 1e-3);
  const std::vector<double> b = Regions(kilometres, kilometres.SolveWithVolumeClusters().Radiosity, walls);
  SolvedScene powerOfTwo = BoxInARoom(8, walls, 0.2, 1024.0);
  const LargeVector<Vector3> c = powerOfTwo.SolveWithVolumeClusters().Radiosity;
  const double worst = WorstRatio(b, a);
  std::printf("[ measured ] VolumeCluster, metres against scale 1e-3: worst wall or box side %.4f\n", worst);
  EXPECT_EQ(c, metres.Solver->Radiosity) << "a power-of-two scale changes no rounding";
  // Measured 1.5% (face clusters 0.13%; why volume clusters move more is not investigated).
  EXPECT_LT(worst, 0.03);

  // Progressive shoots on the faces themselves with ray-cast form factors: units enter only
  // through the rays' relative margins.
  const std::vector<double> shotMetres = Regions(metres, Shoot(metres, 1e-2).Radiosity, walls);
  const std::vector<double> shotKilometres = Regions(kilometres, Shoot(kilometres, 1e-2).Radiosity, walls);
  const double shotWorst = WorstRatio(shotKilometres, shotMetres);
  std::printf("[ measured ] Progressive, metres against scale 1e-3: worst wall or box side %.4f\n", shotWorst);
  EXPECT_LT(shotWorst, 0.005);
}

TEST(MethodStability, MeshIndependence)
{
  // The scene of SolverStability.MeshIndependence at 480 and 1,920 faces (Progressive takes 30 s
  // at its 4,320 and minutes at 38,880).
  std::vector<std::vector<double>> face, volume, shot;
  std::vector<Index> faces;
  for (const int n : { 6, 12 })
  {
    Index walls = 0;
    SolvedScene scene = MeshIndependenceRoom(n, walls);
    face.push_back(Regions(scene, scene.Solve().Radiosity, walls));
    volume.push_back(Regions(scene, scene.SolveWithVolumeClusters().Radiosity, walls));
    shot.push_back(Regions(scene, Shoot(scene, 1e-2).Radiosity, walls));
    faces.push_back(scene.Mesh.FaceCount());
  }
  const double faceWorst = WorstRatio(face[0], face[1]);
  const double volumeWorst = WorstRatio(volume[0], volume[1]);
  const double shotWorst = WorstRatio(shot[0], shot[1]);
  std::printf("[ measured ] %lld against %lld faces: worst wall or box side FaceCluster %.4f, VolumeCluster %.4f, "
              "Progressive %.4f\n",
    (long long)faces[0], (long long)faces[1], faceWorst, volumeWorst, shotWorst);
  EXPECT_LT(faceWorst, 0.02); // measured 0.68% (1.39% before the reflection weights)
  EXPECT_LT(volumeWorst, 0.02);
  EXPECT_LT(shotWorst, 0.02);
}
