#include "vtkPolyDataTriangles.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <cmath>
#include <sstream>

namespace vtkPolyDataTriangles
{
bool ToTriangleMesh(vtkPolyData* input, fcr::TriangleMesh& mesh, std::string& problemText)
{
  std::ostringstream problem;
  mesh = fcr::TriangleMesh();
  const vtkIdType others = input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips();
  if (others > 0)
  {
    problem << "the mesh has " << others << " vertex, line or strip cells; only triangles are accepted";
    problemText = problem.str();
    return false;
  }
  const vtkIdType pointCount = input->GetNumberOfPoints();
  mesh.Points.resize(pointCount);
  vtkIdType nonFinite = 0;
  for (vtkIdType i = 0; i < pointCount; ++i)
  {
    input->GetPoint(i, mesh.Points[i].data());
    nonFinite += mesh.Points[i].allFinite() ? 0 : 1;
  }
  if (nonFinite > 0)
  {
    problem << nonFinite << " of " << pointCount << " points have NaN or infinite coordinates";
    problemText = problem.str();
    return false;
  }
  vtkCellArray* polys = input->GetPolys();
  const vtkIdType faceCount = polys ? polys->GetNumberOfCells() : 0;
  mesh.Triangles.resize(faceCount);
  if (faceCount == 0)
  {
    return true;
  }
  vtkIdType nonTriangles = 0;
  vtkIdType badIds = 0;
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType face = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++face)
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    if (size != 3)
    {
      ++nonTriangles;
      continue;
    }
    if (ids[0] < 0 || ids[1] < 0 || ids[2] < 0 || ids[0] >= pointCount || ids[1] >= pointCount ||
      ids[2] >= pointCount)
    {
      ++badIds;
      continue;
    }
    mesh.Triangles[face] = { ids[0], ids[1], ids[2] };
  }
  if (badIds > 0)
  {
    problem << badIds << " of " << faceCount << " triangles name points that do not exist";
    problemText = problem.str();
    mesh = fcr::TriangleMesh();
    return false;
  }
  if (nonTriangles > 0)
  {
    problem << nonTriangles << " of " << faceCount << " polygons are not triangles";
    problemText = problem.str();
    mesh = fcr::TriangleMesh();
    return false;
  }
  return true;
}

vtkSmartPointer<vtkPolyData> OnlyTriangles(vtkPolyData* input, vtkIdType& dropped)
{
  dropped = input->GetNumberOfVerts() + input->GetNumberOfLines();
  bool triangles = dropped == 0 && input->GetNumberOfStrips() == 0;
  vtkCellArray* polys = input->GetPolys();
  for (vtkIdType c = 0; triangles && polys && c < polys->GetNumberOfCells(); ++c)
  {
    triangles = polys->GetCellSize(c) == 3;
  }
  if (triangles)
  {
    return input;
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(input);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  return triangulate->GetOutput();
}
}
