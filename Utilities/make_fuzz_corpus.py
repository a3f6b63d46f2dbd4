"""Writes the seed corpus of the hierarchy fuzz target (Testing/Fuzz): hierarchies that
vtkFaceClusterHierarchy builds on small meshes, in the byte layout of
Testing/Fuzz/HierarchyFuzzInput.h. Run once after a build; the output is committed.

    PYTHONPATH=build/python:Testing/Python /usr/bin/python3 Utilities/make_fuzz_corpus.py Testing/Data/HierarchyFuzz/corpus
"""
import os
import struct
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource

from fcr import vtkFaceClusterHierarchy

import meshes

ARRAYS = ("Topology", "FaceOrder", "Area", "NormalSum", "Centroid", "Box", "MergeCost")


def encode(mesh, cut):
    hierarchy = vtkFaceClusterHierarchy()
    hierarchy.SetInputData(mesh)
    hierarchy.Update()
    fd = hierarchy.GetOutput().GetFieldData()
    values = [vtk_to_numpy(fd.GetArray("FaceClusterHierarchy" + name)).ravel() for name in ARRAYS]
    faces, checksum = (int(v) for v in vtk_to_numpy(fd.GetArray("FaceClusterHierarchyMesh")).ravel())
    version = int(fd.GetArray("FaceClusterHierarchyVersion").GetValue(0))
    data = struct.pack("<qQQI", version, faces, checksum, cut)
    data += struct.pack("<7I", *(len(v) for v in values))
    for i, v in enumerate(values):
        data += np.ascontiguousarray(v, dtype="<i8" if i < 2 else "<f8").tobytes()
    return data


def source(algorithm):
    algorithm.Update()
    return algorithm.GetOutput()


def main(folder):
    os.makedirs(folder, exist_ok=True)
    two_pieces = meshes.grid(2)
    cube = source(vtkCubeSource())  # quads, triangulated by the filter; 6 separate faces
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(6)
    sphere.SetPhiResolution(4)
    seeds = {
        "one-triangle": (meshes.grid(1), 1),
        "grid-2": (meshes.grid(2), 3),
        "grid-3": (meshes.grid(3), 100),
        "cube-pieces": (cube, 2),
        "sphere-24": (source(sphere), 5),
    }
    polys = two_pieces.GetPolys()  # plus a loose triangle: a second tree
    points = two_pieces.GetPoints()
    first = points.GetNumberOfPoints()
    for p in ((2, 0, 0), (3, 0, 0), (2, 1, 0)):
        points.InsertNextPoint(p)
    polys.InsertNextCell(3, [first, first + 1, first + 2])
    seeds["two-trees"] = (two_pieces, 1)
    for name, (mesh, cut) in seeds.items():
        with open(os.path.join(folder, name), "wb") as f:
            f.write(encode(mesh, cut))


if __name__ == "__main__":
    main(sys.argv[1])
