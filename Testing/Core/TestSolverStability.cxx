// The solver where radiosity methods fail (issue 6): light leaking through a thin wall, contact
// and corners, high reflectance, units, and mesh independence. Each prints what it measured.
#include "MeshFixtures.h"
#include "SolverFixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

using namespace fcr;
using namespace fcr::fixtures;

TEST(SolverStability, NoLightLeaksThroughAThinWall)
{
  // Two rooms side by side, their walls back to back 1% of a room apart: volume and face
  // clusters straddle the wall, but the dark room must stay dark.
  for (const double gap : { 0.01, 0.001 })
  {
    const Vector3 dark(1.0 + gap, 0.0, 0.0);
    TriangleMesh mesh = RoomAt(12, Vector3::Zero());
    const Index lit = mesh.FaceCount();
    Append(mesh, RoomAt(12, Vector3::Zero()), dark);
    SolvedScene scene(std::move(mesh), Vector3::Constant(0.7));
    LightTheCeiling(scene, Vector3::Zero(), 0, lit);
    scene.Solve();
    const double litMean = MeanRadiosity(scene, [&](Index f) { return f < lit; });
    const double darkMean = MeanRadiosity(scene, [&](Index f) { return f >= lit; });
    std::printf("[ measured ] wall gap %.3f: dark room mean radiosity %.3g of the lit room's (%lld links)\n", gap,
      darkMean / litMean, (long long)scene.Solver->Statistics().Links);
    EXPECT_LT(darkMean, 1e-3 * litMean) << "gap " << gap;
  }
}

TEST(SolverStability, ContactAndCornersStayBoundedAndConverge)
{
  // A box resting on the floor of a closed room (its bottom face on the floor, its sides
  // meeting the floor at right angles), and the room's own corners.
  Index walls = 0;
  SolvedScene scene = BoxInARoom(16, walls);
  // The floor beside the box, where its sides meet the floor.
  auto nearBox = [&](Index f) {
    const Vector3 c = scene.FaceCentroid(f);
    return f < walls && c.z() < 1e-3 && c.x() > 0.6 && c.x() < 0.7 && c.y() > 0.3 && c.y() < 0.6;
  };
  std::vector<double> levels, residuals;
  for (const double epsilon : { 1e-4, 3e-5, 1e-5 })
  {
    const RadiositySolver& solver = scene.Solve(WithEpsilon(epsilon));
    // No face receives more than the brightest surface sends: H <= max B (H is a cosine-
    // weighted mean of the radiosity it sees).
    double brightest = 0.0, mostIrradiance = 0.0;
    for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
    {
      brightest = std::max(brightest, solver.Radiosity[f].maxCoeff());
      mostIrradiance = std::max(mostIrradiance, solver.Irradiance[f].maxCoeff());
    }
    levels.push_back(MeanRadiosity(scene, nearBox));
    residuals.push_back(solver.Statistics().EnergyResidual);
    std::printf("[ measured ] Epsilon %.0e: most irradiance %.3f, brightest radiosity %.3f, floor beside the box "
                "%.4f, energy residual %.4f\n",
      epsilon, mostIrradiance, brightest, levels.back(), solver.Statistics().EnergyResidual);
    EXPECT_LE(mostIrradiance, 1.001 * brightest);
    EXPECT_TRUE(solver.Statistics().Converged);
  }
  // Converging: the last step of Epsilon changes the floor beside the box by under 3% (0.5% in
  // the runs measured: 0.245, 0.263, 0.265; the Monte Carlo reference at 256 paths per face
  // says 0.259 there), and the energy residual stays small at every step: 0.45%, 0.62%, 0.37%
  // measured with the emission weight and the closure's radiosity floor (1.3%, 1.6%, 0.9%
  // before them, 4.0%, 2.2%, 1.4% before the form factor closure).
  EXPECT_LT(std::abs(levels[2] / levels[1] - 1.0), 0.03);
  for (const double residual : residuals)
  {
    EXPECT_LT(residual, 0.02);
  }
}

TEST(SolverStability, HighReflectanceFurnaceConverges)
{
  // rho = 0.95 in a closed room: B = e / (1 - rho) = 20 e; light bounces ~20 times on average,
  // and any error of the transport is multiplied by as much. Without the form factor closure
  // (FormFactorClosure.h) the room came out 9.2% bright at the default Epsilon (worst face 15%,
  // energy residual 9.7%); with it, 0.02% (worst face 0.02%), in 170 sweeps. The issue asks 1%.
  SolvedScene scene(RoomAt(6, Vector3::Zero()), Vector3::Constant(0.95), Vector3::Constant(1.0));
  const RadiositySolver& solver = scene.Solve(WithEpsilon(1e-4));
  const RadiosityStatistics& s = solver.Statistics();
  double worst = 0.0, mean = 0.0;
  for (const Vector3& b : solver.Radiosity)
  {
    worst = std::max(worst, std::abs(b.mean() / 20.0 - 1.0));
    mean += b.mean() / 20.0 / static_cast<double>(solver.Radiosity.size());
  }
  std::printf("[ measured ] rho 0.95 closed room: mean %.4f of e/(1 - rho), worst face %.4f off, energy residual "
              "%.4f, %d iterations, converged %d\n",
    mean, worst, s.EnergyResidual, s.Iterations, s.Converged ? 1 : 0);
  EXPECT_TRUE(s.Converged);
  EXPECT_LT(s.Iterations, 200);
  EXPECT_LT(std::abs(mean - 1.0), 0.01);
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(s.EnergyResidual, 0.01);
}

