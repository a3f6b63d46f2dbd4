"""Converts the published Cornell box (../shared/data/cornell_box.json) to Data/cornell_box.vtp.

Run once by hand; the result is committed:
    /usr/bin/python3 Utilities/convert_cornell_box.py ../shared/data/cornell_box.json Data/cornell_box.vtp

Each quad becomes a grid of triangles with edges of about --edge millimetres (corners
interpolated bilinearly: some published quads are slightly out of plane). Cell data
Reflectance and Emission (3 components, float) come from the quad's material, and the
integer cell array QuadId names the published quad a face came from (the field array
QuadNames lists them). Faces point into the room for walls, ceiling and floor and out of the
blocks (the side they emit and reflect on); quads published the other way round are turned.
The light lies in the ceiling's plane in the published data; it is lowered by 0.5 mm so that it
is the one surface seen there.
"""
import argparse
import json
import math

from vtkmodules.vtkCommonCore import vtkFloatArray, vtkIntArray, vtkPoints, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

LIGHT_DROP_MM = 0.5


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def mean(points):
    return [sum(p[i] for p in points) / len(points) for i in range(3)]


def quad_normal(c):
    return cross(sub(c[2], c[0]), sub(c[3], c[1]))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("source")
    parser.add_argument("target")
    parser.add_argument("--edge", type=float, default=20.0, help="target triangle edge length in mm")
    args = parser.parse_args()
    with open(args.source) as f:
        data = json.load(f)

    quads = data["quads"]
    room_centre = mean([c for q in quads if not q["name"].startswith(("short", "tall")) for c in q["corners"]])
    block_centres = {
        block: mean([c for q in quads if q["name"].startswith(block) for c in q["corners"]]) for block in ("short", "tall")
    }

    points = vtkPoints()
    points.SetDataTypeToFloat()
    cells = vtkCellArray()
    reflectance = vtkFloatArray()
    reflectance.SetName("Reflectance")
    reflectance.SetNumberOfComponents(3)
    emission = vtkFloatArray()
    emission.SetName("Emission")
    emission.SetNumberOfComponents(3)
    quad_ids = vtkIntArray()
    quad_ids.SetName("QuadId")
    names = vtkStringArray()
    names.SetName("QuadNames")

    turned = []
    for quad_id, quad in enumerate(quads):
        corners = [list(c) for c in quad["corners"]]
        name = quad["name"]
        names.InsertNextValue(name)
        if name == "light":
            for c in corners:
                c[1] -= LIGHT_DROP_MM
        centre = mean(corners)
        normal = quad_normal(corners)
        if name == "light":
            outward = [0.0, -1.0, 0.0]
        elif name.startswith(("short", "tall")):
            outward = sub(centre, block_centres[name.split("_")[0]])
        else:
            outward = sub(room_centre, centre)
        if dot(normal, outward) < 0.0:
            corners.reverse()
            turned.append(name)
        material = data["materials"][quad["material"]]
        rho = material["reflectance"]
        emit = material.get("emission", [0.0, 0.0, 0.0])

        nu = max(1, round(math.dist(corners[0], corners[1]) / args.edge))
        nv = max(1, round(math.dist(corners[1], corners[2]) / args.edge))
        base = points.GetNumberOfPoints()
        for j in range(nv + 1):
            v = j / nv
            for i in range(nu + 1):
                u = i / nu
                p = [
                    (1 - u) * (1 - v) * corners[0][k] + u * (1 - v) * corners[1][k] + u * v * corners[2][k] + (1 - u) * v * corners[3][k]
                    for k in range(3)
                ]
                points.InsertNextPoint(p)
        for j in range(nv):
            for i in range(nu):
                a = base + j * (nu + 1) + i
                b, c, d = a + 1, a + nu + 2, a + nu + 1
                for tri in ((a, b, c), (a, c, d)):
                    cells.InsertNextCell(3, tri)
                    reflectance.InsertNextTuple3(*rho)
                    emission.InsertNextTuple3(*emit)
                    quad_ids.InsertNextValue(quad_id)

    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    mesh.GetCellData().AddArray(reflectance)
    mesh.GetCellData().AddArray(emission)
    mesh.GetCellData().AddArray(quad_ids)
    mesh.GetFieldData().AddArray(names)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(args.target)
    writer.SetInputData(mesh)
    writer.SetDataModeToBinary()
    writer.SetCompressorTypeToZLib()
    writer.Write()
    print(f"{args.target}: {mesh.GetNumberOfPoints()} points, {mesh.GetNumberOfCells()} triangles; turned: {', '.join(turned) or 'none'}")


if __name__ == "__main__":
    main()
