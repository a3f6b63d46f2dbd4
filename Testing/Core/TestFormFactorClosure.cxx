// Form factor closure (FormFactorClosure.h): the scale rules, the enclosure probe, and what it
// corrects in a closed room, where every face's form factors sum to exactly 1.
#include "FormFactorClosure.h"
#include "MeshFixtures.h"
#include "SolverFixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

using namespace fcr;
using namespace fcr::fixtures;

namespace
{

TriangleMesh InsideOfCube(int n)
{
  TriangleMesh room = Cube(n);
  Flip(room);
  return room;
}

/// Per face of a closed room of radiosity 1 that reflects nothing: H is the face's form
/// factor sum as the solver estimates it (exactly 1). Returns {area-weighted mean, worst |H - 1|}.
std::array<double, 2> RoomFormFactorSums(bool closure)
{
  SolvedScene scene(InsideOfCube(6), Vector3::Zero(), Vector3::Ones());
  RadiositySettings settings;
  settings.FormFactorClosure = closure;
  const RadiositySolver& solver = scene.Solve(settings);
  double mean = 0.0, area = 0.0, worst = 0.0;
  for (Index f = 0; f < scene.Mesh.FaceCount(); ++f)
  {
    const double h = solver.Irradiance[f].mean();
    mean += scene.Mesh.Area(f) * h;
    area += scene.Mesh.Area(f);
    worst = std::max(worst, std::abs(h - 1.0));
  }
  std::printf("[ measured ] closed room, closure %s: form factor sums mean %.4f, worst face %.4f off (%lld leaves "
              "corrected, their sums before %.3f to %.3f)\n",
    closure ? "on" : "off", mean / area, worst, (long long)solver.Statistics().ClosedLeaves,
    solver.Statistics().SmallestFormFactorSum, solver.Statistics().LargestFormFactorSum);
  return { mean / area, worst };
}

} // namespace

TEST(FormFactorClosure, LeastSquaresMoveClosesEnclosedLeavesWithinEachBound)
{
  // The factor s for which moving each link of bound b by min(s b^2, b) brings the sum to 1.
  auto factor = [](double sum, std::vector<double> bounds, bool enclosed) {
    const double s = ClosureFactor(sum, bounds, enclosed);
    double moved = 0.0;
    for (double b : bounds)
    {
      moved += ClosureMove(s, b);
    }
    return std::make_pair(s, moved);
  };
  EXPECT_NEAR(factor(0.9, { 0.5, 0.5 }, true).first, 0.2, 1e-12); // each moves 0.2 x 0.25 = 0.05
  EXPECT_NEAR(factor(0.9, { 0.5, 0.5 }, true).second, 0.1, 1e-12);
  EXPECT_NEAR(factor(1.1, { 0.5, 0.5 }, true).second, -0.1, 1e-12);
  EXPECT_NEAR(factor(1.1, { 0.5, 0.5 }, false).second, -0.1, 1e-12); // a sum above 1 is never physical
  EXPECT_EQ(factor(0.9, { 0.5, 0.5 }, false).first, 0.0);           // part of the sky may be open
  EXPECT_NEAR(factor(0.4, { 0.5, 0.5 }, true).second, 0.1, 1e-12);  // raised by at most a quarter of 0.4
  // Least squares: the larger bound takes 100 times the smaller one's move ...
  EXPECT_NEAR(factor(0.95, { 0.01, 0.1 }, true).first, 0.05 / 0.0101, 1e-9);
  // ... until it reaches its bound; then the smaller one takes the rest (water filling).
  EXPECT_NEAR(factor(0.895, { 0.01, 0.1 }, true).first, 50.0, 1e-9);
  EXPECT_NEAR(factor(0.895, { 0.01, 0.1 }, true).second, 0.105, 1e-12);
  // No link moves by more than its bound: 0.11 of the 0.2 asked for.
  EXPECT_EQ(factor(0.8, { 0.01, 0.1 }, true).first, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(factor(0.8, { 0.01, 0.1 }, true).second, 0.11, 1e-12);
  EXPECT_EQ(factor(0.9, {}, true).first, 0.0); // nothing uncertain: nothing to move
  EXPECT_EQ(factor(0.9, { 0.0 }, true).first, 0.0);
}

TEST(FormFactorClosure, ProbesFindWhetherTheSceneEnclosesAnElement)
{
  // A face inside a closed cube is enclosed; a face of a lone plate sees only the sky.
  SolvedScene room(InsideOfCube(2)), plate(Grid(2));
  for (SolvedScene* scene : { &room, &plate })
  {
    TransportElements elements(scene->Mesh, scene->Tree, scene->Materials, FaceAreas(scene->Mesh), 0.0, false);
    Index e = TransportElements::Root;
    while (elements[e].IsCluster())
    {
      elements.Open(e);
      e = elements[e].FirstChild;
    }
    std::int64_t rays = 0;
    EXPECT_EQ(IsEnclosed(elements, e, *scene->Rays, 1, rays), scene == &room);
    EXPECT_GE(rays, 1);
    EXPECT_LE(rays, ClosureProbeRays);
  }
}

TEST(FormFactorClosure, ClosedRoomFormFactorsSumToOne)
{
  // Without the closure the faces' sums spread several percent either way at the default
  // Epsilon (measured 0.86 to 1.14 on this room); with it every leaf's sum is 1 (measured:
  // every face within 0.01%).
  const std::array<double, 2> off = RoomFormFactorSums(false), on = RoomFormFactorSums(true);
  EXPECT_GT(off[1], 0.05);
  EXPECT_NEAR(on[0], 1.0, 0.005);
  EXPECT_LT(on[1], 0.01);
}
