"""pvbatch TestBadInputProxy.py PLUGIN.so

Bad input through ParaView's proxies, as a GUI user meets it: a mesh with a reflectance of 1, one
without Emission, a saved .vtp whose hierarchy arrays were edited, and one with NaN coordinates.
The filters' errors must reach ParaView's output window with the problem and a count, and the
data must pass through the filter unchanged. The errors are caught by an output window installed
around each update (so ctest's check for "ERROR: " lines only sees errors this script did not
expect)."""
import math
import os
import sys
import tempfile

from paraview import servermanager
from paraview.simple import LoadPlugin, XMLPolyDataReader
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

plugin = sys.argv[1]
LoadPlugin(plugin, remote=False, ns=globals())

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import meshes  # noqa: E402

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def messages_of(proxy):
    """Updates `proxy`; returns what reached the output window meanwhile."""
    previous = vtkOutputWindow.GetInstance()
    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    try:
        with meshes.quiet_pipeline():  # VTK's log on stderr repeats every error
            proxy.UpdatePipeline()
    finally:
        vtkOutputWindow.SetInstance(previous)
    return window.GetOutput()


def check_passes_through(proxy, original, what):
    out = servermanager.Fetch(proxy)
    changed = meshes.differences(original, out)
    check(changed == [], f"{what}: the data passes through unchanged, changed {changed}")
    check(out.GetCellData().GetArray("Radiosity") is None, f"{what}: no Radiosity is made up")


with tempfile.TemporaryDirectory() as tmp:
    sphere = meshes.lit_sphere(30)  # 840 faces
    faces = sphere.GetNumberOfCells()
    rho = sphere.GetCellData().GetArray("Reflectance")
    for face in (1, 2, 3):
        rho.SetComponent(face, 0, 1.0)
    hierarchy = FaceClusterHierarchy(Input=XMLPolyDataReader(FileName=[meshes.write_vtp(sphere, os.path.join(tmp, "rho.vtp"))]))  # noqa: F821
    text = messages_of(hierarchy)
    check(text == "", f"the hierarchy takes the mesh silently, got {text!r}")
    with_hierarchy = servermanager.Fetch(hierarchy)
    solve = VectorRadiositySolve(Input=hierarchy)  # noqa: F821
    text = messages_of(solve)
    check("ERROR" in text and f"Reflectance must be below 1" in text and f"3 of {faces} faces" in text,
          f"reflectance of 1 is an error with a count in the output window, got {text!r}")
    check_passes_through(solve, with_hierarchy, "reflectance of 1")

    # Emission missing: named.
    del_emission = meshes.lit_sphere(30)
    del_emission.GetCellData().RemoveArray("Emission")
    hierarchy = FaceClusterHierarchy(Input=XMLPolyDataReader(FileName=[meshes.write_vtp(del_emission, os.path.join(tmp, "dark.vtp"))]))  # noqa: F821
    hierarchy.UpdatePipeline()
    with_hierarchy = servermanager.Fetch(hierarchy)
    solve = VectorRadiositySolve(Input=hierarchy)  # noqa: F821
    text = messages_of(solve)
    # Without the domain's "None" entry ParaView selected another cell array (FaceClusterId) in
    # place of the missing Emission, and the solve went on with it.
    check(list(solve.Emission) == ["POINTS", "None"], f"nothing is selected for Emission, got {solve.Emission}")
    check("ERROR" in text and "no cell array 'Emission'" in text, f"a missing Emission array is named, got {text!r}")
    check_passes_through(solve, with_hierarchy, "no Emission")

    # A saved result whose hierarchy area was edited, reused by the hierarchy filter and solved.
    saved = meshes.snapshot(servermanager.Fetch(hierarchy))
    meshes.add_uniform_cell_array(saved, "Emission", 1.0)
    area = saved.GetFieldData().GetArray("FaceClusterHierarchyArea")
    area.SetValue(area.GetNumberOfTuples() - 1, 2.0 * area.GetValue(area.GetNumberOfTuples() - 1))
    edited_file = meshes.write_vtp(saved, os.path.join(tmp, "edited.vtp"))
    reuse = FaceClusterHierarchy(Input=XMLPolyDataReader(FileName=[edited_file]), ReuseInputHierarchy=1)  # noqa: F821
    text = messages_of(reuse)
    nodes = area.GetNumberOfTuples()
    check("ERROR" in text and f"1 of {nodes} nodes have an area that is not the sum of their children's" in text,
          f"an edited hierarchy is refused with a count, got {text!r}")
    check(meshes.differences(meshes.read_vtp(edited_file), servermanager.Fetch(reuse)) == [],
          "the refused file passes through unchanged")

    # NaN coordinates: refused by the hierarchy with a count.
    broken = meshes.lit_sphere(30)
    broken.GetPoints().SetPoint(0, math.nan, 0.0, 0.0)
    broken_file = meshes.write_vtp(broken, os.path.join(tmp, "nan.vtp"))
    hierarchy = FaceClusterHierarchy(Input=XMLPolyDataReader(FileName=[broken_file]))  # noqa: F821
    text = messages_of(hierarchy)
    check("ERROR" in text and f"1 of {broken.GetNumberOfPoints()} points have NaN or infinite coordinates" in text,
          f"NaN coordinates are an error with a count, got {text!r}")
    check(meshes.differences(meshes.read_vtp(broken_file), servermanager.Fetch(hierarchy)) == [],
          "the mesh with NaN passes through unchanged")

for message in failures:
    print("FAILED: " + message)
if failures:
    print(f"{len(failures)} checks failed")
    sys.exit(1)
print("bad input reaches the output window and the data passes through")
