"""The scenes of the error-against-time benchmark (issue 5's chart 1), made the same way on every
run (same properties, same mesh bit for bit):

- ``cornell_box``: Data/cornell_box.vtp, 9,470 faces.
- ``bunny_box``: a finely tessellated object in a room: the Stanford bunny (Data/bunny.vtp,
  3,674 faces, Loop-subdivided ``subdivisions`` times) standing on the short block of the Cornell
  box, whose every face is split into 4 ``subdivisions - 1`` times (linear subdivision keeps the
  box's planes). At the default 2: 58,784 bunny faces + 37,880 box faces = 96,664 triangles.
- ``museum``: vtkRadiositySceneSource's museum at about ``faces`` triangles.

Each comes with the camera its pictures are taken from. ``own_scene`` reads a scene of the user's
own (the benchmarks' --mesh).
"""
import hashlib
import os
import re
from typing import NamedTuple

from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter, vtkLoopSubdivisionFilter

from fcr import cli, files, materials, rendering, scenes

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


class SceneError(Exception):
    """A scene the benchmark cannot chart (a --mesh it cannot read, or one a filter refused),
    with what to do about it."""


def _named_like(array, name):
    copy = array.NewInstance()
    copy.ShallowCopy(array)
    copy.SetName(name)
    return copy


def add_material_options(parser):
    """The options by which own_scene finds a --mesh's materials, as `python3 -m fcr solve` has them."""
    parser.add_argument("--reflectance", default="Reflectance",
                        help="--mesh: the cell array of per-face reflectance (default Reflectance)")
    parser.add_argument("--emission", default="Emission",
                        help="--mesh: the cell array of per-face emission, W per unit area (default Emission)")
    parser.add_argument("--default-reflectance", type=cli.reflectance_option, metavar="R",
                        help="--mesh: the grey reflectance of faces the file gives none")


def own_scene(args, taken=()):
    """The user's --mesh (``args``: ``mesh``, ``reflectance``, ``emission``,
    ``default_reflectance`` and, for pictures, ``camera`` as `python3 -m fcr solve` takes them) as a Scene, its
    materials under the names every method and the reference read (Reflectance, Emission), and
    its name for the output files: the file's stem, or ``own_STEM`` where that is in ``taken``."""
    try:
        mesh = files.read_mesh(args.mesh)
        notes = materials.add_materials(mesh, args.mesh, args.reflectance, args.emission, args.default_reflectance)
    except (files.MeshFileError, materials.MaterialError) as error:
        raise SceneError(str(error)) from None
    for note in notes:
        print(f"materials: {note}")
    problem = cli.missing_materials(mesh, args)
    if problem:
        raise SceneError(problem.replace("Or try a ready-made scene: python3 -m fcr scene --help",
                                            "Or chart a ready-made scene: --scenes"))
    cells = mesh.GetCellData()
    for name, default in ((args.reflectance, "Reflectance"), (args.emission, "Emission")):
        if name != default:
            cells.RemoveArray(default)
            cells.AddArray(_named_like(cells.GetArray(name), default))
    if mesh.GetNumberOfCells() == 0:
        raise SceneError(f"{args.mesh} holds no faces")
    emission = cells.GetArray("Emission")
    if emission.GetRange(-1)[1] <= 0.0:
        raise SceneError(f"{args.mesh}: no face emits (its '{args.emission}' array is 0 everywhere), so there is "
                            f"no light to compare the methods on; give the lights an emission (W per unit area)")
    stem = re.sub(r"[^A-Za-z0-9_.-]", "_", os.path.splitext(os.path.basename(args.mesh))[0]) or "mesh"
    name = stem if stem not in taken else "own_" + stem
    description = f"{os.path.basename(args.mesh)}, {mesh.GetNumberOfCells():,} faces"
    return name, Scene(mesh, cli.chosen_camera(getattr(args, "camera", "auto"), mesh), description)


def mesh_fingerprint(mesh):
    """A short hash of the mesh's points, faces and materials: the cache key of a --mesh's
    reference (two files of one name and face count must not share a reference)."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy

    digest = hashlib.sha1()
    digest.update(vtk_to_numpy(mesh.GetPoints().GetData()).tobytes())
    polys = mesh.GetPolys()
    for array in (polys.GetOffsetsArray(), polys.GetConnectivityArray()):
        digest.update(vtk_to_numpy(array).astype(numpy.int64).tobytes())
    for name in ("Reflectance", "Emission"):
        digest.update(vtk_to_numpy(mesh.GetCellData().GetArray(name)).astype(numpy.float64).tobytes())
    return digest.hexdigest()[:12]
