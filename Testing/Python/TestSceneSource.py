"""vtkRadiositySceneSource: arrays and ranges of every scene, face counts near the target, the
Cornell box equal to Data/cornell_box.vtp, pebbles deterministic for a seed, the saved scenes
under Data/ as the source makes them, and the furnace sphere solved to its closed form."""
import os
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from fcr.scenes import make_scene

import meshes
import pipelines

DATA = os.path.join(os.environ.get("FCR_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..")), "Data")
# The saved scenes under Data/ (Utilities/save_scenes.py) and the properties they were made with.
SAVED = {
    "museum_10k.vtp": dict(name="museum", faces=10_000),
    "furnace_sphere.vtp": dict(name="furnace-sphere", faces=10_000),
    "pebbles_300.vtp": dict(name="pebbles", faces=40_000, pebbles=300, seed=1),
}
# Face counts within this fraction of TargetFaceCount (the measured misses are far smaller,
# see Documentation/scenes.md; the furnace sphere's 12 n^2 steps decide it at 10k).
COUNT_TOLERANCE = 0.05


def cells(mesh, name):
    return vtk_to_numpy(mesh.GetCellData().GetArray(name))


class SceneSource(unittest.TestCase):
    def check_scene(self, mesh, ids="PartId", names="PartNames"):
        """Triangles only, Reflectance and Emission float RGB per face in range, at least one emitter."""
        faces = mesh.GetNumberOfCells()
        self.assertGreater(faces, 0)
        self.assertEqual(mesh.GetPolys().GetNumberOfCells(), faces)
        self.assertEqual(mesh.GetPolys().IsHomogeneous(), 3)
        for name in ("Reflectance", "Emission"):
            array = mesh.GetCellData().GetArray(name)
            self.assertIsNotNone(array, name)
            self.assertEqual(array.GetNumberOfComponents(), 3)
            self.assertEqual(array.GetNumberOfTuples(), faces)
            self.assertEqual(array.GetDataTypeAsString(), "float")
        rho, emission = cells(mesh, "Reflectance"), cells(mesh, "Emission")
        self.assertTrue(((rho >= 0) & (rho < 1)).all())
        self.assertTrue((emission >= 0).all())
        self.assertGreater(int((emission.max(axis=1) > 0).sum()), 0)
        self.assertTrue(np.isfinite(vtk_to_numpy(mesh.GetPoints().GetData())).all())
        part = cells(mesh, ids)
        self.assertEqual(part.min(), 0)
        self.assertEqual(part.max() + 1, mesh.GetFieldData().GetAbstractArray(names).GetNumberOfValues())
        self.assertGreater(meshes.cell_areas(mesh).min(), 0.0)

    def test_cornell_box_is_the_published_data_file(self):
        mesh = make_scene("cornell-box")
        mesh.Update()
        made = mesh.GetOutput()
        self.check_scene(made, "QuadId", "QuadNames")
        saved = meshes.read_vtp(os.path.join(DATA, "cornell_box.vtp"))
        self.assertEqual(made.GetNumberOfCells(), saved.GetNumberOfCells())
        self.assertEqual(made.GetNumberOfPoints(), saved.GetNumberOfPoints())
        # Float points rounded from the same doubles: equal, not just close.
        self.assertTrue((vtk_to_numpy(made.GetPoints().GetData()) == vtk_to_numpy(saved.GetPoints().GetData())).all())
        self.assertTrue((vtk_to_numpy(made.GetPolys().GetConnectivityArray()) ==
                         vtk_to_numpy(saved.GetPolys().GetConnectivityArray())).all())
        for name in ("Reflectance", "Emission", "QuadId"):
            self.assertTrue((cells(made, name) == cells(saved, name)).all(), name)
        names = [made.GetCellData().GetArrayName(i) for i in range(made.GetCellData().GetNumberOfArrays())]
        self.assertEqual(sorted(names), ["Emission", "QuadId", "Reflectance"])
        made_names, saved_names = (m.GetFieldData().GetAbstractArray("QuadNames") for m in (made, saved))
        self.assertEqual([made_names.GetValue(i) for i in range(made_names.GetNumberOfValues())],
                         [saved_names.GetValue(i) for i in range(saved_names.GetNumberOfValues())])

    def test_counts_near_the_target(self):
        for name, target, extra in (("museum", 10_000, {}), ("museum", 100_000, {}), ("furnace-sphere", 10_000, {}),
                                    ("furnace-sphere", 200_000, {}), ("pebbles", 20_000, {"pebbles": 100}),
                                    ("pebbles", 100_000, {"pebbles": 2000})):
            source = make_scene(name, faces=target, **extra)
            source.Update()
            mesh = source.GetOutput()
            self.check_scene(mesh)
            self.assertLess(abs(mesh.GetNumberOfCells() / target - 1.0), COUNT_TOLERANCE,
                            (name, target, mesh.GetNumberOfCells()))

    def test_museum_keeps_its_layout(self):
        bounds = []
        for target in (10_000, 40_000):
            source = make_scene("museum", faces=target)
            source.Update()
            mesh = source.GetOutput()
            bounds.append(np.array(mesh.GetBounds()))
            names = mesh.GetFieldData().GetAbstractArray("PartNames")
            self.assertEqual({names.GetValue(i) for i in range(names.GetNumberOfValues())},
                             {"back wall", "front wall", "red wall", "blue wall", "ceiling", "skylight", "lamps", "podium",
                              "marble bunny", "bronze bunny", "floor"})
        self.assertTrue(np.allclose(bounds[0], bounds[1], atol=0.02), bounds)

    def test_museum_parts_made_by_vtk_face_outwards(self):
        """The podium (flying edges) and the bunnies (subdivided or decimated) point outwards."""
        for target in (10_000, 100_000):
            source = make_scene("museum", faces=target)
            source.Update()
            mesh = source.GetOutput()
            points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
            triangles = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
            a, b, c = (points[triangles[:, k]] for k in range(3))
            normals, centres = np.cross(b - a, c - a), (a + b + c) / 3.0
            part = cells(mesh, "PartId")
            names = mesh.GetFieldData().GetAbstractArray("PartNames")
            ids = {names.GetValue(i): i for i in range(names.GetNumberOfValues())}
            for bunny in ("marble bunny", "bronze bunny"):
                chosen = part == ids[bunny]
                volume = np.einsum("ij,ij->i", a[chosen], np.cross(b[chosen], c[chosen])).sum() / 6.0
                self.assertGreater(volume, 0.0, (target, bunny))  # a closed surface: out means positive
            podium = part == ids["podium"]
            top = podium & (centres[:, 1] > 0.9)
            self.assertGreater(int(top.sum()), 0)
            self.assertTrue((normals[top][:, 1] > 0).mean() > 0.95, target)
            side = podium & (centres[:, 1] < 0.4) & (centres[:, 1] > 0.1)
            outward = np.einsum("ij,ij->i", normals[side][:, [0, 2]], centres[side][:, [0, 2]] - [6.0, 4.6])
            self.assertTrue((outward > 0).mean() > 0.95, target)

    def test_pebbles_are_deterministic_for_a_seed(self):
        def points(seed):
            source = make_scene("pebbles", faces=20_000, pebbles=150, seed=seed)
            source.Update()
            return vtk_to_numpy(source.GetOutput().GetPoints().GetData()).copy()

        first, again, other = points(5), points(5), points(6)
        self.assertTrue((first == again).all())
        self.assertEqual(first.shape, other.shape)
        self.assertFalse((first == other).all())

    def test_progress_rises(self):
        pipelines.check_progress_rises(self, make_scene("museum", faces=10_000))

    def test_saved_scenes_are_what_the_source_makes(self):
        for file, properties in SAVED.items():
            saved = meshes.read_vtp(os.path.join(DATA, file))
            self.assertLess(os.path.getsize(os.path.join(DATA, file)), 2_000_000, file)
            self.check_scene(saved)
            source = make_scene(**properties)
            source.Update()
            made = source.GetOutput()
            self.assertEqual(saved.GetNumberOfCells(), made.GetNumberOfCells(), file)
            self.assertTrue((vtk_to_numpy(saved.GetPoints().GetData()) == vtk_to_numpy(made.GetPoints().GetData())).all(), file)
            for name in ("Reflectance", "Emission", "PartId"):
                self.assertTrue((cells(saved, name) == cells(made, name)).all(), (file, name))


