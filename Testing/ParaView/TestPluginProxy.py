"""pvbatch TestPluginProxy.py PLUGIN.so bunny.vtp

Loads the FaceClusterRadiosity plugin as ParaView does, runs FaceClusterHierarchy on the bunny,
VectorRadiositySolve and RadiosityToPoints on a lit sphere, and checks what a ParaView user sees: the proxies in
the Radiosity category with documented properties whose defaults are the C++ classes', and the
outputs' arrays."""
import os
import sys
import tempfile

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


def check_panel(proxy_name, fresh, properties):
    """The panel: category, documentation on the proxy and on every property, and defaults equal
    to those of `fresh`, a new instance of the C++ class (the VTK Python package, built against
    the same VTK, imports in pvbatch too)."""
    prototype = servermanager.ProxyManager().GetPrototypeProxy("filters", proxy_name)
    hints = prototype.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    check(menu is not None and menu.GetAttribute("category") == "Radiosity",
          f"{proxy_name} is in the Radiosity category")
    check(prototype.GetDocumentation().GetDescription() is not None, f"{proxy_name} has documentation")
    for name in properties:
        prop = prototype.GetProperty(name)
        check(prop is not None, f"property {proxy_name}.{name} exists")
        if prop is None:
            continue
        doc = prop.GetDocumentation()
        check(doc is not None and len(doc.GetDescription().strip()) > 40, f"property {proxy_name}.{name} is documented")
        if prop.IsA("vtkSMStringVectorProperty"):
            continue  # array selections: checked below
        panel = prop.GetElement(0)
        cxx = float(getattr(fresh, "Get" + name)())
        check(abs(panel - cxx) <= 1e-12 * abs(cxx), f"the panel's default {proxy_name}.{name} ({panel}) is the class's ({cxx})")
    return prototype


from fcr import vtkFaceClusterHierarchy, vtkRadiosityToPoints, vtkVectorRadiositySolve  # noqa: E402

check_panel("FaceClusterHierarchy", vtkFaceClusterHierarchy(),
            ("ClusterCount", "GenerateClusterIds", "ReuseInputHierarchy", "PlanarityWeight", "OrientationWeight",
             "ShapeWeight", "BalanceWeight", "SizeWeight", "CoverageWeight"))

# The solver: on a closed sphere of reflectance 0.5 and emission 1, B = 1 / (1 - 0.5) = 2.
import meshes  # noqa: E402

ADVANCED = ("MinimumAreaFraction", "MaximumIterations", "ConvergenceTolerance", "OccludedEpsilonFactor",
            "NumberOfThreads", "Seed", "CacheSetup", "GenerateElementOutput", "SteppedRefinement", "MaximumShots", "ReceiverSamples", "VisibilityRays")
solver_prototype = check_panel(
    "VectorRadiositySolve", vtkVectorRadiositySolve(),
    ("ReflectanceArray", "EmissionArray", "Epsilon", "SamplesPerLink", "TwoSided", "TransferMode", "Method",
     "ProgressiveTolerance") + ADVANCED)
for name in ADVANCED:
    check(solver_prototype.GetProperty(name).GetPanelVisibility() == "advanced", f"{name} is an advanced property")
POINTS_ADVANCED = ("Gamma", "GammaValue", "ReflectanceArrayName", "EmissionArrayName")
points_prototype = check_panel("RadiosityToPoints", vtkRadiosityToPoints(),
                               ("RadiosityArray", "Weighting", "FeatureAngle", "Exposure") + POINTS_ADVANCED)
for name in POINTS_ADVANCED:
    check(points_prototype.GetProperty(name).GetPanelVisibility() == "advanced", f"{name} is an advanced property")
for name in ("ReflectanceArrayName", "EmissionArrayName"):
    panel = points_prototype.GetProperty(name).GetElement(0)
    cxx = getattr(vtkRadiosityToPoints(), "Get" + name)()
    check(panel == cxx, f"the panel's default RadiosityToPoints.{name} ({panel}) is the class's ({cxx})")
