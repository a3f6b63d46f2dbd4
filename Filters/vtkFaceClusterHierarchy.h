/**
 * @class   vtkFaceClusterHierarchy
 * @brief   build the face cluster hierarchy of a polygonal mesh (the preprocessing of face
 *          cluster radiosity)
 *
 * vtkFaceClusterHierarchy groups the faces of a mesh into a binary hierarchy of face clusters
 * by greedy bottom-up merging over the dual graph (Garland, Willmott and Heckbert, "Hierarchical
 * Face Clustering on Polygonal Surfaces", I3D 2001). Every pair of faces that share an edge is
 * a candidate merge, kept in a priority queue keyed by its cost; the cheapest merge is made,
 * the neighbours are relinked, and the merged cluster's candidates are priced anew, until each
 * connected piece of the mesh is one cluster. The cost is a weighted sum of
 * - planarity: mean squared distance of the merged faces from their least-squares plane, in a
 *   frame where the model fits a unit box (PlanarityWeight);
 * - orientation: area-weighted mean of (1 - n . n_k)^2 of the face normals n_k against the
 *   plane's normal n (OrientationWeight);
 * - shape: 1 - max(gamma_a, gamma_b) / gamma_merged with the irregularity
 *   gamma = perimeter^2 / (4 pi area), which favours compact clusters, with its bonus for
 *   rounder merges bounded at -1 (ShapeWeight);
 * - balance: 1 - min(area_a, area_b) / max(area_a, area_b), against lopsided merges
 *   (BalanceWeight);
 * - size: log2 of the merged area over the mesh's area, so small clusters join small
 *   neighbours first (SizeWeight);
 * - coverage: the merged area over the mesh's area, which evens out coarse cuts
 *   (CoverageWeight).
 * Balance, size and coverage are ours: without them one cluster on a flat region absorbs its neighbours
 * one by one, the tree becomes a chain and the build grows as k^1.5. The orientation term
 * counts the worse of the two parts, so a small piece folded across a crease is never cheap to
 * absorb. All terms come from moments summed over the faces, so a merge costs O(1) and the
 * whole build O(k log k) for k faces.
 *
 * The output is the input mesh (polygons and strips triangulated, every point and cell array
 * passed through) with the hierarchy in field data arrays whose names start with
 * "FaceClusterHierarchy" (see Documentation/hierarchy-arrays.md): per node its parent, children,
 * face range, area, area-weighted normal sum S, centroid, an oriented box that contains its
 * faces, and the merge cost; and the permutation of the faces that gives every node one
 * contiguous range. The hierarchy survives writing to .vtp and reading back; it carries the
 * face count and a checksum of the mesh so that a mesh it does not belong to is refused.
 *
 * For viewing, the cell array "FaceClusterId" labels each face with the cluster holding it at
 * the cut of the hierarchy with ClusterCount clusters (never fewer than the connected pieces).
 * The labels are shuffled so neighbouring clusters get distant values under any colour map.
 *
 * Faces point (and, for the solver, emit and reflect) to the side of their right-hand normal.
 * Mesh edges shared by more than two faces are non-manifold: the extra faces are attached
 * where a free side remains and otherwise ignored, with a warning. Disconnected pieces each
 * become their own tree (a forest).
 *
 * @warning Vertex and line cells are dropped (with a warning saying how many). Points with
 * NaN or infinite coordinates are refused. The build peaks at about 1.1 KiB of memory per face
 * (3.2 GB for 3M faces) and uses all cores for its per-face work.
 *
 * @sa
 * Andrew J. Willmott, Paul S. Heckbert, Michael Garland, "Face Cluster Radiosity",
 * Eurographics Rendering Workshop 1999. vtkQuadricDecimation, the primal simplification
 * that face clustering is the dual of.
 */

#ifndef vtkFaceClusterHierarchy_h
#define vtkFaceClusterHierarchy_h

#include "FaceClusterRadiosityFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

namespace fcr
{
class FaceClusterTree;
}