class SceneCommand(unittest.TestCase):
    def test_scene_command_writes_the_scene(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "pebbles.vtp")
            run = subprocess.run([sys.executable, "-m", "fcr", "scene", "pebbles", "-o", out, "--faces", "20000",
                                  "--pebbles", "150", "--seed", "5", "-q"], capture_output=True, text=True, timeout=120)
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertRegex(run.stdout, r"^pebbles: 19,9\d\d faces, [\d,]+ points, [\d.]+ s -> ")
            made = meshes.read_vtp(out)
            source = make_scene("pebbles", faces=20_000, pebbles=150, seed=5)
            source.Update()
            self.assertTrue((vtk_to_numpy(made.GetPoints().GetData()) ==
                             vtk_to_numpy(source.GetOutput().GetPoints().GetData())).all())
            bad = subprocess.run([sys.executable, "-m", "fcr", "scene", "pebbles", "-o", out, "--pebbles", "0"],
                                 capture_output=True, text=True, timeout=120)
            self.assertEqual(bad.returncode, 2)
            self.assertIn("pebbles must be between 1 and 100,000, not 0", bad.stderr)
            unknown = subprocess.run([sys.executable, "-m", "fcr", "scene", "teapot", "-o", out],
                                     capture_output=True, text=True, timeout=120)
            self.assertEqual(unknown.returncode, 2)
            self.assertIn("invalid choice: 'teapot'", unknown.stderr)


