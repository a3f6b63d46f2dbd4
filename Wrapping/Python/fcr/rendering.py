"""Offscreen pictures of meshes (needs an X server: run under ``xvfb-run -a`` without a display)."""
import random

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkActor, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL render window)


# Twenty well separated colours (after the "tab20" categorical palette); cluster ids are
# already shuffled by the filter, so neighbours rarely share one.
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
    table = vtkLookupTable()
    count = max(count, 1)
    table.SetNumberOfTableValues(count)
    table.SetTableRange(0, max(count - 1, 1))
    generator = random.Random(seed)
    order = []
    while len(order) < count:
        block = list(range(len(PALETTE)))
        generator.shuffle(block)
        order.extend(block)
    for i in range(count):
        table.SetTableValue(i, *PALETTE[order[i]], 1.0)
    return table


def cluster_scene(mesh, array_name="FaceClusterId", size=(800, 800)):
    """A render window showing ``mesh`` with every cluster of ``array_name`` in its own colour,
    flat shaded, seen from the front and a little above."""
    ids = mesh.GetCellData().GetArray(array_name)
    if ids is None:
        raise ValueError(f"the mesh has no cell array {array_name!r}")
    count = int(ids.GetRange()[1]) + 1
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray(array_name)
    mapper.SetLookupTable(random_colours(count))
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
