"""pvbatch TestReferenceProxy.py PLUGIN.so

Loads the FaceClusterRadiosity plugin and checks the RadiosityReference proxy as a ParaView user
meets it: in the Radiosity category, documented, its defaults the C++ class's, the expert knobs
behind the gear; then runs it straight on a lit closed sphere (no hierarchy needed), where the
radiosity is 1 / (1 - 0.5) = 2, and on the output of VectorRadiositySolve."""
import os
import sys
import tempfile

from paraview import servermanager
from paraview.simple import LoadPlugin, XMLPolyDataReader

LoadPlugin(sys.argv[1], remote=False, ns=globals())
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED: " + message)


from fcr import vtkRadiosityReference  # noqa: E402

ADVANCED = ("RouletteDepth", "MaximumDepth", "NumberOfThreads", "Seed")
prototype = servermanager.ProxyManager().GetPrototypeProxy("filters", "RadiosityReference")
check(prototype is not None, "the proxy RadiosityReference exists")
hints = prototype.GetHints()
menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
check(menu is not None and menu.GetAttribute("category") == "Radiosity", "RadiosityReference is in the Radiosity category")
check(prototype.GetDocumentation().GetDescription() is not None, "RadiosityReference has documentation")
fresh = vtkRadiosityReference()
for name in ("ReflectanceArray", "EmissionArray", "PathsPerFace", "TwoSided") + ADVANCED:
    prop = prototype.GetProperty(name)
    check(prop is not None, f"property {name} exists")
    if prop is None:
        continue
    doc = prop.GetDocumentation()
    check(doc is not None and len(doc.GetDescription().strip()) > 40, f"property {name} is documented")
    if name in ADVANCED:
        check(prop.GetPanelVisibility() == "advanced", f"{name} is an advanced property")
    if not prop.IsA("vtkSMStringVectorProperty"):
        panel, cxx = prop.GetElement(0), float(getattr(fresh, "Get" + name)())
        check(panel == cxx, f"the panel's default {name} ({panel}) is the class's ({cxx})")

import meshes  # noqa: E402

with tempfile.TemporaryDirectory() as tmp:
    scene_file = meshes.write_vtp(meshes.lit_sphere(30), os.path.join(tmp, "sphere.vtp"))
    reader = XMLPolyDataReader(FileName=[scene_file])
    reader.UpdatePipeline()
    mc = RadiosityReference(Input=reader)  # noqa: F821 (defined by LoadPlugin)
    check(list(mc.Reflectance) == ["CELLS", "Reflectance"], f"Reflectance is selected, got {mc.Reflectance}")
    check(list(mc.Emission) == ["CELLS", "Emission"], f"Emission is selected, got {mc.Emission}")
    mc.PathsPerFace = 32
    mc.UpdatePipeline()
    out = servermanager.Fetch(mc)
    radiosity = out.GetCellData().GetArray("Radiosity")
    error = out.GetCellData().GetArray("RadiosityStandardError")
    check(radiosity is not None and error is not None and error.GetNumberOfComponents() == 3,
          "the output has Radiosity and RadiosityStandardError")
    if radiosity is not None:
        low, high = radiosity.GetRange(0)
        check(1.85 < low <= high < 2.15, f"the sphere's radiosity is about 2, got {low} .. {high}")
    paths = out.GetFieldData().GetArray("RadiosityReferencePaths")
    check(paths is not None and paths.GetValue(0) == 32 * out.GetNumberOfCells(), "the statistics ride along")
    # On a solved mesh: the solver's results are replaced, one to one.
    solved = VectorRadiositySolve(Input=FaceClusterHierarchy(Input=reader))  # noqa: F821
    checked = RadiosityReference(Input=solved, PathsPerFace=8)  # noqa: F821
    checked.UpdatePipeline()
    data = servermanager.Fetch(checked)
    check(data.GetCellData().GetArray("RadiosityStandardError") is not None, "the reference runs on a solved mesh")
    check(data.GetFieldData().GetArray("RadiositySolveLinks") is None, "the solver's statistics are dropped")

if failures:
    print(f"{len(failures)} checks failed")
    sys.exit(1)
print("all checks passed")