with tempfile.TemporaryDirectory() as tmp:
    scene_file = meshes.write_vtp(meshes.lit_sphere(60), os.path.join(tmp, "sphere.vtp"))
    scene = FaceClusterHierarchy(Input=XMLPolyDataReader(FileName=[scene_file]))  # noqa: F821
    scene.UpdatePipeline()  # as the GUI's Apply does: the array lists come from the input's data
    solve = VectorRadiositySolve(Input=scene)  # noqa: F821 (defined by LoadPlugin)
    check(list(solve.Reflectance) == ["CELLS", "Reflectance"], f"Reflectance is selected, got {solve.Reflectance}")
    check(list(solve.Emission) == ["CELLS", "Emission"], f"Emission is selected, got {solve.Emission}")
    check(solve.TransferMode == "Vector", f"the transfer mode is Vector, got {solve.TransferMode}")
    solve.UpdatePipeline()
    lit = servermanager.Fetch(solve)
    radiosity = lit.GetCellData().GetArray("Radiosity")
    check(radiosity is not None and radiosity.GetNumberOfComponents() == 3, "the output has the cell array Radiosity")
    if radiosity is not None:
        low, high = radiosity.GetRange(0)
        check(1.9 < low <= high < 2.1, f"the sphere's radiosity is about 2, got {low} .. {high}")
    residual = lit.GetFieldData().GetArray("RadiositySolveEnergyResidual")
    check(residual is not None and residual.GetValue(0) < 0.02, "the statistics ride along, energy is conserved")
    check(lit.GetFieldData().GetArray("FaceClusterHierarchyTopology") is not None, "the hierarchy passes through")
    elements = servermanager.Fetch(solve, idx=1)
    kind = elements.GetCellData().GetArray("ElementKind")
    check(kind is not None and elements.GetNumberOfCells() > 0, "the second port has the transport elements")
    names = [solver_prototype.GetOutputPortName(i) for i in range(solver_prototype.GetNumberOfOutputPorts())]
    check(names == ["Radiosity", "Transport Elements"], f"the output ports are named, got {names}")
    # Another Epsilon, as a user changes it in the panel: the input's geometry is prepared once.
    solve.Epsilon = 3e-4
    solve.UpdatePipeline()
    reused = servermanager.Fetch(solve).GetFieldData().GetArray("RadiositySolveSetupReused")
    check(reused is not None and reused.GetValue(0) == 1, "a solve with another Epsilon reuses the setup")
    solve.Epsilon = 1e-4
    solve.TransferMode = "Scalar"
    solve.UpdatePipeline()
    check(servermanager.Fetch(solve).GetCellData().GetArray("Radiosity") is not None, "the scalar mode runs")
    solve.Method = "Progressive"
    solve.MaximumShots = 20  # every face of the sphere emits: a full solve would shoot each several times
    solve.UpdatePipeline()
    shot = servermanager.Fetch(solve).GetFieldData().GetArray("RadiositySolveShots")
    check(shot is not None and shot.GetValue(0) == 20, "the Progressive method runs")
    solve.Method = "FaceCluster"

    # Vertex radiosity on the solved sphere: smooth (one material, no creases), about 2 everywhere.
    to_points = RadiosityToPoints(Input=solve)  # noqa: F821 (defined by LoadPlugin)
    check(list(to_points.Radiosity) == ["CELLS", "Radiosity"], f"Radiosity is selected, got {to_points.Radiosity}")
    check(to_points.Weighting == "Angle" and to_points.Gamma == "sRGB",
          f"Weighting Angle and Gamma sRGB by default, got {to_points.Weighting}, {to_points.Gamma}")
    solve.TransferMode = "Vector"
    to_points.UpdatePipeline()
    smooth = servermanager.Fetch(to_points)
    check(smooth.GetNumberOfCells() == lit.GetNumberOfCells(), "RadiosityToPoints keeps the triangles")
    point_radiosity = smooth.GetPointData().GetArray("Radiosity")
    colours = smooth.GetPointData().GetArray("RadiosityColor")
    check(point_radiosity is not None and point_radiosity.GetNumberOfComponents() == 3, "point array Radiosity")
    check(colours is not None and colours.GetDataTypeAsString() == "unsigned char" and colours.GetNumberOfComponents() == 3,
          "point array RadiosityColor, unsigned char RGB")
    if point_radiosity is not None:
        low, high = point_radiosity.GetRange(0)
        check(1.9 < low <= high < 2.1, f"the sphere's vertex radiosity is about 2, got {low} .. {high}")
    check(smooth.GetCellData().GetArray("Radiosity") is not None, "the cell arrays pass through")

if failures:
    print(f"{len(failures)} checks failed")
    sys.exit(1)
print("all checks passed")
