"""Offscreen pictures of meshes (needs an X server: run under ``xvfb-run -a`` without a display):
the face clusters of a hierarchy, the radiosity of a solved mesh, and the solver's transport
elements."""
import math
import random
from typing import NamedTuple

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL render window)


# Twenty well separated colours (after the "tab20" categorical palette).
PALETTE = [
    (0.12, 0.47, 0.71), (0.68, 0.78, 0.91), (1.00, 0.50, 0.05), (1.00, 0.73, 0.47),
    (0.17, 0.63, 0.17), (0.60, 0.87, 0.54), (0.84, 0.15, 0.16), (1.00, 0.60, 0.59),
    (0.58, 0.40, 0.74), (0.77, 0.69, 0.84), (0.55, 0.34, 0.29), (0.77, 0.61, 0.58),
    (0.89, 0.47, 0.76), (0.97, 0.71, 0.82), (0.50, 0.50, 0.50), (0.78, 0.78, 0.78),
    (0.74, 0.74, 0.13), (0.86, 0.86, 0.55), (0.09, 0.75, 0.81), (0.62, 0.85, 0.90),
]


def random_colours(count, seed=7):
    """A lookup table giving each integer 0..count-1 a colour of PALETTE, in a seeded random
    order per block of 20 so that consecutive ids differ too."""
    order = []
    generator = random.Random(seed)
    while len(order) < max(count, 1):
        block = list(range(len(PALETTE)))
        generator.shuffle(block)
        order.extend(block)
    return _table([PALETTE[order[i]] for i in range(max(count, 1))])


