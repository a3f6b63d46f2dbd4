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


WRITABLE = (".vtp", ".vtk", ".ply", ".glb")


def write_mesh(mesh, path, colour_name="RadiosityColor"):
    """Writes vtkPolyData as .vtp (XML, binary inline), .vtk (legacy binary), .ply (binary, with
    the uint8 RGB point array ``colour_name`` as vertex colours when present) or .glb (binary
    glTF 2.0 with normals and those colours, see gltf.py)."""
    extension = os.path.splitext(path)[1].lower()
    directory = os.path.dirname(os.path.abspath(path))
    if extension == ".glb":
        from .gltf import write_glb

        os.makedirs(directory, exist_ok=True)
        if write_glb(mesh, path, colour_name) is None:
            raise MeshFileError(f"{path}: writing failed")
        return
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
        writer.SetFileTypeToBinary()
        # Vertex colours: the writer takes a uint8 array of 3 components as it is ("red green blue").
        writer.SetArrayName(colour_name)
        writer.SetColorModeToDefault()
    else:
        raise MeshFileError(f"{path}: cannot write {extension!r}; writable are {', '.join(WRITABLE)}")
    os.makedirs(directory, exist_ok=True)
    writer.SetFileName(path)
    writer.SetInputData(mesh)
    if writer.Write() != 1:
        raise MeshFileError(f"{path}: writing failed")
