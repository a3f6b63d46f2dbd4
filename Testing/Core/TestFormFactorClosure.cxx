// Form factor closure (FormFactorClosure.h): the scale rules, the enclosure probe, and what it
// corrects in a closed room, where every face's form factors sum to exactly 1.
#include "FormFactorClosure.h"
#include "MeshFixtures.h"
#include "SolverFixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

TEST(FormFactorClosure, ShareClosesEnclosedLeavesAndCapsTheOthers)
{
  // The share of the links' error bounds (summing to the second argument) that brings the sum to 1.
  EXPECT_DOUBLE_EQ(ClosureShare(0.9, 0.5, true), 0.2);
  EXPECT_NEAR(ClosureShare(1.1, 0.5, true), -0.2, 1e-12);
  EXPECT_NEAR(ClosureShare(1.1, 0.5, false), -0.2, 1e-12); // a sum above 1 is never physical
  EXPECT_EQ(ClosureShare(0.9, 0.5, false), 0.0);         // part of the sky may be open
  EXPECT_DOUBLE_EQ(ClosureShare(0.4, 1.0, true), 0.1);   // raised by at most a quarter of 0.4
  EXPECT_EQ(ClosureShare(1.5, 0.1, true), -1.0);         // no link moves by more than its bound
  EXPECT_EQ(ClosureShare(0.9, 0.0, true), 0.0);          // nothing uncertain: nothing to move
}

TEST(FormFactorClosure, ProbesFindWhetherTheSceneEnclosesAnElement)
{
  // A face inside a closed cube is enclosed; a face of a lone plate sees only the sky.
  SolvedScene room(InsideOfCube(2)), plate(Grid(2));
  for (SolvedScene* scene : { &room, &plate })
  {
    TransportElements elements(scene->Mesh, scene->Tree, scene->Materials, 0.0, false);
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
