#include "vtkFaceClusterHierarchy.h"

#include "vtkFaceClusterHierarchyArrays.h"
#include "vtkPolyDataTriangles.h"

#include "FaceClusterBuilder.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <exception>
#include <functional>
#include <future>

vtkStandardNewMacro(vtkFaceClusterHierarchy);

namespace
{
/// Faces with the same three vertices as an earlier face, in any order (sorted, not hashed:
/// a sort of packed triples is several times faster than a hash set at millions of faces).
vtkIdType CountDuplicateFaces(const fcr::TriangleMesh& mesh)
{
  fcr::LargeVector<fcr::Triangle> sorted(mesh.Triangles);
  for (fcr::Triangle& t : sorted)
  {
    std::sort(t.begin(), t.end());
  }
  std::sort(sorted.begin(), sorted.end());
  vtkIdType duplicates = 0;
  for (std::size_t i = 1; i < sorted.size(); ++i)
  {
    duplicates += sorted[i] == sorted[i - 1] ? 1 : 0;
  }
  return duplicates;
}

bool OnlyTriangles(vtkPolyData* input)
{
  if (input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips() > 0)
  {
    return false;
  }
  vtkCellArray* polys = input->GetPolys();
  return !polys || polys->IsHomogeneous() == 3 || polys->GetNumberOfCells() == 0;
}
} // namespace

vtkFaceClusterHierarchy::vtkFaceClusterHierarchy()
{
  const fcr::FaceClusterWeights defaults;
  this->PlanarityWeight = defaults.Planarity;
  this->OrientationWeight = defaults.Orientation;
  this->ShapeWeight = defaults.Shape;
  this->BalanceWeight = defaults.Balance;
  this->SizeWeight = defaults.Size;
  this->CoverageWeight = defaults.Coverage;
}

