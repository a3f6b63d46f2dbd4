#pragma once
/// @file PebblePileScene.h
/// @brief A pile of many separate closed pebbles on a floor under a light: disconnected,
/// space-filling geometry, where face clustering is known to be weakest.

#include "SceneMesh.h"

#include <cstdint>
#include <functional>

namespace fcr
{

struct PebblePileSettings
{
  std::int64_t PebbleCount = 1000;
  double TargetFaces = 100000; ///< all faces; the pebbles share up to nine tenths, the floor the rest
  std::uint64_t Seed = 1;
};

/// A cone-shaped pile of `PebbleCount` pebbles (metres; pebbles about 5 cm across, y up) on a
/// square floor (y = 0, part "floor") under a square light facing down (part "light"). Each
/// pebble (part "pebbles") is a cube sphere of 12 n^2 faces, the largest n (at least 1) whose
/// pebbles fit in nine tenths of TargetFaces (the floor takes the rest, so the total is close to
/// the target unless 12 faces per pebble already exceed it),
/// stretched to a random flat ellipsoid, bumped, turned about the vertical and tilted a little,
/// with its own grey-brown reflectance. Pebbles sit in the slots of a stack of grids shrinking
/// upwards (every other layer shifted by half a slot) and are small enough for their slot, so
/// no two intersect. Every pebble is closed with outward normals. The same settings give the
/// same scene bit for bit. `progress` (if set) is told the fraction done now and then.
SceneMesh MakePebblePile(const PebblePileSettings& settings, const std::function<void(double)>& progress = {});

} // namespace fcr
