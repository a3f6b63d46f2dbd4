/**
 * @file vtkPolyDataTriangles.h
 * @brief Between vtkPolyData and the core's plain triangle mesh.
 */
#ifndef vtkPolyDataTriangles_h
#define vtkPolyDataTriangles_h

#include "TriangleMesh.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>

class vtkPolyData;

namespace vtkPolyDataTriangles
{
/// Copies points and triangles. The polydata must hold triangles only, in its Polys (cell i of
/// the polydata becomes triangle i). Returns false and says why otherwise, or when a point has
/// a NaN or infinite coordinate.
bool ToTriangleMesh(vtkPolyData* input, fcr::TriangleMesh& mesh, std::string& problem);

/// `input` itself when it holds triangles only; otherwise its polygons and strips as triangles
/// (vtkTriangleFilter, cell data copied to the triangles) without its vertex and line cells,
/// whose number goes to `dropped`.
vtkSmartPointer<vtkPolyData> OnlyTriangles(vtkPolyData* input, vtkIdType& dropped);
}

#endif