int vtkFaceClusterHierarchy::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Input or output is not vtkPolyData.");
    return 0;
  }
  if (input->GetNumberOfCells() == 0 || input->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("The input has no cells; there is nothing to cluster.");
    output->ShallowCopy(input);
    return 1;
  }

  // Triangulate polygons and strips; drop vertex and line cells (with a count).
  if (OnlyTriangles(input))
  {
    output->ShallowCopy(input);
  }
  else
  {
    const vtkIdType dropped = input->GetNumberOfVerts() + input->GetNumberOfLines();
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(input);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    output->ShallowCopy(triangulate->GetOutput());
    if (dropped > 0)
    {
      vtkWarningMacro("Dropped " << input->GetNumberOfVerts() << " vertex and " << input->GetNumberOfLines()
                                 << " line cells: only surfaces take part in radiosity.");
    }
  }
  output->GetCellData()->RemoveArray(FaceClusterIdArrayName());
  if (output->GetNumberOfPolys() == 0)
  {
    vtkWarningMacro("The input has no polygons; there is nothing to cluster.");
    vtkFaceClusterHierarchyArrays::Remove(output->GetFieldData());
    return 1;
  }

  fcr::TriangleMesh mesh;
  std::string problem;
  if (!vtkPolyDataTriangles::ToTriangleMesh(output, mesh, problem))
  {
    vtkErrorMacro("Cannot build a face cluster hierarchy: " << problem << ".");
    output->ShallowCopy(input);
    return 0;
  }

  fcr::FaceClusterTree tree;
  if (this->ReuseInputHierarchy && vtkFaceClusterHierarchyArrays::HasHierarchy(output->GetFieldData()))
  {
    if (!vtkFaceClusterHierarchyArrays::DecodeForMesh(output->GetFieldData(), mesh, tree, problem))
    {
      vtkErrorMacro("The input's face cluster hierarchy cannot be reused: " << problem << ".");
      output->ShallowCopy(input);
      return 0;
    }
    this->AddClusterIds(tree, output);
    return 1;
  }
  // Any hierarchy riding on the input belongs to another build.
  vtkFaceClusterHierarchyArrays::Remove(output->GetFieldData());

  // Counting duplicates only reads the mesh: do it on another thread during the build.
  std::future<vtkIdType> duplicates = std::async(std::launch::async, CountDuplicateFaces, std::cref(mesh));
  const fcr::FaceClusterCost cost(
    fcr::FaceClusterWeights{ this->PlanarityWeight, this->OrientationWeight, this->ShapeWeight, this->BalanceWeight,
      this->SizeWeight, this->CoverageWeight });
  fcr::FaceClusterBuilder builder(cost);
  builder.SetProgressObserver([this](double fraction) {
    this->UpdateProgress(fraction);
    return !this->CheckAbort();
  });
  fcr::FaceClusterBuildReport report;
  try
  {
    if (!builder.Build(mesh, tree, report))
    {
      duplicates.wait();
      vtkWarningMacro("Face clustering was aborted; the output has no hierarchy.");
      return 1;
    }
  }
  catch (const std::exception& e)
  {
    duplicates.wait();
    vtkErrorMacro("Cannot build a face cluster hierarchy: " << e.what() << ".");
    output->ShallowCopy(input);
    return 0;
  }

  if (report.ZeroAreaFaces > 0)
  {
    vtkWarningMacro(<< report.ZeroAreaFaces << " of " << mesh.FaceCount()
                    << " faces have zero area; they are kept in the hierarchy with no weight.");
  }
  const vtkIdType duplicateCount = duplicates.get();
  if (duplicateCount > 0)
  {
    vtkWarningMacro(<< duplicateCount << " faces repeat the vertices of another face.");
  }
  const auto& graph = report.Graph;
  if (graph.RefusedFaces > 0 || graph.IgnoredNonManifoldIncidences > 0)
  {
    vtkWarningMacro(<< graph.RefusedFaces << " faces do not fit a consistently oriented manifold (flipped against a "
                    << "neighbour, duplicated, or on a non-manifold edge or vertex); " << graph.ReattachedFaces
                    << " of them were joined to neighbours across free edges, and "
                    << graph.IgnoredNonManifoldIncidences << " non-manifold edge incidences were ignored.");
  }

  vtkFaceClusterHierarchyArrays::Encode(tree, output->GetFieldData());
  this->AddClusterIds(tree, output);
  vtkDebugMacro("Built " << tree.NodeCount() << " nodes in " << tree.Roots.size() << " trees: dual graph "
                         << report.DualGraphSeconds << " s, contraction " << report.ContractionSeconds << " s.");
  return 1;
}

void vtkFaceClusterHierarchy::AddClusterIds(const fcr::FaceClusterTree& tree, vtkPolyData* output)
{
  if (!this->GenerateClusterIds)
  {
    return;
  }
  const std::vector<fcr::Index> ids = tree.ClusterIdsAtCut(this->ClusterCount);
  vtkNew<vtkIdTypeArray> clusterIds;
  clusterIds->SetName(FaceClusterIdArrayName());
  clusterIds->SetNumberOfTuples(static_cast<vtkIdType>(ids.size()));
  std::copy(ids.begin(), ids.end(), clusterIds->GetPointer(0));
  output->GetCellData()->AddArray(clusterIds);
}

void vtkFaceClusterHierarchy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PlanarityWeight: " << this->PlanarityWeight << "\n";
  os << indent << "OrientationWeight: " << this->OrientationWeight << "\n";
  os << indent << "ShapeWeight: " << this->ShapeWeight << "\n";
  os << indent << "BalanceWeight: " << this->BalanceWeight << "\n";
  os << indent << "SizeWeight: " << this->SizeWeight << "\n";
  os << indent << "CoverageWeight: " << this->CoverageWeight << "\n";
  os << indent << "ClusterCount: " << this->ClusterCount << "\n";
  os << indent << "GenerateClusterIds: " << (this->GenerateClusterIds ? "On" : "Off") << "\n";
  os << indent << "ReuseInputHierarchy: " << (this->ReuseInputHierarchy ? "On" : "Off") << "\n";
}
