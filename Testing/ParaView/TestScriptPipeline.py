"""The three-filter pipeline as a user writes it in pvpython: each filter created on the previous
one before anything has been computed, so ParaView cannot fill the array selections from data.
The filters must still pick their default arrays and light the Cornell box.

    pvbatch TestScriptPipeline.py PLUGIN CORNELL_BOX.vtp
"""
import sys

from paraview.simple import *

plugin, scene = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

clusters = FaceClusterHierarchy(Input=XMLPolyDataReader(FileName=[scene]))
lit = VectorRadiositySolve(Input=clusters)
smooth = RadiosityToPoints(Input=lit)
smooth.UpdatePipeline()

faces = lit.GetDataInformation().GetNumberOfCells()
assert faces == 9470, f"the solve's output has {faces} cells"
radiosity = lit.CellData["Radiosity"].GetRange(0)
assert radiosity[1] > 30.0, f"no light: red radiosity range {radiosity}"
points = smooth.GetDataInformation().GetNumberOfPoints()
assert points >= 5230, f"{points} points"
assert "RadiosityColor" in smooth.PointData.keys(), list(smooth.PointData.keys())
print(f"script pipeline: {faces} faces, radiosity up to {radiosity[1]:.1f}, {points} smoothed points")