def cluster_colours(mesh, array_name="FaceClusterId"):
    """A lookup table for the cell array ``array_name`` in which clusters that share an edge of
    the mesh never share a colour of PALETTE (greedy colouring of the cluster adjacency, most
    connected clusters first; falls back to random colours past 20 neighbours)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy

    ids = vtk_to_numpy(mesh.GetCellData().GetArray(array_name)).astype(numpy.int64)
    count = int(ids.max()) + 1 if len(ids) else 1
    polys = mesh.GetPolys()
    if polys.GetNumberOfCells() != mesh.GetNumberOfCells() or polys.IsHomogeneous() != 3:
        return random_colours(count)
    triangles = vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 3).astype(numpy.int64)
    # Every triangle edge as a sorted vertex pair, with its face's cluster.
    edges = numpy.sort(numpy.concatenate(
        [triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    owners = numpy.concatenate([ids, ids, ids])
    order = numpy.lexsort((edges[:, 1], edges[:, 0]))
    edges, owners = edges[order], owners[order]
    same = numpy.all(edges[1:] == edges[:-1], axis=1)
    pairs = numpy.stack([owners[1:][same], owners[:-1][same]], axis=1)
    pairs = pairs[pairs[:, 0] != pairs[:, 1]]
    return _table([PALETTE[c] for c in greedy_colouring(count, pairs.tolist())])


def greedy_colouring(count, pairs, seed=7):
    """An index into PALETTE for each of ``count`` regions such that the regions of each pair
    (a, b) in ``pairs`` differ: greedy, most connected regions first, each taking a random free
    colour (a random one past 20 neighbours)."""
    neighbours = [set() for _ in range(count)]
    for a, b in pairs:
        neighbours[a].add(b)
        neighbours[b].add(a)
    colour = [-1] * count
    generator = random.Random(seed)
    for region in sorted(range(count), key=lambda c: (-len(neighbours[c]), c)):
        taken = {colour[n] for n in neighbours[region]}
        free = [c for c in range(len(PALETTE)) if c not in taken]
        colour[region] = generator.choice(free) if free else generator.randrange(len(PALETTE))
    return colour


def _table(colours):
    table = vtkLookupTable()
    table.SetNumberOfTableValues(len(colours))
    table.SetTableRange(0, max(len(colours) - 1, 1))
    for i, rgb in enumerate(colours):
        table.SetTableValue(i, *rgb, 1.0)
    return table


def cluster_scene(mesh, array_name="FaceClusterId", size=(800, 800)):
    """A render window showing ``mesh`` with every cluster of ``array_name`` in a colour of its
    own among its neighbours, flat shaded, seen from the front and a little above."""
    ids = mesh.GetCellData().GetArray(array_name)
    if ids is None:
        raise ValueError(f"the mesh has no cell array {array_name!r}")
    count = int(ids.GetRange()[1]) + 1
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray(array_name)
    mapper.SetLookupTable(cluster_colours(mesh, array_name))
    mapper.SetScalarRange(0, max(count - 1, 1))
    mapper.ScalarVisibilityOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetInterpolationToFlat()
    actor.GetProperty().SetAmbient(0.25)
    actor.GetProperty().SetDiffuse(0.8)
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0.12, 0.12, 0.14)
    _fit_camera(renderer)
    return _window(renderer, size)


def _fit_camera(renderer):
    """The whole scene, seen from the front (+z), a little above and to the right."""
    renderer.ResetCamera()
    camera = renderer.GetActiveCamera()
    camera.Elevation(15)
    camera.Azimuth(20)
    camera.Zoom(1.3)
    renderer.ResetCameraClippingRange()


def _window(renderer, size):
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*size)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    return window


def window_image(window):
    """Renders the window and returns its picture as vtkImageData (RGB)."""
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    return grab.GetOutput()


def save_png(window, path):
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(window_image(window))
    writer.Write()


# --- cameras ---------------------------------------------------------------------------------

class Camera(NamedTuple):
    """A pinhole camera: eye position, viewing direction, up vector and vertical view angle in
    degrees."""
    position: tuple
    direction: tuple
    up: tuple
    view_angle: float

    @classmethod
    def parse(cls, text):
        """``x,y,z,dx,dy,dz,upx,upy,upz,angle`` (ten numbers, the angle vertical in degrees)."""
        try:
            values = [float(v) for v in text.split(",")]
        except ValueError:
            values = []
        if len(values) != 10 or not all(math.isfinite(v) for v in values):
            raise ValueError(f"a camera is ten numbers x,y,z,dx,dy,dz,upx,upy,upz,angle, not {text!r}")
        camera = cls(tuple(values[0:3]), tuple(values[3:6]), tuple(values[6:9]), values[9])
        (dx, dy, dz), (ux, uy, uz) = camera.direction, camera.up
        across = (dy * uz - dz * uy, dz * ux - dx * uz, dx * uy - dy * ux)
        if not any(across) or not 0.0 < camera.view_angle < 180.0:
            raise ValueError(f"a camera needs a direction and an up vector that are not zero or parallel, and an "
                             f"angle in (0, 180): {text!r}")
        return camera


# The published Cornell box camera (../shared/data/cornell_box.json, from the 'Cornell Box Data' page):
# eye at (278, 273, -800) mm looking along +z, a 35 mm lens on 25 mm film.
CORNELL_BOX_CAMERA = Camera((278.0, 273.0, -800.0), (0.0, 0.0, 1.0), (0.0, 1.0, 0.0),
                            math.degrees(2.0 * math.atan(0.0125 / 0.035)))
# The quads of the Cornell box, listed by Data/cornell_box.vtp in its field array QuadNames
# (written by Utilities/convert_cornell_box.py and passed through the hierarchy and the solver).
CORNELL_BOX_QUADS = frozenset(
    ["light", "floor", "ceiling", "back_wall", "right_wall", "left_wall"]
    + [f"{block}_block_{side}" for block in ("short", "tall") for side in ("top", "1", "2", "3", "4")])


def is_cornell_box(mesh):
    """Whether ``mesh`` is (made from) Data/cornell_box.vtp: its field array QuadNames names
    exactly the published quads."""
    names = mesh.GetFieldData().GetAbstractArray("QuadNames")
    if names is None or not hasattr(names, "GetValue"):
        return False
    return {str(names.GetValue(i)) for i in range(names.GetNumberOfValues())} == CORNELL_BOX_QUADS


def default_camera(mesh):
    """The published camera for the Cornell box, None (fit the bounds) for other meshes."""
    return CORNELL_BOX_CAMERA if is_cornell_box(mesh) else None


def _apply_camera(renderer, camera):
    """Sets the renderer's camera to ``camera``, or fits the scene when it is None."""
    if camera is None:
        _fit_camera(renderer)
        return
    length = math.sqrt(sum(d * d for d in camera.direction))
    view = renderer.GetActiveCamera()
    view.SetPosition(*camera.position)
    view.SetFocalPoint(*(p + d / length for p, d in zip(camera.position, camera.direction)))
    view.SetViewUp(*camera.up)
    view.OrthogonalizeViewUp()
    view.SetViewAngle(camera.view_angle)
    renderer.ResetCameraClippingRange()


