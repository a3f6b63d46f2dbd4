#pragma once
/// @file SceneMesh.h
/// @brief A triangle mesh with a material per face, the output of the scene generators.
///
/// Faces emit and reflect on the side their right-hand normal points to (see TriangleMesh.h).
/// Colours are RGB: Reflectance in [0, 1), Emission as radiant exitance in W per unit area of
/// the scene's length unit. Every face also names the part of the scene it belongs to
/// (PartIds index PartNames), so a user can select "the floor" or "the light".

#include "TriangleMesh.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fcr
{

using Colour = std::array<float, 3>;

struct Material
{
  Colour Reflectance{ 0.f, 0.f, 0.f };
  Colour Emission{ 0.f, 0.f, 0.f };
};

struct SceneMesh
{
  TriangleMesh Mesh;
  LargeVector<Colour> Reflectance; ///< one per face
  LargeVector<Colour> Emission;    ///< one per face
  LargeVector<std::int32_t> PartIds;
  std::vector<std::string> PartNames;

  Index FaceCount() const { return this->Mesh.FaceCount(); }

  /// The id of the part called `name`, added when new.
  std::int32_t Part(const std::string& name);

  /// Appends `mesh` (its points and triangles, renumbered) with one material and part for all
  /// its faces.
  void Append(const TriangleMesh& mesh, const Material& material, const std::string& part);

  /// Appends the bilinear patch over the corners c0 c1 c2 c3 (in that order around it) cut into
  /// nu x nv cells of two triangles each; the faces' normal is along (c2 - c0) x (c3 - c1).
  /// Points are laid row by row from c0 (u along c0 -> c1, v along c1 -> c2), triangles (a, b, c)
  /// and (a, c, d) per cell, the order Utilities/convert_cornell_box.py uses.
  void AddQuadGrid(const std::array<Vector3, 4>& corners, int nu, int nv, const Material& material,
    const std::string& part);

  /// AddQuadGrid with the corners turned round, if need be, so the faces point along `towards`.
  void AddQuadGridFacing(std::array<Vector3, 4> corners, int nu, int nv, const Material& material,
    const std::string& part, const Vector3& towards);
};

/// Cells along the two sides of a width x height rectangle that give about `faces` triangles
/// (two per cell) of near-square shape; at least one cell each way.
std::array<int, 2> GridCellsForFaces(double width, double height, double faces);

} // namespace fcr
