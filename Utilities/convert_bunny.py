"""Converts the Stanford bunny of the npm package `bunny` (positions and cells arrays) to Data/bunny.vtp.

Run once by hand; the result is committed:
    npm pack bunny && tar xzf bunny-*.tgz
    node -e 'const b=require("./package/index.js"); require("fs").writeFileSync("bunny.json", JSON.stringify(b))'
    /usr/bin/python3 Utilities/convert_bunny.py bunny.json Data/bunny.vtp
"""
import json
import sys

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def main(source, target):
    with open(source) as f:
        data = json.load(f)
    points = vtkPoints()
    points.SetDataTypeToFloat()
    for p in data["positions"]:
        points.InsertNextPoint(p)
    cells = vtkCellArray()
    for c in data["cells"]:
        cells.InsertNextCell(len(c), c)
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(target)
    writer.SetInputData(mesh)
    writer.SetDataModeToBinary()
    writer.SetCompressorTypeToZLib()
    writer.Write()
    print(f"{target}: {mesh.GetNumberOfPoints()} points, {mesh.GetNumberOfCells()} triangles")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