class FACECLUSTERRADIOSITYFILTERS_EXPORT vtkFaceClusterHierarchy : public vtkPolyDataAlgorithm
{
public:
  /**
   * Construct with PlanarityWeight 1, OrientationWeight 1, ShapeWeight 0.02, BalanceWeight 0.005,
   * SizeWeight 0.005, CoverageWeight 1, ClusterCount 100, GenerateClusterIds on and ReuseInputHierarchy off.
   */
  static vtkFaceClusterHierarchy* New();
  vtkTypeMacro(vtkFaceClusterHierarchy, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Weight of the planarity term (least-squares plane fit error) in the merge cost.
   * Default 1.
   */
  vtkSetClampMacro(PlanarityWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(PlanarityWeight, double);
  ///@}

  ///@{
  /**
   * Weight of the orientation term (normals against the fitted plane) in the merge cost. It
   * keeps clusters from folding over creases. Default 1.
   */
  vtkSetClampMacro(OrientationWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(OrientationWeight, double);
  ///@}

  ///@{
  /**
   * Weight of the shape term (growth of irregularity perimeter^2 / (4 pi area)) in the merge
   * cost. It makes clusters compact where planarity does not decide. Above about 0.086 x
   * OrientationWeight (less BalanceWeight) it can outbid right-angle creases. Default 0.02.
   */
  vtkSetClampMacro(ShapeWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ShapeWeight, double);
  ///@}

  ///@{
  /**
   * Weight of the balance term 1 - min(area) / max(area) of the two clusters in the merge cost.
   * Keep it at most SizeWeight: above, small leftovers wait until their neighbours are big and
   * the tree turns into chains. Default 0.005.
   */
  vtkSetClampMacro(BalanceWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(BalanceWeight, double);
  ///@}

  ///@{
  /**
   * Weight of the size term log2(merged area / mesh area) in the merge cost: every doubling of
   * a cluster costs the same, so small clusters join small neighbours first at every scale and
   * the tree stays shallow. Default 0.005.
   */
  vtkSetClampMacro(SizeWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SizeWeight, double);
  ///@}

  ///@{
  /**
   * Weight of the coverage term (merged area over the mesh's area) in the merge cost: clusters
   * covering much of the model cost more, which keeps the clusters of coarse cuts of similar
   * size. Default 1.
   */
  vtkSetClampMacro(CoverageWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CoverageWeight, double);
  ///@}

  ///@{
  /**
   * Number of clusters in the cut of the hierarchy labelled by the cell array FaceClusterId.
   * The cut never has fewer clusters than the mesh has connected pieces. Default 100.
   */
  vtkSetClampMacro(ClusterCount, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(ClusterCount, vtkIdType);
  ///@}

  ///@{
  /**
   * When on and the input already carries a face cluster hierarchy (for example a .vtp written
   * from this filter's output), check that it belongs to the input mesh and reuse it instead of
   * building a new one: only FaceClusterId is recomputed. A hierarchy that does not match the
   * mesh (face count or checksum of points and triangles) is refused with an error. When off,
   * any hierarchy on the input is replaced. Default off.
   */
  vtkSetMacro(ReuseInputHierarchy, bool);
  vtkGetMacro(ReuseInputHierarchy, bool);
  vtkBooleanMacro(ReuseInputHierarchy, bool);
  ///@}

  ///@{
  /**
   * Whether to add the cell array FaceClusterId. Default on.
   */
  vtkSetMacro(GenerateClusterIds, bool);
  vtkGetMacro(GenerateClusterIds, bool);
  vtkBooleanMacro(GenerateClusterIds, bool);
  ///@}

  /**
   * Name of the cell array labelling faces by cluster at the chosen cut: "FaceClusterId".
   */
  static const char* FaceClusterIdArrayName() { return "FaceClusterId"; }

protected:
  vtkFaceClusterHierarchy();
  ~vtkFaceClusterHierarchy() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void AddClusterIds(const fcr::FaceClusterTree& tree, vtkPolyData* output);

  // Defaults are fcr::FaceClusterWeights', set in the constructor.
  double PlanarityWeight;
  double OrientationWeight;
  double ShapeWeight;
  double BalanceWeight;
  double SizeWeight;
  double CoverageWeight;
  vtkIdType ClusterCount = 100;
  bool GenerateClusterIds = true;
  bool ReuseInputHierarchy = false;

private:
  vtkFaceClusterHierarchy(const vtkFaceClusterHierarchy&) = delete;
  void operator=(const vtkFaceClusterHierarchy&) = delete;
};

#endif
