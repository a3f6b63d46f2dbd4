"""Small vtkPolyData meshes built in the tests themselves."""
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
import os

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data")


def bunny():
    """The Stanford bunny of Data/bunny.vtp (3,674 triangles)."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(DATA, "bunny.vtp"))
    reader.Update()
    return reader.GetOutput()


def grid(n, quads=False):
    """An n x n grid on [0,1]^2 as 2 n^2 triangles (or n^2 quads), normals +z."""
    points = vtkPoints()
    for j in range(n + 1):
        for i in range(n + 1):
            points.InsertNextPoint(i / n, j / n, 0.0)
    cells = vtkCellArray()
    for j in range(n):
        for i in range(n):
            a, b, c, d = j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i
            if quads:
                cells.InsertNextCell(4, [a, b, c, d])
            else:
                cells.InsertNextCell(3, [a, b, c])
                cells.InsertNextCell(3, [a, c, d])
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    return mesh


def add_cell_array(mesh, name, components=1):
    """Adds a double cell array whose value is a known function of the cell id."""
    array = vtkDoubleArray()
    array.SetName(name)
    array.SetNumberOfComponents(components)
    for cell in range(mesh.GetNumberOfCells()):
        array.InsertNextTuple([cell * 0.5 + c for c in range(components)])
    mesh.GetCellData().AddArray(array)
    return array


class quiet_pipeline:
    """Silences VTK's log on stderr (the executive's "returned failure" report) inside a test
    that expects a filter to refuse its input; the filter's own messages are still observed."""

    def __enter__(self):
        from vtkmodules.vtkCommonCore import vtkLogger
        self.level = vtkLogger.GetCurrentVerbosityCutoff()
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
        return self

    def __exit__(self, *exc):
        from vtkmodules.vtkCommonCore import vtkLogger
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_INFO)
        return False
