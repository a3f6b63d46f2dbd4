"""vtkRadiosityReference in a VTK pipeline: the closed furnace within its standard errors, one to
one with vtkVectorRadiositySolve's output, polygons triangulated, determinism, progress and abort,
and bad input refused with a message naming the array and counting the faces."""
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkReverseSense
from vtkmodules.vtkFiltersSources import vtkCubeSource

import meshes
from fcr import metrics, vtkRadiosityReference
from pipelines import check_progress_rises, run, solve, update_aborting, with_hierarchy

RESULTS = ("Radiosity", "Irradiance", "RadiosityStandardError")


def reference(mesh, quiet=False, arrays=None, **properties):
    properties.setdefault("PathsPerFace", 64)
    return run(vtkRadiosityReference(), mesh, quiet, arrays, **properties)


def cell(data, name):
    return vtk_to_numpy(data.GetCellData().GetArray(name)).astype(np.float64)


class Reference(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sphere = meshes.lit_sphere(30)  # 840 triangles, rho 0.5, e 1: B = 2
        cls.faces = cls.sphere.GetNumberOfCells()
        cls.filter, cls.messages = reference(cls.sphere)
        cls.out = cls.filter.GetOutput()

    def test_furnace_within_its_standard_errors(self):
        self.assertEqual(self.messages.errors + self.messages.warnings, [])
        b, se = cell(self.out, "Radiosity"), cell(self.out, "RadiosityStandardError")
        self.assertEqual(b.shape, (self.faces, 3))
        self.assertEqual(se.shape, (self.faces, 3))
        self.assertTrue((se > 0).all())
        z = (b - 2.0) / se
        self.assertLess(abs(np.sqrt(np.mean(z ** 2)) - 1.0), 0.25, "errors are honest")
        self.assertLess(np.abs(b / 2.0 - 1.0).max(), 0.05)
        areas = meshes.cell_areas(self.sphere)
        mean = float((areas[:, None] * b).sum() / (3 * areas.sum()))
        mean_error = float(np.sqrt((areas[:, None] ** 2 * se ** 2).sum()) / (3 * areas.sum()))
        self.assertLess(abs(mean - 2.0), 3.0 * mean_error + 1e-12)
        np.testing.assert_allclose(cell(self.out, "Irradiance"), (b - 1.0) / 0.5, rtol=1e-12)

    def test_input_passes_through_with_statistics(self):
        self.assertEqual(self.out.GetNumberOfCells(), self.faces)
        for name in ("Reflectance", "Emission"):
            self.assertIsNotNone(self.out.GetCellData().GetArray(name), name)
        fd = self.out.GetFieldData()
        self.assertEqual(fd.GetArray("RadiosityReferencePaths").GetValue(0), 64 * self.faces)
        self.assertGreater(fd.GetArray("RadiosityReferenceRays").GetValue(0), 64 * self.faces)
        self.assertGreater(fd.GetArray("RadiosityReferenceSeconds").GetValue(0), 0.0)
        self.assertEqual(fd.GetArray("RadiosityReferencePathsPerFace").GetValue(0), 64)
        self.assertEqual(fd.GetArray("RadiosityReferenceSeed").GetValue(0), 1999)
        self.assertIsNone(self.out.GetCellData().GetArray("RadiosityBack"))

    def test_compares_one_to_one_with_the_solver(self):
        solver, messages = solve(with_hierarchy(self.sphere))
        solved = solver.GetOutput()
        # The solver's output as input: its results are replaced, the hierarchy passes through.
        again, _ = reference(solved)
        checked = again.GetOutput()
        self.assertIsNone(checked.GetFieldData().GetArray("RadiositySolveLinks"))
        self.assertIsNotNone(checked.GetFieldData().GetArray("FaceClusterHierarchyTopology"))
        errors = metrics.radiosity_errors(solved, checked)
        self.assertLess(errors.l1, 3.0 * errors.reference_noise_l1 + 0.005, errors)
        self.assertLess(errors.l2, 3.0 * errors.reference_noise_l2 + 0.005, errors)

    def test_same_seed_same_result_any_threads(self):
        one, _ = reference(self.sphere, PathsPerFace=16, NumberOfThreads=1)
        two, _ = reference(self.sphere, PathsPerFace=16, NumberOfThreads=2)
        other, _ = reference(self.sphere, PathsPerFace=16, Seed=5)
        a, b = cell(one.GetOutput(), "Radiosity"), cell(two.GetOutput(), "Radiosity")
        self.assertTrue(np.array_equal(a, b))
        self.assertFalse(np.array_equal(a, cell(other.GetOutput(), "Radiosity")))

    def test_polygons_are_triangulated_and_two_sided_adds_the_back(self):
        cube = vtkCubeSource()  # 6 quads, normals outward
        inward = vtkReverseSense()
        inward.SetInputConnection(cube.GetOutputPort())
        inward.ReverseCellsOn()
        inward.Update()
        box = vtkPolyData()
        box.ShallowCopy(inward.GetOutput())
        meshes.add_uniform_cell_array(box, "Reflectance", 0.5)
        meshes.add_uniform_cell_array(box, "Emission", 1.0)
        filter, messages = reference(box, TwoSided=True, PathsPerFace=256)
        out = filter.GetOutput()
        self.assertEqual(messages.errors, [])
        self.assertEqual(out.GetNumberOfCells(), 12)
        self.assertEqual(out.GetNumberOfPolys(), 12)
        b = cell(out, "Radiosity")
        self.assertLess(np.abs(b / 2.0 - 1.0).max(), 0.05, "a closed box is a furnace too")
        # Outside, each face's back sees nothing: B = e.
        np.testing.assert_allclose(cell(out, "RadiosityBack"), 1.0)
        np.testing.assert_allclose(cell(out, "IrradianceBack"), 0.0)
        self.assertEqual(cell(out, "RadiosityBackStandardError").shape, (12, 3))

    def test_progress_and_abort(self):
        filter = vtkRadiosityReference()
        filter.SetInputData(self.sphere)
        filter.SetPathsPerFace(8)
        check_progress_rises(self, filter)
        aborting = vtkRadiosityReference()
        aborting.SetInputData(self.sphere)
        messages = update_aborting(aborting)
        self.assertEqual(aborting.GetOutput().GetNumberOfCells(), 0)
        self.assertTrue(any("aborted" in w for w in messages.warnings), messages.warnings)


class BadInput(unittest.TestCase):
    def refused(self, mesh, *expected, **properties):
        filter, messages = reference(mesh, quiet=True, PathsPerFace=2, **properties)
        self.assertEqual(len(messages.errors), 1, messages.errors)
        for text in expected:
            self.assertIn(text, messages.errors[0])
        out = filter.GetOutput()
        self.assertEqual(out.GetNumberOfCells(), mesh.GetNumberOfCells())
        for name in RESULTS:
            self.assertIsNone(out.GetCellData().GetArray(name), name)
        return messages.errors[0]

    def test_missing_emission(self):
        mesh = meshes.inward_sphere(12)
        meshes.add_uniform_cell_array(mesh, "Reflectance", 0.5)
        self.refused(mesh, "no cell array 'Emission'")

    def test_reflectance_of_one(self):
        mesh = meshes.lit_sphere(12)
        mesh.GetCellData().GetArray("Reflectance").SetTuple3(3, 1.0, 0.5, 0.5)
        mesh.GetCellData().GetArray("Reflectance").SetTuple3(4, 0.5, float("nan"), 0.5)
        self.refused(mesh, "Reflectance must be below 1", f"2 of {mesh.GetNumberOfCells()} faces")

    def test_other_array_names(self):
        mesh = meshes.lit_sphere(12)
        mesh.GetCellData().GetArray("Emission").SetName("Glow")
        filter, messages = reference(mesh, arrays={1: "Glow"}, PathsPerFace=2)
        self.assertEqual(messages.errors, [])
        self.assertIsNotNone(filter.GetOutput().GetCellData().GetArray("Radiosity"))

    def test_no_emitter_and_empty_input(self):
        dark = meshes.lit_sphere(12, emission=0.0)
        filter, messages = reference(dark, quiet=True, PathsPerFace=2)
        self.assertTrue(any("No face emits" in w for w in messages.warnings), messages.warnings)
        self.assertEqual(float(np.abs(cell(filter.GetOutput(), "Radiosity")).max()), 0.0)
        empty, messages = reference(vtkPolyData(), quiet=True)
        self.assertTrue(any("no cells" in w for w in messages.warnings), messages.warnings)


if __name__ == "__main__":
    unittest.main()
