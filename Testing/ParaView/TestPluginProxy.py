"""pvbatch TestPluginProxy.py PLUGIN.so bunny.vtp

Loads the FaceClusterRadiosity plugin as ParaView does, runs FaceClusterHierarchy on the bunny
and checks what a ParaView user sees: the proxy in the Radiosity category with documented
properties, and the output's arrays."""
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, XMLPolyDataReader

plugin, bunny_file = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED: " + message)


reader = XMLPolyDataReader(FileName=[bunny_file])
hierarchy = FaceClusterHierarchy(Input=reader)  # noqa: F821 (defined by LoadPlugin)
hierarchy.ClusterCount = 40
hierarchy.UpdatePipeline()

data = servermanager.Fetch(hierarchy)
faces = data.GetNumberOfCells()
check(faces == 3674, f"the bunny has 3674 faces, got {faces}")
topology = data.GetFieldData().GetArray("FaceClusterHierarchyTopology")
check(topology is not None and topology.GetNumberOfTuples() == 2 * faces - 1,
      "the hierarchy rides along as field data, one tree of 2k-1 nodes")
ids = data.GetCellData().GetArray("FaceClusterId")
check(ids is not None and ids.GetRange() == (0.0, 39.0), f"FaceClusterId spans the 40 clusters, got {ids and ids.GetRange()}")

# The panel: category, documentation on the proxy and on every property.
prototype = servermanager.ProxyManager().GetPrototypeProxy("filters", "FaceClusterHierarchy")
hints = prototype.GetHints()
menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
check(menu is not None and menu.GetAttribute("category") == "Radiosity", "the proxy is in the Radiosity category")
check(prototype.GetDocumentation().GetDescription() is not None, "the proxy has documentation")
for name in ("ClusterCount", "GenerateClusterIds", "ReuseInputHierarchy", "PlanarityWeight",
             "OrientationWeight", "ShapeWeight", "BalanceWeight", "SizeWeight", "CoverageWeight"):
    prop = prototype.GetProperty(name)
    check(prop is not None, f"property {name} exists")
    if prop is not None:
        doc = prop.GetDocumentation()
        check(doc is not None and len(doc.GetDescription().strip()) > 40, f"property {name} is documented")
# The panel's defaults are the C++ class's (the VTK Python package, built against the same VTK,
# imports in pvbatch too).
from fcr import vtkFaceClusterHierarchy  # noqa: E402

fresh = vtkFaceClusterHierarchy()
for name in ("PlanarityWeight", "OrientationWeight", "ShapeWeight", "BalanceWeight", "SizeWeight",
             "CoverageWeight", "ClusterCount", "GenerateClusterIds", "ReuseInputHierarchy"):
    panel = prototype.GetProperty(name).GetElement(0)
    check(abs(panel - float(getattr(fresh, "Get" + name)())) < 1e-12,
          f"the panel's default {name} ({panel}) is the class's ({getattr(fresh, 'Get' + name)()})")

if failures:
    print(f"{len(failures)} checks failed")
    sys.exit(1)
print("all checks passed")
