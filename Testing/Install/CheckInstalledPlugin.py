"""Run by the staged root's pvpython (ROOT/usr/bin/pvpython, a link to Debian's) from a folder
outside the source and build trees, with no PV_PLUGIN_PATH and no LoadPlugin call:

    ROOT/usr/bin/pvpython CheckInstalledPlugin.py ROOT

ParaView loads on start-up every plugin in the folder `plugins` beside the executable it was
started as; the install's link there must bring in the proxies, and the plugin its filter library
through the install's RPATH."""
import os
import sys

import staged

from paraview.simple import *  # noqa: F401,F403

root = os.path.realpath(sys.argv[1])
failures = []

try:
    FaceClusterHierarchy  # noqa: B018,F405 (defined when the plugin was loaded on start-up)
except NameError:
    print("FAILED: FaceClusterHierarchy is not defined: the plugin was not loaded on start-up")
    sys.exit(1)

from paraview.modules.vtkRemotingCore import vtkPVPluginTracker  # noqa: E402

tracker = vtkPVPluginTracker.GetInstance()
loaded = {tracker.GetPluginName(i): tracker.GetPluginFileName(i)
          for i in range(tracker.GetNumberOfPlugins()) if tracker.GetPluginLoaded(i)}
expected = os.path.join(root, "usr", "bin", "plugins", "FaceClusterRadiosity", "FaceClusterRadiosity.so")
if os.path.realpath(loaded.get("FaceClusterRadiosity", "")) != os.path.realpath(expected):
    failures.append(f"FaceClusterRadiosity loaded from {loaded.get('FaceClusterRadiosity')}, not {expected}")

clusters = FaceClusterHierarchy(Input=Sphere(ThetaResolution=16, PhiResolution=16))  # noqa: F405
clusters.UpdatePipeline()
faces = clusters.GetDataInformation().GetNumberOfCells()
if faces != 2 * 16 * (16 - 2):  # the sphere's triangles
    failures.append(f"the hierarchy's output has {faces} faces")
if "FaceClusterId" not in clusters.CellData.keys():
    failures.append(f"no FaceClusterId: {list(clusters.CellData.keys())}")
libraries, failure = staged.loaded_from("libFaceClusterRadiosityFilters", os.path.join(root, "usr", "local", "lib"))
failures.append(failure)

staged.finish(failures, f"plugin auto-loaded from {loaded.get('FaceClusterRadiosity')}; FaceClusterHierarchy made "
              f"{faces} faces with {libraries}")
