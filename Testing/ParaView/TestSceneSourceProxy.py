"""pvbatch TestSceneSourceProxy.py PLUGIN.so

Loads the FaceClusterRadiosity plugin as ParaView does and checks the scene source a ParaView user
finds in Sources > Radiosity: documented properties whose defaults are the C++ class's, the advanced
ones behind the gear, and every scene made with its arrays (no data files needed: the scenes'
data is compiled into the plugin)."""
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin

LoadPlugin(sys.argv[1], remote=False, ns=globals())
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED: " + message)


from fcr import vtkRadiositySceneSource  # noqa: E402

prototype = servermanager.ProxyManager().GetPrototypeProxy("sources", "RadiositySceneSource")
check(prototype is not None, "the proxy RadiositySceneSource is in the group sources")
hints = prototype.GetHints()
menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
check(menu is not None and menu.GetAttribute("category") == "Radiosity", "the scene source is in Sources > Radiosity")
fresh = vtkRadiositySceneSource()
NAMES = ("Scene", "TargetFaceCount", "PebbleCount", "Seed", "FurnaceReflectance", "FurnaceEmission")
properties = {name: prototype.GetProperty(name) for name in NAMES}
check(all(properties.values()), f"the properties {NAMES} exist")
undocumented = [n for n, p in properties.items() if p and len(p.GetDocumentation().GetDescription().strip()) <= 40]
check(not undocumented, f"every property is documented, not {undocumented}")
panel = {n: p.GetElement(0) for n, p in properties.items() if p}
cxx = {n: float(getattr(fresh, "Get" + n)()) for n in NAMES}
check(panel == cxx, f"the panel's defaults {panel} are the class's {cxx}")
for name in ("Seed", "FurnaceReflectance", "FurnaceEmission"):
    check(prototype.GetProperty(name).GetPanelVisibility() == "advanced", f"{name} is an advanced property")

source = RadiositySceneSource()  # noqa: F821 (defined by LoadPlugin)
for scene, faces in (("Cornell Box", 9470), ("Museum", None), ("Furnace Sphere", None), ("Pebbles", None)):
    source.Scene = scene
    source.TargetFaceCount = 20000
    source.PebbleCount = 100
    source.UpdatePipeline()
    data = servermanager.Fetch(source)
    count = data.GetNumberOfCells()
    if faces is not None:
        check(count == faces, f"{scene}: {faces} faces, got {count}")
    else:
        check(abs(count / 20000 - 1.0) < 0.05, f"{scene}: about 20,000 faces, got {count}")
    for array in ("Reflectance", "Emission"):
        values = data.GetCellData().GetArray(array)
        check(values is not None and values.GetNumberOfComponents() == 3, f"{scene}: cell array {array}, 3 components")
    emission = data.GetCellData().GetArray("Emission")
    check(emission is not None and emission.GetRange(-1)[1] > 0, f"{scene}: something emits")

if failures:
    print(f"{len(failures)} checks failed")
    sys.exit(1)
print("all checks passed")