# --- radiosity -------------------------------------------------------------------------------

LUMINANCE = (0.2126, 0.7152, 0.0722)  # Rec. 709 / sRGB primaries, of linear values


def _cell_areas(mesh):
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter

    sizes = vtkCellSizeFilter()
    sizes.SetInputData(mesh)
    for setting in ("ComputeVertexCount", "ComputeLength", "ComputeVolume", "ComputeSum"):
        getattr(sizes, setting + "Off")()
    sizes.ComputeAreaOn()
    sizes.Update()
    return numpy.abs(vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Area")).astype(numpy.float64))


def _cell_rgb(mesh, name):
    """The cell array ``name`` as an (n, 3) float64 array (one component is grey), or None."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy

    array = mesh.GetCellData().GetArray(name)
    if array is None:
        return None
    values = vtk_to_numpy(array).astype(numpy.float64).reshape(mesh.GetNumberOfCells(), -1)
    return numpy.repeat(values, 3, axis=1) if values.shape[1] == 1 else values[:, :3]


def radiosity_exposure(mesh, percentile=99.0, white=1.0, array_name="Radiosity", emission_name="Emission"):
    """The factor from radiosity (W per unit area) to linear display values that brings the
    ``percentile``-th percentile, by area, of the luminance of the faces that do not emit (all
    faces when every face emits or there is no array ``emission_name``) to ``white``. Both sides
    count when the mesh has RadiosityBack (two-sided solve). 1 when everything is black."""
    import numpy

    radiosity = _cell_rgb(mesh, array_name)
    if radiosity is None:
        raise ValueError(f"the mesh has no cell array {array_name!r}")
    emission = _cell_rgb(mesh, emission_name)
    dull = numpy.ones(len(radiosity), dtype=bool) if emission is None else ~numpy.any(emission > 0.0, axis=1)
    if not dull.any():
        dull[:] = True
    areas = _cell_areas(mesh)
    luminance, weights = [radiosity[dull] @ LUMINANCE], [areas[dull]]
    back = _cell_rgb(mesh, array_name + "Back")
    if back is not None:
        luminance.append(back[dull] @ LUMINANCE)
        weights.append(areas[dull])
    return percentile_exposure(numpy.concatenate(luminance), numpy.concatenate(weights), percentile, white)


def percentile_exposure(luminance, weights, percentile=99.0, white=1.0):
    """The exposure rule shared by radiosity_exposure (faces, by area), point_radiosity_exposure
    and the C++ vtkRadiosityToPoints (points, by count): ``white`` over the ``percentile``-th
    weighted percentile of ``luminance`` (the first value, in ascending order, at which the
    cumulative weight reaches percentile / 100 of the total); non-finite values and non-positive
    weights are skipped; 1 when nothing is left or the level is not positive."""
    import numpy

    luminance, weights = numpy.asarray(luminance, dtype=numpy.float64), numpy.asarray(weights, dtype=numpy.float64)
    keep = numpy.isfinite(luminance) & (weights > 0.0)
    luminance, weights = luminance[keep], weights[keep]
    if len(luminance) == 0 or weights.sum() <= 0.0:
        return 1.0
    order = numpy.argsort(luminance)
    cumulative = numpy.cumsum(weights[order])
    at = numpy.searchsorted(cumulative, percentile / 100.0 * cumulative[-1])
    level = luminance[order][min(at, len(order) - 1)]
    return white / level if level > 0.0 else 1.0


def point_radiosity_exposure(mesh, percentile=99.0, white=1.0, array_name="Radiosity", emitting=None):
    """The automatic exposure of vtkRadiosityToPoints, computed again in numpy: percentile_exposure
    of the luminance of the point array ``array_name`` over the points used by cells, every point
    counting once, those marked in the boolean array ``emitting`` left out (unless all are)."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy

    array = mesh.GetPointData().GetArray(array_name)
    if array is None:
        raise ValueError(f"the mesh has no point array {array_name!r}")
    values = vtk_to_numpy(array).astype(numpy.float64).reshape(mesh.GetNumberOfPoints(), -1)[:, :3]
    used = numpy.zeros(len(values), dtype=bool)
    used[vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).astype(numpy.int64)] = True
    dull = used.copy()
    if emitting is not None and numpy.any(used & ~numpy.asarray(emitting, dtype=bool)):
        dull &= ~numpy.asarray(emitting, dtype=bool)
    return percentile_exposure(values[dull] @ LUMINANCE, numpy.ones(int(dull.sum())), percentile, white)


