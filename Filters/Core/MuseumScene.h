#pragma once
/// @file MuseumScene.h
/// @brief The plain-geometry parts of the museum scene: the room, its lights and the stone floor,
/// and where the sculptures stand (the VTK layer, vtkMuseumScene, adds the podium and bunnies).
///
/// A gallery in metres, y up: 12 m along x, 8 m along z, 4.5 m high; a skylight in the ceiling
/// and two hanging area lights; coloured walls; a flagstone floor; a two-tier podium in the
/// middle with a bunny on it and a second bunny on the floor. One layout at every face count:
/// only the tessellation follows the target.

#include "SceneMesh.h"

#include <cstdint>

namespace fcr
{
namespace MuseumLayout
{
constexpr double Length = 12.0; ///< x
constexpr double Depth = 8.0;   ///< z
constexpr double Height = 4.5;  ///< y

/// Shares of the target face count. The floor takes what the others leave.
constexpr double ShellShare = 0.12;   ///< walls and ceiling
constexpr double LightShare = 0.01;   ///< skylight and the two hanging lights
constexpr double PodiumShare = 0.17;  ///< the polygonised implicit podium
constexpr double BunnyShare = 0.25;   ///< both bunnies together

/// A rounded box of the podium: centre, half sizes (x, y, z).
struct Block
{
  double Centre[3];
  double Half[3];
};
/// The two tiers of the podium, standing on the floor (their bottoms reach below it).
constexpr Block PodiumTiers[2] = { { { 6.0, 0.25, 4.6 }, { 1.1, 0.30, 0.8 } },
  { { 6.0, 0.70, 4.6 }, { 0.7, 0.25, 0.5 } } };
/// The podium's top, where the first bunny stands.
constexpr double PodiumTop = 0.95;

/// A bunny: where its lowest point sits, its height, its turn about y (degrees), its material.
struct Statue
{
  double Base[3];
  double Height;
  double YawDegrees;
  float Reflectance[3];
  const char* Part;
};
constexpr Statue Bunnies[2] = { { { 6.0, PodiumTop, 4.6 }, 0.8, -30.0, { 0.80f, 0.78f, 0.74f }, "marble bunny" },
  { { 2.6, 0.0, 2.4 }, 0.55, 40.0, { 0.55f, 0.36f, 0.20f }, "bronze bunny" } };

/// Material of the podium.
constexpr float PodiumReflectance[3] = { 0.62f, 0.60f, 0.57f };
}

/// The walls, ceiling (each inward-facing, about `shellFaces` together) and lights (about
/// `lightFaces`): a skylight in the middle of the ceiling (a sky-blue emitter 1 cm below it,
/// facing down, part "skylight") and two warm panels hanging at 3.6 m facing down (part "lamps").
SceneMesh MakeMuseumRoom(double shellFaces, double lightFaces);

/// Height of the flagstone floor above y = 0 at (x, z): 0.8 m stones in staggered courses with
/// 3 cm joints 1 cm deep, each stone a little raised or tilted, and a fine bumpy grain; between
/// -14 and +4 mm.
double StoneFloorHeight(double x, double z);

/// Appends the floor (part "floor", facing up) as a grid of about `faces` triangles displaced by
/// StoneFloorHeight, each stone a shade of grey-beige of its own.
void AddStoneFloor(SceneMesh& scene, double faces);

} // namespace fcr