# The furnace sphere solved by the pipeline at the default Epsilon: B = e / (1 - rho) on every face.
# Measured at 10,092 faces, rho 0.5 (Documentation/scenes.md): area mean +0.23%, 99th percentile of
# the per-face error 1.9%, worst face 4.3%, solve 0.5 s. A solve without interreflection would be
# 50% low; the thresholds leave about twice the measured error.
FURNACE_MEAN_TOLERANCE = 0.005
FURNACE_P99_TOLERANCE = 0.03
FURNACE_WORST_TOLERANCE = 0.06


class FurnaceSolve(unittest.TestCase):
    def test_solved_furnace_sphere_has_the_closed_form(self):
        rho, emission = 0.5, 2.0
        source = make_scene("furnace-sphere", faces=10_000, reflectance=rho, emission=emission)
        source.Update()
        mesh = pipelines.with_hierarchy(source.GetOutput())
        start = time.monotonic()
        solver, messages = pipelines.solve(mesh)
        seconds = time.monotonic() - start
        self.assertEqual(messages.errors, [])
        radiosity = cells(solver.GetOutput(), "Radiosity")
        exact = emission / (1.0 - rho)
        areas = meshes.cell_areas(mesh)
        mean = (radiosity * areas[:, None]).sum(axis=0) / areas.sum()
        error = np.abs(radiosity / exact - 1.0)
        print(f"furnace sphere, {mesh.GetNumberOfCells()} faces, rho {rho}: mean {mean} against {exact:.6g}, "
              f"99th percentile {np.percentile(error, 99):.3%}, worst face {error.max():.3%}, solve {seconds:.2f} s")
        self.assertLess(np.abs(mean / exact - 1.0).max(), FURNACE_MEAN_TOLERANCE)
        self.assertLess(np.percentile(error, 99), FURNACE_P99_TOLERANCE)
        self.assertLess(error.max(), FURNACE_WORST_TOLERANCE)


if __name__ == "__main__":
    unittest.main()
