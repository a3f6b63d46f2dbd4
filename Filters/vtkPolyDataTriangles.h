/**
 * @file vtkPolyDataTriangles.h
 * @brief Between vtkPolyData and the core's plain triangle mesh.
 */
#ifndef vtkPolyDataTriangles_h
#define vtkPolyDataTriangles_h

#include "TriangleMesh.h"

#include <string>

class vtkPolyData;

namespace vtkPolyDataTriangles
{
/// Copies points and triangles. The polydata must hold triangles only, in its Polys (cell i of
/// the polydata becomes triangle i). Returns false and says why otherwise, or when a point has
/// a NaN or infinite coordinate.
bool ToTriangleMesh(vtkPolyData* input, fcr::TriangleMesh& mesh, std::string& problem);
}

#endif