def display_colours(radiosity, exposure):
    """Radiosity (n, 3) times ``exposure``, clamped to [0, 1] and sRGB encoded, as uint8 (n, 3)."""
    import numpy

    linear = numpy.clip(numpy.nan_to_num(numpy.asarray(radiosity, dtype=numpy.float64) * exposure), 0.0, 1.0)
    encoded = numpy.where(linear <= 0.0031308, 12.92 * linear, 1.055 * numpy.power(linear, 1.0 / 2.4) - 0.055)
    return numpy.rint(255.0 * encoded).astype(numpy.uint8)


def _colour_array(colours, name):
    from vtkmodules.util.numpy_support import numpy_to_vtk

    array = numpy_to_vtk(colours, deep=1)
    array.SetName(name)
    return array


def _flat_actor(mesh, colours, name, cull="back"):
    """An actor drawing ``mesh`` (a shallow copy) in the uint8 RGB cell colours ``colours``, by
    ambient light alone (ambient 1, diffuse 0): the colours are shown as they are. ``cull``: the
    side not drawn, "back", "front" or None."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData

    copy = vtkPolyData()
    copy.ShallowCopy(mesh)
    copy.GetCellData().AddArray(_colour_array(colours, name))
    return _direct_colour_actor(copy, name, False, cull)


def _direct_colour_actor(mesh, name, on_points, cull):
    """An actor drawing ``mesh`` in its uint8 RGB array ``name`` (point data, interpolated by
    Gouraud, when ``on_points``; cell data, flat, otherwise), unlit; ``cull`` as for _flat_actor."""
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    if on_points:
        mapper.SetScalarModeToUsePointFieldData()
    else:
        mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray(name)
    mapper.SetColorModeToDirectScalars()  # MapScalars off: the bytes are the colours
    mapper.ScalarVisibilityOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    if on_points:
        prop.SetInterpolationToGouraud()
    else:
        prop.SetInterpolationToFlat()
    prop.SetAmbient(1.0)
    prop.SetDiffuse(0.0)
    prop.SetSpecular(0.0)
    if cull == "back":
        prop.BackfaceCullingOn()
    elif cull == "front":
        prop.FrontfaceCullingOn()
    return actor


def radiosity_scene(mesh, camera=None, size=(800, 800), exposure=None, array_name="Radiosity",
                    emission_name="Emission"):
    """A render window showing the radiosity of a solved mesh as the eye would see it: each
    face in the flat colour of its cell array ``array_name`` (3 components, W per unit area)
    times ``exposure`` (default: radiosity_exposure(mesh), the walls well exposed, emitters
    saturating), clamped and sRGB encoded, unlit. A face is seen from the side its normal points
    to; its back is culled, or shows RadiosityBack after a two-sided solve. ``camera``: a Camera,
    or None to fit the mesh."""
    radiosity = _cell_rgb(mesh, array_name)
    if radiosity is None:
        raise ValueError(f"the mesh has no cell array {array_name!r}")
    if exposure is None:
        exposure = radiosity_exposure(mesh, array_name=array_name, emission_name=emission_name)
    renderer = vtkRenderer()
    renderer.AddActor(_flat_actor(mesh, display_colours(radiosity, exposure), "DisplayColour", "back"))
    back = _cell_rgb(mesh, array_name + "Back")
    if back is not None:
        renderer.AddActor(_flat_actor(mesh, display_colours(back, exposure), "DisplayColourBack", "front"))
    renderer.SetBackground(0.0, 0.0, 0.0)
    _apply_camera(renderer, camera)
    return _window(renderer, size)


def point_colour_scene(mesh, camera=None, size=(800, 800), array_name="RadiosityColor"):
    """A render window showing the output of vtkRadiosityToPoints: its uint8 RGB point array
    ``array_name`` interpolated smoothly (Gouraud) over each face, unlit, backs culled."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData

    if mesh.GetPointData().GetArray(array_name) is None:
        raise ValueError(f"the mesh has no point array {array_name!r}")
    copy = vtkPolyData()
    copy.ShallowCopy(mesh)
    actor = _direct_colour_actor(copy, array_name, True, "back")
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0.0, 0.0, 0.0)
    _apply_camera(renderer, camera)
    return _window(renderer, size)


