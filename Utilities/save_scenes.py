"""Saves small versions of the scenes of vtkRadiositySceneSource under Data/ for the tests.

Run by hand after a build (the results are committed; Testing/Python/TestSceneSource.py checks
that the source still makes them):
    PYTHONPATH=build/python /usr/bin/python3 Utilities/save_scenes.py Data
"""
import os
import sys

from fcr import files
from fcr.scenes import make_scene

# File name -> properties (the same table as SAVED in Testing/Python/TestSceneSource.py).
SCENES = {
    "museum_10k.vtp": dict(name="museum", faces=10_000),
    "furnace_sphere.vtp": dict(name="furnace-sphere", faces=10_000),
    "pebbles_300.vtp": dict(name="pebbles", faces=40_000, pebbles=300, seed=1),
}


def main(directory):
    for file, properties in SCENES.items():
        source = make_scene(**properties)
        source.Update()
        path = os.path.join(directory, file)
        files.write_mesh(source.GetOutput(), path)  # binary inline .vtp
        print(f"{path}: {source.GetOutput().GetNumberOfCells():,} faces, {os.path.getsize(path):,} bytes")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "Data")
