/**
 * @file vtkFaceClusterHierarchyArrays.h
 * @brief The face cluster hierarchy as field-data arrays (version 2), and back.
 *
 * The layout is documented in Documentation/hierarchy-arrays.md. Every array name starts with
 * "FaceClusterHierarchy"; decoding checks the version, every size and the tree's structure,
 * and names what is wrong when it refuses.
 */
#ifndef vtkFaceClusterHierarchyArrays_h
#define vtkFaceClusterHierarchyArrays_h

#include "FaceClusterTree.h"
#include "FaceClusterTreeDecoding.h" // for fcr::DecodedGeometry

#include <string>

class vtkFieldData;

namespace vtkFaceClusterHierarchyArrays
{
constexpr const char* VersionName = "FaceClusterHierarchyVersion";
constexpr const char* MeshName = "FaceClusterHierarchyMesh"; // face count, mesh checksum
constexpr const char* TopologyName = "FaceClusterHierarchyTopology";
constexpr const char* FaceOrderName = "FaceClusterHierarchyFaceOrder";
constexpr const char* AreaName = "FaceClusterHierarchyArea";
constexpr const char* NormalSumName = "FaceClusterHierarchyNormalSum";
constexpr const char* CentroidName = "FaceClusterHierarchyCentroid";
constexpr const char* BoxName = "FaceClusterHierarchyBox";
constexpr const char* MergeCostName = "FaceClusterHierarchyMergeCost";
constexpr const char* ChecksumName = "FaceClusterHierarchyChecksum"; // of the arrays above, as written
/// Every array of the hierarchy.
inline constexpr const char* AllNames[] = { VersionName, MeshName, TopologyName, FaceOrderName, AreaName,
  NormalSumName, CentroidName, BoxName, MergeCostName, ChecksumName };

/// Replaces any hierarchy arrays in `fieldData` with those of `tree`.
void Encode(const fcr::FaceClusterTree& tree, vtkFieldData* fieldData);

/// True when `fieldData` holds the version array (a hierarchy, intact or not).
bool HasHierarchy(vtkFieldData* fieldData);

/// Removes every hierarchy array.
void Remove(vtkFieldData* fieldData);

/// Restores the tree. Returns false and says why when an array is missing, of the wrong
/// version or size, or the structure is inconsistent.
/// `keep`: what of the arrays the tree gets (FaceClusterTreeDecoding.h); all are checked, unless
/// FaceClusterHierarchyChecksum shows them as the builder wrote them (then `asWritten`, when
/// given, is set true).
bool Decode(vtkFieldData* fieldData, fcr::FaceClusterTree& tree, std::string& problem,
  fcr::DecodedGeometry keep = fcr::DecodedGeometry::All, bool* asWritten = nullptr);

/// Decode, then check that the hierarchy was built for `mesh` (face count and checksum of
/// points and triangles): a hierarchy that rode along while the mesh was edited is refused.
bool DecodeForMesh(vtkFieldData* fieldData, const fcr::TriangleMesh& mesh, fcr::FaceClusterTree& tree,
  std::string& problem);

/// The second half of DecodeForMesh, for a tree already decoded from `fieldData` (in either
/// way): false (the tree emptied, the reason in `problem`) when it was not built for `mesh` or
/// its leaves were edited.
/// `asWritten`: what Decode said of the arrays (then only the face count and checksum are
/// compared; FaceClusterTreeDecoding.h).
bool CheckForMesh(vtkFieldData* fieldData, const fcr::TriangleMesh& mesh, fcr::FaceClusterTree& tree,
  std::string& problem, bool asWritten = false);
}

#endif