# --- transport elements ----------------------------------------------------------------------

def _polygon_edges(mesh):
    """Every edge of every polygon of ``mesh``: vertex arrays (a, b) and the cell of each."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy

    polys = mesh.GetPolys()
    connectivity = vtk_to_numpy(polys.GetConnectivityArray()).astype(numpy.int64)
    offsets = vtk_to_numpy(polys.GetOffsetsArray()).astype(numpy.int64)
    if mesh.GetNumberOfCells() != polys.GetNumberOfCells():
        raise ValueError("the mesh has cells other than polygons")
    cells = numpy.repeat(numpy.arange(len(offsets) - 1), numpy.diff(offsets))
    following = numpy.arange(1, len(connectivity) + 1)
    following[offsets[1:] - 1] = offsets[:-1]
    return connectivity, connectivity[following], cells


def _overlapping_edges(points, a, b, tolerance):
    """Pairs (i, j), i != j, of segments (points[a], points[b]) such that the midpoint of i lies
    on j and the two are parallel: i and j overlap over a length (shared edges, and the pieces of
    an edge along a T-junction). Segments are hashed into grid cells about their own length."""
    import numpy

    p, q = points[a], points[b]
    d = q - p
    length = numpy.linalg.norm(d, axis=1)
    middle = 0.5 * (p + q)
    usable = numpy.flatnonzero(length > tolerance)
    if len(usable) == 0:
        return numpy.zeros((0, 2), dtype=numpy.int64)
    unit = numpy.zeros_like(d)
    unit[usable] = d[usable] / length[usable, None]
    longest = length[usable].max()
    level = numpy.full(len(a), -1)
    level[usable] = numpy.floor(numpy.log2(longest / length[usable])).astype(int)  # cell size >= length
    found = []
    for grid in numpy.unique(level[usable]):
        size = longest / 2.0 ** grid
        segments = numpy.flatnonzero(level == grid)
        low = numpy.floor((numpy.minimum(p[segments], q[segments]) - tolerance) / size).astype(numpy.int64)
        high = numpy.floor((numpy.maximum(p[segments], q[segments]) + tolerance) / size).astype(numpy.int64)
        keys, owners = [], []
        for offset in numpy.ndindex(3, 3, 3):
            cell = low + numpy.array(offset)
            inside = numpy.all(cell <= high, axis=1)
            keys.append(_grid_keys(cell[inside]))
            owners.append(segments[inside])
        keys, owners = numpy.concatenate(keys), numpy.concatenate(owners)
        order = numpy.argsort(keys, kind="stable")
        keys, owners = keys[order], owners[order]
        queries = _grid_keys(numpy.floor(middle[usable] / size).astype(numpy.int64))
        first = numpy.searchsorted(keys, queries, side="left")
        counts = numpy.searchsorted(keys, queries, side="right") - first
        if counts.sum() == 0:
            continue
        i = numpy.repeat(usable, counts)
        starts = numpy.repeat(first, counts)
        ramp = numpy.arange(counts.sum()) - numpy.repeat(numpy.cumsum(counts) - counts, counts)
        j = owners[starts + ramp]
        keep = i != j
        i, j = i[keep], j[keep]
        along = numpy.einsum("ij,ij->i", middle[i] - p[j], unit[j])
        off_line = numpy.linalg.norm(middle[i] - p[j] - along[:, None] * unit[j], axis=1)
        parallel = numpy.linalg.norm(numpy.cross(unit[i], unit[j]), axis=1) < 1e-3
        on = (off_line <= tolerance) & (along >= -tolerance) & (along <= length[j] + tolerance) & parallel
        found.append(numpy.stack([i[on], j[on]], axis=1))
    if not found:
        return numpy.zeros((0, 2), dtype=numpy.int64)
    return numpy.unique(numpy.concatenate(found), axis=0)


def _grid_keys(cells):
    """One int64 per integer grid cell (n, 3); collisions only add candidates."""
    import numpy

    cells = cells.astype(numpy.int64)
    return (cells[:, 0] * 73856093) ^ (cells[:, 1] * 19349663) ^ (cells[:, 2] * 83492791)


def element_outlines(elements, array_name="ElementId"):
    """The regions of ``elements`` (cells with equal ``array_name``) as (region of each cell,
    region count, pairs of regions that share a stretch of edge, edges (a, b) on region borders)."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy

    ids = elements.GetCellData().GetArray(array_name)
    if ids is None:
        raise ValueError(f"the mesh has no cell array {array_name!r}")
    _, region = numpy.unique(vtk_to_numpy(ids).astype(numpy.int64), return_inverse=True)
    region = region.reshape(-1)
    count = int(region.max()) + 1 if len(region) else 0
    points = vtk_to_numpy(elements.GetPoints().GetData()).astype(numpy.float64)
    a, b, cells = _polygon_edges(elements)
    bounds = elements.GetBounds()
    diagonal = math.sqrt(sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)))
    overlaps = _overlapping_edges(points, a, b, 1e-5 * max(diagonal, 1e-30))
    ra, rb = region[cells[overlaps[:, 0]]], region[cells[overlaps[:, 1]]]
    pairs = numpy.unique(numpy.sort(numpy.stack([ra, rb], axis=1)[ra != rb], axis=1), axis=0)
    inner = numpy.zeros(len(a), dtype=bool)
    inner[overlaps[ra == rb, 0]] = True
    return region, count, pairs, numpy.stack([a[~inner], b[~inner]], axis=1)


