"""Binary glTF 2.0 (.glb) of a lit mesh for viewers outside VTK: positions, normals and the
vertex colours of vtkRadiosityToPoints, drawn unlit (the lighting is in the colours).

VTK 9.2's vtkGLTFWriter writes the file. What it needs and what it lacks:
- its input is a multiblock of multiblocks of polydata (one level only crashes it);
- a 3-component uint8 colour makes it write an invalid file (3-byte vertex elements, accessors
  off the 4-byte alignment, not marked normalized) that its own vtkGLTFReader reads back empty, so
  colours go in as floats, which glTF wants linear: RadiosityColor is sRGB encoded and is decoded;
- it gives every mesh a lit PBR material, so viewers would shade the baked light a second time:
  the material is marked KHR_materials_unlit (the glTF extension for baked lighting) afterwards.
"""
import json
import struct

GLB_MAGIC, JSON_CHUNK, BIN_CHUNK = 0x46546C67, 0x4E4F534A, 0x004E4942


def write_glb(mesh, path, colour_name="RadiosityColor"):
    """Writes ``mesh`` (vtkPolyData) to the .glb file ``path``; the uint8 RGB point array
    ``colour_name`` becomes COLOR_0 when present. Returns whether the colours were written."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet, vtkPolyData
    from vtkmodules.vtkFiltersCore import vtkPolyDataNormals, vtkTriangleFilter
    from vtkmodules.vtkIOGeometry import vtkGLTFWriter

    from .materials import srgb_to_linear

    triangles = vtkTriangleFilter()
    triangles.SetInputData(mesh)
    triangles.PassVertsOff()
    triangles.PassLinesOff()
    # Point normals averaged over the faces around each vertex, never splitting a vertex, so the
    # file has the mesh's own vertices (vtkRadiosityToPoints has already split them at creases).
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(triangles.GetOutputPort())
    normals.SplittingOff()
    normals.ConsistencyOff()
    normals.AutoOrientNormalsOff()
    normals.ComputeCellNormalsOff()
    normals.Update()
    surface = vtkPolyData()
    surface.SetPoints(normals.GetOutput().GetPoints())
    surface.SetPolys(normals.GetOutput().GetPolys())
    surface.GetPointData().SetNormals(normals.GetOutput().GetPointData().GetNormals())
    colours = mesh.GetPointData().GetArray(colour_name)
    with_colours = colours is not None and colours.GetNumberOfComponents() >= 3
    if with_colours:
        linear = srgb_to_linear(vtk_to_numpy(colours)[:, :3] / 255.0).astype("float32")
        array = numpy_to_vtk(linear, deep=1)
        array.SetName("COLOR_0")
        surface.GetPointData().SetScalars(array)
    building = vtkMultiBlockDataSet()
    building.SetBlock(0, surface)
    scene = vtkMultiBlockDataSet()
    scene.SetBlock(0, building)
    writer = vtkGLTFWriter()
    writer.SetFileName(path)  # the .glb extension selects binary glTF
    writer.SetInputData(scene)
    writer.SaveNormalOn()
    writer.SaveActivePointColorOn()
    writer.SaveTexturesOff()
    if writer.Write() != 1:
        return None
    mark_unlit(path)
    return with_colours


def read_chunks(path):
    """The JSON document and the binary chunk of a .glb file."""
    with open(path, "rb") as stream:
        data = stream.read()
    magic, version, length = struct.unpack_from("<III", data, 0)
    if magic != GLB_MAGIC or version != 2 or length != len(data):
        raise ValueError(f"{path} is not a binary glTF 2.0 file")
    json_length, json_type = struct.unpack_from("<II", data, 12)
    if json_type != JSON_CHUNK:
        raise ValueError(f"{path}: the first chunk is not JSON")
    document = json.loads(data[20:20 + json_length])
    rest = 20 + json_length
    binary = b""
    if rest < len(data):
        bin_length, bin_type = struct.unpack_from("<II", data, rest)
        if bin_type == BIN_CHUNK:
            binary = data[rest + 8:rest + 8 + bin_length]
    return document, binary


def write_chunks(path, document, binary):
    """Writes a .glb file from a JSON document and a binary chunk (both padded to 4 bytes)."""
    text = json.dumps(document, separators=(",", ":")).encode("utf-8")
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    length = 12 + 8 + len(text) + (8 + len(binary) if binary else 0)
    with open(path, "wb") as stream:
        stream.write(struct.pack("<III", GLB_MAGIC, 2, length))
        stream.write(struct.pack("<II", len(text), JSON_CHUNK) + text)
        if binary:
            stream.write(struct.pack("<II", len(binary), BIN_CHUNK) + binary)


def mark_unlit(path):
    """Marks every material of the .glb file ``path`` KHR_materials_unlit."""
    document, binary = read_chunks(path)
    for material in document.get("materials", []):
        material.setdefault("extensions", {})["KHR_materials_unlit"] = {}
    used = document.setdefault("extensionsUsed", [])
    if "KHR_materials_unlit" not in used:
        used.append("KHR_materials_unlit")
    write_chunks(path, document, binary)
