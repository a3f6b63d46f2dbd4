"""The scenes of the error-against-time benchmark (issue 5's chart 1), made the same way on every
run (same properties, same mesh bit for bit):

- ``cornell_box``: Data/cornell_box.vtp, 9,470 faces.
- ``bunny_box``: a finely tessellated object in a room: the Stanford bunny (Data/bunny.vtp,
  3,674 faces, Loop-subdivided ``subdivisions`` times) standing on the short block of the Cornell
  box, whose every face is split into 4 ``subdivisions - 1`` times (linear subdivision keeps the
  box's planes). At the default 2: 58,784 bunny faces + 37,880 box faces = 96,664 triangles.
- ``museum``: vtkRadiositySceneSource's museum at about ``faces`` triangles.

Each comes with the camera its pictures are taken from.
"""
import os
from typing import NamedTuple

from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter, vtkLoopSubdivisionFilter

from fcr import files, rendering, scenes

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# The top of the Cornell box's short block (Data/cornell_box.json): centre and height, mm.
SHORT_BLOCK_TOP = (185.5, 165.0, 169.0)
BUNNY_HEIGHT = 110.0  # mm: its footprint (about 113 x 86 mm) stays on the 160 mm block top
BUNNY_REFLECTANCE = (0.75, 0.72, 0.65)  # a light plaster
MUSEUM_CAMERA = rendering.Camera((11.0, 2.3, 0.4), (-4.8, -1.5, 4.2), (0.0, 1.0, 0.0), 65.0)


class Scene(NamedTuple):
    mesh: object  # vtkPolyData with Reflectance and Emission
    camera: object  # rendering.Camera of its pictures
    description: str


def _subdivided(mesh, filter_class, times):
    for _ in range(times):
        subdivide = filter_class()
        subdivide.SetNumberOfSubdivisions(1)
        subdivide.SetInputData(mesh)
        subdivide.Update()
        mesh = subdivide.GetOutput()
    return mesh


def _uniform(name, values, count):
    array = vtkFloatArray()
    array.SetName(name)
    array.SetNumberOfComponents(3)
    array.SetNumberOfTuples(count)
    for c, v in enumerate(values):
        array.FillComponent(c, v)
    return array


def _cornell_box_mesh():
    return files.read_mesh(os.path.join(SOURCE, "Data", "cornell_box.vtp"))


def cornell_box():
    mesh = _cornell_box_mesh()
    return Scene(mesh, rendering.CORNELL_BOX_CAMERA, f"Cornell box, {mesh.GetNumberOfCells():,} faces")


def bunny_box(subdivisions=2):
    """The bunny standing on the short block of a Cornell box tessellated to match it."""
    bunny = _subdivided(files.read_mesh(os.path.join(SOURCE, "Data", "bunny.vtp")), vtkLoopSubdivisionFilter,
                        subdivisions)
    low_x, high_x, low_y, high_y, low_z, high_z = bunny.GetBounds()
    place = vtkTransform()  # applied right to left: centre its foot on the origin, scale, lift onto the block
    place.Translate(*SHORT_BLOCK_TOP)
    place.Scale(*(3 * [BUNNY_HEIGHT / (high_y - low_y)]))
    place.Translate(-0.5 * (low_x + high_x), -low_y, -0.5 * (low_z + high_z))
    moved = vtkTransformPolyDataFilter()
    moved.SetTransform(place)
    moved.SetInputData(bunny)
    moved.Update()
    bunny = moved.GetOutput()
    bunny.GetPointData().Initialize()
    faces = bunny.GetNumberOfCells()
    bunny.GetCellData().AddArray(_uniform("Reflectance", BUNNY_REFLECTANCE, faces))
    bunny.GetCellData().AddArray(_uniform("Emission", (0.0, 0.0, 0.0), faces))

    box = _subdivided(_cornell_box_mesh(), vtkLinearSubdivisionFilter, max(subdivisions - 1, 0))
    box.GetPointData().Initialize()
    box.GetCellData().RemoveArray("QuadId")  # the bunny has no quad; appending keeps common arrays only
    append = vtkAppendPolyData()
    append.AddInputData(box)
    append.AddInputData(bunny)
    append.Update()
    mesh = append.GetOutput()
    return Scene(mesh, rendering.CORNELL_BOX_CAMERA,
                 f"bunny in the Cornell box, {mesh.GetNumberOfCells():,} faces ({faces:,} of the bunny)")


def museum(faces=10000):
    source = scenes.make_scene("museum", faces=faces)
    source.Update()
    mesh = source.GetOutput()
    return Scene(mesh, MUSEUM_CAMERA, f"museum, {mesh.GetNumberOfCells():,} faces")