TEST(SolverStability, UnitsDoNotChangeTheRadiosity)
{
  // The same room and box in metres, millimetres and kilometres (emission per unit area kept).
  // Scales that are powers of two change no rounding: the result is the same bit for bit. Other
  // scales round the moments differently; the clustering keeps its costs to 30 bits so that the
  // regular grid's equal merges still tie, and the result stays the same to a fraction of a
  // percent. (Before that, and before shared edge lengths were taken in the unit box, the walls'
  // means moved by up to 5.6% with the unit.)
  struct Solved
  {
    LargeVector<Vector3> Radiosity;
    std::vector<double> Regions; // per wall of the room and side of the box, the mean radiosity
  };
  auto solveAt = [](double scale) {
    Index walls = 0;
    SolvedScene scene = BoxInARoom(8, walls, 0.2, scale, 0.35);
    Solved solved{ scene.Solve().Radiosity, {} };
    solved.Regions = Regions(scene, solved.Radiosity, walls);
    return solved;
  };
  const Solved metres = solveAt(1.0);
  for (const double scale : { 1024.0, 1.0 / 1024.0 })
  {
    EXPECT_EQ(solveAt(scale).Radiosity, metres.Radiosity) << "scale " << scale;
  }
  for (const double scale : { 1e3, 1e-3 })
  {
    const Solved other = solveAt(scale);
    double worstFace = 0.0;
    for (std::size_t f = 0; f < metres.Radiosity.size(); ++f)
    {
      const double reference = std::max(metres.Radiosity[f].mean(), 1e-12);
      worstFace = std::max(worstFace, std::abs(other.Radiosity[f].mean() - metres.Radiosity[f].mean()) / reference);
    }
    const double worstRegion = WorstRatio(other.Regions, metres.Regions);
    std::printf("[ measured ] metres against scale %.0e: worst face differs by %.3f, worst wall or box side by %.4f\n",
      scale, worstFace, worstRegion);
    EXPECT_LT(worstRegion, 0.005) << "scale " << scale;
    EXPECT_LT(worstFace, 0.05) << "scale " << scale;
  }
}

TEST(SolverStability, MeshIndependence)
{
  // The same room and box tessellated at three resolutions (81x apart). The issue asks that the
  // mean radiosity of every wall and box side agree within 2%. At the default settings the worst
  // wall or box side differs from the finest by 1.01% (480 faces) and 0.56% (4,320 faces) since
  // folded clusters' self links are refined by their bound and grazing links carry their
  // source's mean radiosity; 1.77% and 1.87% with the reflection weights and the closure's
  // squared share before that (3.3% and 3.5% before them, 3.1% and 2.9% before the emission
  // weight; 9.2% before the form factor closure, Documentation/stability.md). At Epsilon 1e-5 and
  // 32 samples per link, 0.64% and 0.21% (1.11% and 1.08%, and 1.15% and 1.51%, before). The four
  // box sides are equally lit in the exact answer; their spread within one solve is of the same
  // size, so the differences are the solver's per-region error, not a trend with the mesh.
  std::vector<std::unique_ptr<SolvedScene>> scenes;
  std::vector<Index> walls;
  for (const int n : { 6, 18, 54 })
  {
    walls.push_back(0);
    scenes.push_back(std::make_unique<SolvedScene>(MeshIndependenceRoom(n, walls.back())));
  }
  // Per resolution coarser than the finest, the worst wall or box side against the finest.
  auto worstAgainstFinest = [&](const RadiositySettings& settings) {
    std::vector<std::vector<double>> regions;
    for (std::size_t k = 0; k < scenes.size(); ++k)
    {
      regions.push_back(Regions(*scenes[k], scenes[k]->Solve(settings).Radiosity, walls[k]));
    }
    std::vector<double> worst;
    for (std::size_t k = 0; k + 1 < regions.size(); ++k)
    {
      worst.push_back(WorstRatio(regions[k], regions.back()));
      std::printf("[ measured ] Epsilon %.0e, %d samples: %lld faces against %lld: worst wall or box side differs by "
                  "%.4f\n",
        settings.Epsilon, settings.SamplesPerLink, (long long)scenes[k]->Mesh.FaceCount(),
        (long long)scenes.back()->Mesh.FaceCount(), worst.back());
    }
    return worst;
  };
  // Guarded at 1.5% and 1%, inside the 2%: the state before would fail both.
  for (const double worst : worstAgainstFinest(RadiositySettings()))
  {
    EXPECT_LT(worst, 0.015) << "the issue asks 2%";
  }
  RadiositySettings fine = WithEpsilon(1e-5);
  fine.SamplesPerLink = 32;
  for (const double worst : worstAgainstFinest(fine))
  {
    EXPECT_LT(worst, 0.01) << "the issue asks 2%";
  }
}
