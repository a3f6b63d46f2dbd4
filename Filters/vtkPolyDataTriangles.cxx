#include "vtkPolyDataTriangles.h"

#include "ParallelFor.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <thread>
#include <vector>

namespace
{
/// Cells refused, by reason.
struct CellProblems
{
  vtkIdType NonTriangles = 0;
  vtkIdType BadIds = 0;
  CellProblems operator+(const CellProblems& other) const
  {
    return { this->NonTriangles + other.NonTriangles, this->BadIds + other.BadIds };
  }
};

/// count(begin, end) over [0, n) in chunks on all hardware threads; the summed counts (the same
/// for any thread count).
template <typename Count>
auto CountOver(vtkIdType n, const Count& count)
{
  using Counted = decltype(count(vtkIdType(0), vtkIdType(0)));
  const vtkIdType chunks = std::clamp<vtkIdType>(n / 65536, 1, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<Counted> found(chunks, Counted());
  const vtkIdType size = (n + chunks - 1) / chunks;
  fcr::ParallelFor(chunks, [&](std::int64_t first, std::int64_t last) {
    for (std::int64_t c = first; c < last; ++c)
    {
      found[c] = count(std::min(n, c * size), std::min(n, (c + 1) * size));
    }
  }, 0, 1);
  return std::accumulate(found.begin(), found.end(), Counted());
}
}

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
  vtkDataArray* coordinates = pointCount > 0 ? input->GetPoints()->GetData() : nullptr;
  const vtkIdType nonFinite = CountOver(pointCount, [&](vtkIdType begin, vtkIdType end) {
    vtkIdType count = 0;
    auto* floats = vtkFloatArray::SafeDownCast(coordinates);
    for (vtkIdType i = begin; i < end; ++i)
    {
      if (floats)
      {
        mesh.Points[i] = Eigen::Map<const Eigen::Vector3f>(floats->GetPointer(3 * i)).cast<double>();
      }
      else
      {
        coordinates->GetTuple(i, mesh.Points[i].data());
      }
      count += mesh.Points[i].allFinite() ? 0 : 1;
    }
    return count;
  });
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
  // Returns 1 for a non-triangle, 2 for a triangle naming a point that does not exist.
  auto take = [&](vtkIdType face, vtkIdType size, const vtkIdType* ids) {
    if (size != 3)
    {
      return 1;
    }
    if (ids[0] < 0 || ids[1] < 0 || ids[2] < 0 || ids[0] >= pointCount || ids[1] >= pointCount ||
      ids[2] >= pointCount)
    {
      return 2;
    }
    mesh.Triangles[face] = { ids[0], ids[1], ids[2] };
    return 0;
  };
  vtkIdType nonTriangles = 0;
  vtkIdType badIds = 0;
  if (polys->IsStorage64Bit())
  {
    // The cells' own memory (64-bit ids, what this VTK builds and reads), on all threads.
    const vtkIdType* offsets = polys->GetOffsetsArray64()->GetPointer(0);
    const vtkIdType* connectivity = polys->GetConnectivityArray64()->GetPointer(0);
    const CellProblems problems = CountOver(faceCount, [&](vtkIdType begin, vtkIdType end) {
      CellProblems found;
      for (vtkIdType face = begin; face < end; ++face)
      {
        const int problem = take(face, offsets[face + 1] - offsets[face], connectivity + offsets[face]);
        found.NonTriangles += problem == 1 ? 1 : 0;
        found.BadIds += problem == 2 ? 1 : 0;
      }
      return found;
    });
    nonTriangles = problems.NonTriangles;
    badIds = problems.BadIds;
  }
  else
  {
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    vtkIdType face = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++face)
    {
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      const int problem = take(face, size, ids);
      nonTriangles += problem == 1 ? 1 : 0;
      badIds += problem == 2 ? 1 : 0;
    }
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
