"""Run by the real ParaView GUI (`paraview --dr --script=TestCornellBoxGUI.py --exit`, under Xvfb),
with the plugin loaded on start-up as a user's ParaView loads it. Builds the three-filter pipeline on
the Cornell box (or loads it from a state file), colours by RadiosityColor with Map Scalars off,
saves a screenshot of the render view and compares it with a baseline by VTK's image comparison.

The GUI passes no arguments to a script, so they come from the environment:
    FCR_SCENE      the Cornell box .vtp
    FCR_STATE      a .pvsm to load instead of building the pipeline (its data searched beside FCR_SCENE)
    FCR_BASELINE   the baseline PNG
    FCR_OUTPUT     folder for the screenshots
    FCR_WRITE_STATE  (optional) save the pipeline built here as this state file
"""
import os

import paraview.simple
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting

# As in Testing/Python/TestClusterImage.py: vtkTesting's error (vtkImageDifference summed over the
# image after its small-shift search) is 0 for identical renderings; VTK's default threshold 10
# tolerates rasterisation noise.
THRESHOLD = 10.0
SIZE = [400, 400]
# The published Cornell box camera (fcr.rendering.CORNELL_BOX_CAMERA): eye at (278, 273, -800) mm
# looking along +z, a 35 mm lens on 25 mm film (39.3 degrees vertical).
CAMERA = dict(CameraPosition=[278.0, 273.0, -800.0], CameraFocalPoint=[278.0, 273.0, 0.0],
              CameraViewUp=[0.0, 1.0, 0.0], CameraViewAngle=39.3)

scene, baseline, output = os.environ["FCR_SCENE"], os.environ["FCR_BASELINE"], os.environ["FCR_OUTPUT"]
state = os.environ.get("FCR_STATE")
name = "state" if state else "pipeline"


def fail(message):
    # SystemExit would end the GUI before it shows the script's output; the test fails on "FAILED".
    raise RuntimeError(f"FAILED: {message}")


# Loaded on start-up from the plugins folder beside the executable, not through a dialog or setting.
from paraview.modules.vtkRemotingCore import vtkPVPluginTracker  # noqa: E402

tracker = vtkPVPluginTracker.GetInstance()
plugin = [tracker.GetPluginFileName(i) for i in range(tracker.GetNumberOfPlugins())
          if tracker.GetPluginName(i) == "FaceClusterRadiosity" and tracker.GetPluginLoaded(i)]
if not plugin or "/usr/bin/plugins/FaceClusterRadiosity/" not in plugin[0]:
    fail(f"the plugin was not loaded from a plugins folder beside the executable: {plugin}")

# paraview.simple fits the camera at the first Render unless told not to (as its saved Python states
# do); both the state's camera and ours are the published one.
paraview.simple._DisableFirstRenderCameraReset()
if state:
    LoadState(state, data_directory=os.path.dirname(scene))
    view = GetActiveView()
    smooth = FindSource("RadiosityToPoints1")
    if smooth is None:
        fail(f"{state} has no RadiosityToPoints1: {list(GetSources())}")
else:
    # As a GUI user does: each filter applied before the next is made on it, so that the array
    # choices are filled from data (and the state file saved from here names them).
    # The scene from Sources > Radiosity (the plugin's own copy of the published box, equal to
    # Data/cornell_box.vtp), so the test needs no data file.
    reader = RadiositySceneSource(registrationName="CornellBox", Scene="Cornell Box")  # noqa: F405
    reader.UpdatePipeline()
    if reader.GetDataInformation().GetNumberOfCells() != 9470:
        fail(f"the Cornell box scene has {reader.GetDataInformation().GetNumberOfCells()} faces, not 9470")
    clusters = FaceClusterHierarchy(registrationName="FaceClusterHierarchy1", Input=reader)  # noqa: F405
    clusters.UpdatePipeline()
    lit = VectorRadiositySolve(registrationName="VectorRadiositySolve1", Input=clusters)  # noqa: F405
    lit.UpdatePipeline()
    smooth = RadiosityToPoints(registrationName="RadiosityToPoints1", Input=lit)  # noqa: F405
    view = GetActiveViewOrCreate("RenderView")
    display = Show(smooth, view)
    ColorBy(display, ("POINTS", "RadiosityColor"))
    display.MapScalars = 0
    # RadiosityColor is the light already: shown as it is, not shaded again by ParaView's lights.
    display.Interpolation = "Gouraud"
    display.Ambient = 1.0
    display.Diffuse = 0.0
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    SetActiveSource(smooth)
    for key, value in CAMERA.items():
        setattr(view, key, value)

smooth.UpdatePipeline()
points = smooth.GetDataInformation().GetNumberOfPoints()
if "RadiosityColor" not in smooth.PointData.keys():
    fail(f"no RadiosityColor: {list(smooth.PointData.keys())}")
lit = FindSource("VectorRadiositySolve1")
if lit.Reflectance[1] != "Reflectance" or lit.Emission[1] != "Emission":
    fail(f"the solve reads {lit.Reflectance}, {lit.Emission}")
display = GetDisplayProperties(smooth, view)
if display.ColorArrayName[1] != "RadiosityColor" or display.MapScalars != 0:
    fail(f"coloured by {display.ColorArrayName}, MapScalars {display.MapScalars}")

screenshot = os.path.join(output, f"cornell_box_gui_{name}.png")
Render(view)
SaveScreenshot(screenshot, view, ImageResolution=SIZE)
if os.environ.get("FCR_WRITE_STATE"):
    SaveState(os.environ["FCR_WRITE_STATE"])


def image_error(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    testing = vtkTesting()
    for argument in ("-V", baseline, "-T", output):
        testing.AddArgument(argument)
    result = testing.RegressionTest(reader, THRESHOLD)
    return result == vtkTesting.PASSED, testing.GetImageDifference()


passed, error = image_error(screenshot)
if not passed:
    fail(f"{screenshot} differs from {baseline} by {error} (threshold {THRESHOLD})")
# Guard against a comparison that passes anything: the same view coloured by the default solid colour.
ColorBy(display, None)
Render(view)
grey = os.path.join(output, f"cornell_box_gui_{name}_uncoloured.png")
SaveScreenshot(grey, view, ImageResolution=SIZE)
caught, grey_error = image_error(grey)
if caught or grey_error < 3 * THRESHOLD:
    fail(f"the comparison did not catch the uncoloured view (error {grey_error})")
print(f"GUI Cornell box ({name}): plugin {plugin[0]}, {points} points, image difference {error:.3f} "
      f"(threshold {THRESHOLD}; uncoloured view {grey_error:.0f})")
