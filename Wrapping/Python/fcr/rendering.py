"""Offscreen pictures of meshes (needs an X server: run under ``xvfb-run -a`` without a display)."""
import random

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
    neighbours = [set() for _ in range(count)]
    for a, b in pairs.tolist():
        neighbours[a].add(b)
        neighbours[b].add(a)
    colour = [-1] * count
    generator = random.Random(7)
    for cluster in sorted(range(count), key=lambda c: (-len(neighbours[c]), c)):
        taken = {colour[n] for n in neighbours[cluster]}
        free = [c for c in range(len(PALETTE)) if c not in taken]
        colour[cluster] = generator.choice(free) if free else generator.randrange(len(PALETTE))
    return _table([PALETTE[c] for c in colour])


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
    renderer.ResetCamera()
    camera = renderer.GetActiveCamera()
    camera.Elevation(15)
    camera.Azimuth(20)
    camera.Zoom(1.3)
    renderer.ResetCameraClippingRange()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*size)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    return window


def save_png(window, path):
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
