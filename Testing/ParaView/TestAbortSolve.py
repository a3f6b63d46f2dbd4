"""A long solve started from pvpython is aborted through an observer on its progress: the filter
must stop soon after the request, say so plainly, and leave both outputs empty and flagged as
aborted (vtkAlgorithm.ABORTED, which this VTK passes downstream: Radiosity To Points then does
nothing). The abort request stays set until it is cleared (VTK's rule, as in its TestAbortExecute);
after that the next update solves in full.

    pvbatch TestAbortSolve.py PLUGIN CORNELL_BOX.vtp
"""
import sys
import time

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm

plugin, scene = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

clusters = FaceClusterHierarchy(Input=XMLPolyDataReader(FileName=[scene]))  # noqa: F405
clusters.UpdatePipeline()
# A small Epsilon: a solve of many seconds on the Cornell box (1.5 s at the default 1e-4).
lit = VectorRadiositySolve(Input=clusters, Epsilon=1e-7)  # noqa: F405
smooth = RadiosityToPoints(Input=lit)  # noqa: F405
solver = lit.GetClientSideObject()  # the vtkVectorRadiositySolve (builtin session)

warnings = []
abort = {"after": 0.5, "requested": None, "progress": None}


def on_progress(caller, event):
    # Abort on the first progress report half a second into the solve.
    if abort["requested"] is None and time.monotonic() - abort["start"] > abort["after"]:
        abort["requested"], abort["progress"] = time.monotonic(), caller.GetProgress()
        caller.SetAbortExecuteAndUpdateTime()


def on_warning(caller, event, text=None):
    warnings.append((text or "").strip().split("): ", 1)[-1])


on_warning.CallDataType = "string0"
observers = [solver.AddObserver(vtkCommand.ProgressEvent, on_progress),
             solver.AddObserver(vtkCommand.WarningEvent, on_warning)]

abort["start"] = time.monotonic()
smooth.UpdatePipeline()
ended = time.monotonic()
assert abort["requested"] is not None, "the solve ended before the abort was requested"
stop_seconds = ended - abort["requested"]
assert stop_seconds < 1.0, f"the solve took {stop_seconds:.2f} s to stop after the abort"
assert abort["progress"] < 0.9, f"the abort came only at progress {abort['progress']:.2f}"
assert any("aborted" in w for w in warnings), f"no warning says the solve was aborted: {warnings}"
faces = lit.GetDataInformation(0).GetNumberOfCells()
elements = lit.GetDataInformation(1).GetNumberOfCells()
assert faces == 0 and elements == 0, f"aborted outputs have {faces} faces and {elements} elements"
assert "Radiosity" not in lit.CellData.keys(), "the aborted output has a Radiosity array"
flagged = [port for port in (0, 1) if solver.GetOutputInformation(port).Get(vtkAlgorithm.ABORTED())]
assert flagged == [0, 1], f"outputs flagged as aborted: {flagged}"
points = smooth.GetDataInformation().GetNumberOfPoints()
downstream = smooth.GetClientSideObject().GetOutputInformation(0).Get(vtkAlgorithm.ABORTED())
assert points == 0 and downstream, f"downstream of the abort: {points} points, flagged {downstream}"

# The filter is not stuck aborted: the next update (default Epsilon) solves in full.
for observer in observers:
    solver.RemoveObserver(observer)
solver.SetAbortExecute(0)
lit.Epsilon = 1e-4
smooth.UpdatePipeline()
solved = lit.GetDataInformation(0).GetNumberOfCells()
assert solved == 9470 and "Radiosity" in lit.CellData.keys(), f"the solve after the abort has {solved} faces"
assert not solver.GetOutputInformation(0).Get(vtkAlgorithm.ABORTED()), "the full solve is still flagged aborted"
assert "RadiosityColor" in smooth.PointData.keys(), "no RadiosityColor after the full solve"

print(f"aborted at progress {abort['progress']:.3f}, stopped {stop_seconds * 1000:.0f} ms after the request "
      f"({ended - abort['start']:.2f} s in all) with empty outputs and the warning \"{warnings[-1]}\"; "
      f"the next update solved {solved} faces")