def elements_scene(elements, camera=None, size=(800, 800), array_name="ElementId"):
    """A render window showing the transport elements of a solve (port 1 of
    vtkVectorRadiositySolve): every element (cells of one ``array_name``) in a colour of PALETTE
    that its neighbours do not have (neighbours share a stretch of edge, T-junctions included),
    lightly shaded, its outline drawn in thin dark lines, so that one sees where the solver refined
    (clusters of many faces, single faces, sub-faces). Back faces are culled (two-sided: each side
    is its own cell). ``camera``: a Camera, or None to fit the mesh."""
    import numpy
    from vtkmodules.util.numpy_support import numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    region, count, pairs, outline = element_outlines(elements, array_name)
    palette = numpy.rint(255.0 * numpy.array(PALETTE)).astype(numpy.uint8)
    colour = numpy.array(greedy_colouring(count, pairs.tolist()), dtype=numpy.int64)
    actor = _flat_actor(elements, palette[colour[region]] if count else numpy.zeros((0, 3), numpy.uint8),
                        "ElementColour", "back")
    actor.GetProperty().SetAmbient(0.7)
    actor.GetProperty().SetDiffuse(0.35)
    actor.GetMapper().SetResolveCoincidentTopologyToPolygonOffset()
    actor.GetMapper().SetRelativeCoincidentTopologyPolygonOffsetParameters(1.0, 1.0)

    lines = vtkCellArray()
    lines.SetData(numpy_to_vtkIdTypeArray(numpy.arange(0, 2 * len(outline) + 1, 2), deep=1),
                  numpy_to_vtkIdTypeArray(outline.reshape(-1).copy(), deep=1))
    edges = vtkPolyData()
    edges.SetPoints(elements.GetPoints())
    edges.SetLines(lines)
    edge_mapper = vtkPolyDataMapper()
    edge_mapper.SetInputData(edges)
    edge_mapper.ScalarVisibilityOff()
    edge_actor = vtkActor()
    edge_actor.SetMapper(edge_mapper)
    edge_actor.GetProperty().SetColor(0.1, 0.1, 0.12)
    edge_actor.GetProperty().SetLineWidth(1.0)
    edge_actor.GetProperty().LightingOff()

    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.AddActor(edge_actor)
    renderer.SetBackground(0.12, 0.12, 0.14)
    _apply_camera(renderer, camera)
    return _window(renderer, size)
