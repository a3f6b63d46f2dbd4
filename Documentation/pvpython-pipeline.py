"""The three filters of face cluster radiosity in a ParaView Python script: light the published
Cornell box, check the answer, and save a picture as the eye would see it.

    pvbatch Documentation/pvpython-pipeline.py [--plugin SO] [--scene VTP] [--png PNG]

(pvpython works as well; without a display use `pvbatch --force-offscreen-rendering` or
`xvfb-run -a pvbatch ...`). By default it loads the plugin from the build tree `build/` of this
repository (or $FCR_BUILD_DIR), reads Data/cornell_box.vtp and writes cornell_box_pvpython.png in
the current folder. See Documentation/pvpython-pipeline.md.
"""
import argparse
import os

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403  (the ParaView way: paraview.simple's names)

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("FCR_BUILD_DIR", os.path.join(SOURCE, "build"))
parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("--plugin", default=os.path.join(
    BUILD, "lib", "paraview-5.11", "plugins", "FaceClusterRadiosity", "FaceClusterRadiosity.so"))
parser.add_argument("--scene", default=os.path.join(SOURCE, "Data", "cornell_box.vtp"))
parser.add_argument("--png", default="cornell_box_pvpython.png")
args = parser.parse_args()

# --- the pipeline: what a user types -------------------------------------------------------
LoadPlugin(args.plugin, remote=False, ns=globals())
scene = XMLPolyDataReader(FileName=[args.scene])        # cell arrays Reflectance and Emission
clusters = FaceClusterHierarchy(Input=scene)             # preprocessing, once per model
lit = VectorRadiositySolve(Input=clusters)               # cell Radiosity and Irradiance
lit.Epsilon = 1e-4                                       # the default, shown as an example of a property
smooth = RadiosityToPoints(Input=lit)                    # point Radiosity and RadiosityColor

if os.environ.get("DISPLAY"):
    # Xvfb (xvfb-run without -noreset) restarts when its last client disconnects, and ParaView
    # closes its OpenGL probe window just before opening the view's, which then fails now and then
    # ("bad X server connection"). A window held open here keeps the server up in between.
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

    held_window = vtkRenderWindow()
    held_window.SetOffScreenRendering(1)
    held_window.Initialize()

view = CreateView("RenderView")
view.ViewSize = [800, 800]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
display = Show(smooth, view)
ColorBy(display, ("POINTS", "RadiosityColor"))
display.MapScalars = 0          # the bytes are the colours, no colour map
display.Ambient = 1.0           # unlit: the light is in the colours already
display.Diffuse = 0.0
display.Specular = 0.0
display.BackfaceRepresentation = "Cull Backface"  # faces are lit on the side their normal points to
# The published camera: eye at (278, 273, -800) mm looking along +z, a 35 mm lens on 25 mm film.
view.CameraPosition = [278.0, 273.0, -800.0]
view.CameraFocalPoint = [278.0, 273.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 39.31
SaveScreenshot(args.png, view, ImageResolution=[800, 800])

# --- checks of the answer ------------------------------------------------------------------
import numpy  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkCellCenters  # noqa: E402
from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402

solved = servermanager.Fetch(lit)
cells = solved.GetCellData()
radiosity, irradiance = (vtk_to_numpy(cells.GetArray(name)) for name in ("Radiosity", "Irradiance"))
reflectance, emission = (vtk_to_numpy(cells.GetArray(name)) for name in ("Reflectance", "Emission"))
names = solved.GetFieldData().GetAbstractArray("QuadNames")
quad = numpy.array([names.GetValue(i) for i in range(names.GetNumberOfValues())])[
    vtk_to_numpy(cells.GetArray("QuadId"))]
sizes = vtkCellSizeFilter()
sizes.SetInputData(solved)
sizes.Update()
area = vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Area"))
centres = vtkCellCenters()
centres.SetInputData(solved)
centres.Update()
centre = vtk_to_numpy(centres.GetOutput().GetPoints().GetData())


def mean(values, where):
    return (values[where] * area[where, None]).sum(axis=0) / area[where].sum()


# 1. Every face obeys B = e + rho H, the equation the solver ends on.
assert numpy.allclose(radiosity, emission + reflectance * irradiance, rtol=1e-9, atol=1e-12)

# 2. Colour: the red wall reflects red about ten times more than green, the green wall the opposite.
red, green = mean(radiosity, quad == "left_wall"), mean(radiosity, quad == "right_wall")
assert red[0] > 5.0 * red[1], f"red wall {red}"
assert green[1] > 1.5 * green[0], f"green wall {green}"

# 3. The upper back wall (above both blocks, nothing between it and the light) receives at least
#    the light's direct irradiance, sum over light faces of e A cos cos / (pi r^2), and the
#    interreflections add to it.
light, wall = quad == "light", (quad == "back_wall") & (centre[:, 1] > 350.0)
ray = centre[wall][:, None, :] - centre[light][None, :, :]          # light face -> wall face, mm
distance = numpy.linalg.norm(ray, axis=2)
cos_light = numpy.clip(-ray[:, :, 1] / distance, 0.0, None)         # the light faces down (-y)
cos_wall = numpy.clip(ray[:, :, 2] / distance, 0.0, None)           # the back wall faces -z
kernel = cos_light * cos_wall / (numpy.pi * distance ** 2) * area[light][None, :]
direct = (kernel @ emission[light] * area[wall, None]).sum(axis=0) / area[wall].sum()
received = mean(irradiance, wall)
assert numpy.all(received > 0.97 * direct), f"upper back wall irradiance {received} below the direct {direct}"
assert numpy.all(received < 2.0 * direct), f"upper back wall irradiance {received} implausibly above {direct}"

# 4. The picture: the red wall on the left is red, the green on the right green, the light white.
reader = vtkPNGReader()
reader.SetFileName(args.png)
reader.Update()
image = reader.GetOutput()
width, height, _ = image.GetDimensions()
pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)[::-1, :, :3].astype(float)
left, right = pixels[300:500, 40:140].reshape(-1, 3).mean(axis=0), pixels[300:500, 660:760].reshape(-1, 3).mean(axis=0)
assert (width, height) == (800, 800), (width, height)
assert left[0] > 2.0 * left[1], f"red wall pixels {left}"
assert right[1] > 1.3 * right[0], f"green wall pixels {right}"
assert pixels[105:122, 350:450].min() > 240, "the light is not white"

print(f"{solved.GetNumberOfCells()} faces; red wall radiosity {red.round(3)}, green wall {green.round(3)}; "
      f"upper back wall irradiance {received.round(3)} = {(received / direct).round(3)} x the light's direct "
      f"{direct.round(3)}; picture {args.png}")
