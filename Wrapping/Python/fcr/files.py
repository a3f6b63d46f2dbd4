"""Reading and writing meshes with VTK's own readers and writers, chosen by file extension."""
import os

from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOLegacy import vtkDataSetReader, vtkPolyDataReader, vtkPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYReader, vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

from .messages import MessageCollector

READERS = {
    ".vtp": vtkXMLPolyDataReader,
    ".vtk": vtkDataSetReader,
    ".ply": vtkPLYReader,
    ".stl": vtkSTLReader,
    ".obj": vtkOBJReader,
}


class MeshFileError(RuntimeError):
    """A mesh file that cannot be read or written, with the reason."""


def read_mesh(path):
    """Reads a surface mesh as vtkPolyData; other data sets are reduced to their surface."""
    extension = os.path.splitext(path)[1].lower()
    if extension not in READERS:
        raise MeshFileError(
            f"{path}: unknown mesh format {extension!r}; readable are {', '.join(sorted(READERS))}")
    if not os.path.isfile(path):
        raise MeshFileError(f"{path}: no such file")
    reader = READERS[extension]()
    reader.SetFileName(path)
    if extension == ".vtk" and reader.IsFilePolyData():
        # Read polydata with its own reader, whose errors we can observe (vtkDataSetReader's
        # inner reader reports them to the log only).
        reader = vtkPolyDataReader()
        reader.SetFileName(path)
    messages = MessageCollector(reader)
    reader.Update()
    if messages.errors:
        raise MeshFileError(f"{path}: {messages.errors[0]}")
    data = reader.GetOutputDataObject(0)
    if data is None or data.GetNumberOfPoints() == 0:
        raise MeshFileError(f"{path}: the file holds no points (unreadable, or empty)")
    if not data.IsA("vtkPolyData"):
        surface = vtkGeometryFilter()
        surface.SetInputData(data)
        surface.Update()
        data = surface.GetOutput()
    return data


def write_mesh(mesh, path):
    """Writes vtkPolyData as .vtp (XML, binary inline), .vtk (legacy) or .ply."""
    extension = os.path.splitext(path)[1].lower()
    if extension == ".vtp":
        writer = vtkXMLPolyDataWriter()
        # Inline binary, not appended: Debian 12's expat update breaks VTK 9.2's reading of
        # appended data (VTK issue 19258), so appended files would not read back here.
        writer.SetDataModeToBinary()
    elif extension == ".vtk":
        writer = vtkPolyDataWriter()
        writer.SetFileTypeToBinary()
    elif extension == ".ply":
        writer = vtkPLYWriter()
    else:
        raise MeshFileError(f"{path}: cannot write {extension!r}; writable are .vtp, .vtk, .ply")
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    writer.SetFileName(path)
    writer.SetInputData(mesh)
    if writer.Write() != 1:
        raise MeshFileError(f"{path}: writing failed")
