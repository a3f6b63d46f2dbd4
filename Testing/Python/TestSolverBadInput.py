"""Bad input to vtkVectorRadiositySolve: a clear error or warning naming the array and counting
the faces, never a crash, and the input's arrays still on the output."""
import math
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPolyData

import meshes
from pipelines import solve, with_hierarchy

RESULTS = ("Radiosity", "Irradiance", "RadiosityBack", "IrradianceBack")


def copy(mesh):
    result = vtkPolyData()
    result.DeepCopy(mesh)
    return result


class BadInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sphere = with_hierarchy(meshes.lit_sphere(30))  # 840 triangles
        cls.faces = cls.sphere.GetNumberOfCells()

    def refused(self, mesh, *expected, **properties):
        """Runs the solver, checks for exactly one error holding every expected text and that the
        input passes through without results; returns the error."""
        before = meshes.snapshot(mesh)
        solver, messages = solve(mesh, quiet=True, **properties)
        self.assertEqual(meshes.differences(before, mesh), [], "the solver changed its input")
        # Everything passes through but the results and statistics of an earlier solve.
        fd = mesh.GetFieldData()
        stale = [fd.GetAbstractArray(i).GetName() for i in range(fd.GetNumberOfArrays())]
        stale = RESULTS + tuple(name for name in stale if name.startswith(("RadiositySolve", "SubFace")))
        self.assertEqual(meshes.differences(mesh, solver.GetOutput(), ignore=stale), [], "the input did not pass through")
        self.assertEqual(len(messages.errors), 1, messages.errors)
        for text in expected:
            self.assertIn(text, messages.errors[0])
        out = solver.GetOutput()
        self.assertEqual(out.GetNumberOfCells(), mesh.GetNumberOfCells())
        for i in range(mesh.GetCellData().GetNumberOfArrays()):
            name = mesh.GetCellData().GetArrayName(i)
            if name not in RESULTS:
                self.assertIsNotNone(out.GetCellData().GetArray(name), name)
        for name in RESULTS:
            self.assertIsNone(out.GetCellData().GetArray(name), name)
        self.assertIsNone(out.GetFieldData().GetArray("RadiositySolveLinks"))
        self.assertEqual(solver.GetOutput(1).GetNumberOfCells(), 0)
        return messages.errors[0]

    def test_missing_hierarchy(self):
        self.refused(meshes.lit_sphere(30), "no face cluster hierarchy", "apply FaceClusterHierarchy")

    def test_hierarchy_of_an_edited_mesh(self):
        edited = copy(self.sphere)
        x, y, z = edited.GetPoint(7)
        edited.GetPoints().SetPoint(7, x * 1.01, y, z)
        self.refused(edited, "does not fit", "changed since the hierarchy was built", "Apply FaceClusterHierarchy")

    def test_hierarchy_of_another_mesh(self):
        other = meshes.grid(4)
        meshes.add_uniform_cell_array(other, "Reflectance", 0.5)
        meshes.add_uniform_cell_array(other, "Emission", 1.0)
        fd = self.sphere.GetFieldData()
        for i in range(fd.GetNumberOfArrays()):
            other.GetFieldData().AddArray(fd.GetAbstractArray(i))
        self.refused(other, f"built for {self.faces} faces but the mesh has 32", "Apply FaceClusterHierarchy")

    def test_missing_reflectance(self):
        mesh = copy(self.sphere)
        mesh.GetCellData().RemoveArray("Reflectance")
        self.refused(mesh, "no cell array 'Reflectance'")

    def test_one_array_as_reflectance_and_emission_is_refused(self):
        self.refused(self.sphere, "'Reflectance' is selected as both reflectance and emission", arrays={1: "Reflectance"})

    def test_missing_selected_array_is_named(self):
        self.refused(self.sphere, "no cell array 'albedo'", arrays={0: "albedo"})
        self.refused(self.sphere, "no cell array 'lamps'", arrays={1: "lamps"})

    def test_point_array_is_not_a_cell_array(self):
        mesh = copy(self.sphere)
        mesh.GetCellData().RemoveArray("Emission")
        meshes.add_uniform_cell_array(mesh, "Ignored", 0.0)  # keep cell data non-trivial
        point_emission = meshes.add_cell_array(vtkPolyData(), "Emission", 3)
        for p in range(mesh.GetNumberOfPoints()):
            point_emission.InsertNextTuple3(1.0, 1.0, 1.0)
        mesh.GetPointData().AddArray(point_emission)
        self.refused(mesh, "no cell array 'Emission'")

    def test_wrong_component_count(self):
        mesh = copy(self.sphere)
        meshes.add_uniform_cell_array(mesh, "Reflectance", 0.5, components=2)
        self.refused(mesh, "'Reflectance'", "has 2 components", "3 (red, green, blue) or 1 (grey)")

    def test_short_array(self):
        mesh = copy(self.sphere)
        mesh.GetCellData().GetArray("Emission").SetNumberOfTuples(10)
        self.refused(mesh, "'Emission'", f"has 10 values for {self.faces} faces")

    def test_reflectance_of_one_is_refused_with_a_count(self):
        mesh = copy(self.sphere)
        rho = mesh.GetCellData().GetArray("Reflectance")
        for f in (3, 40, 41):
            rho.SetComponent(f, 1, 1.0)
        rho.SetComponent(500, 0, 1.5)
        error = self.refused(mesh, "Reflectance must be below 1", f"4 of {self.faces} faces", "'Reflectance'")
        self.assertIn("outside [0, 1) or NaN", error)

    def test_nan_and_negative_reflectance(self):
        mesh = copy(self.sphere)
        rho = mesh.GetCellData().GetArray("Reflectance")
        rho.SetComponent(0, 2, math.nan)
        rho.SetComponent(1, 0, -0.1)
        self.refused(mesh, "Reflectance must be below 1", f"2 of {self.faces} faces")

    def test_infinite_reflectance(self):
        mesh = copy(self.sphere)
        mesh.GetCellData().GetArray("Reflectance").SetComponent(7, 1, math.inf)
        self.refused(mesh, "Reflectance must be below 1", f"1 of {self.faces} faces")

    def test_nan_or_infinite_coordinates(self):
        mesh = copy(self.sphere)
        mesh.GetPoints().SetPoint(3, math.nan, 0.0, 0.0)
        mesh.GetPoints().SetPoint(4, 0.0, 0.0, -math.inf)
        points = mesh.GetNumberOfPoints()
        self.refused(mesh, "The input cannot be solved", f"2 of {points} points have NaN or infinite coordinates")

    def test_degenerate_and_duplicate_faces_solve_to_finite_values(self):
        # The furnace sphere (B = 2 everywhere) with a face repeated and a face of zero area
        # added: the hierarchy warns about both, the solver takes them and stays finite.
        mesh = meshes.inward_sphere(30)
        polys = mesh.GetPolys()
        ids = mesh.GetCell(100).GetPointIds()
        polys.InsertNextCell(3, [ids.GetId(0), ids.GetId(1), ids.GetId(2)])
        polys.InsertNextCell(3, [ids.GetId(0), ids.GetId(0), ids.GetId(1)])
        meshes.add_uniform_cell_array(mesh, "Reflectance", 0.5)
        meshes.add_uniform_cell_array(mesh, "Emission", 1.0)
        from pipelines import run as run_filter
        from fcr import vtkFaceClusterHierarchy
        hierarchy, warned = run_filter(vtkFaceClusterHierarchy(), mesh)
        self.assertIn("1 of 842 faces have zero area", " ".join(warned.warnings))
        self.assertIn("1 faces repeat the vertices of another face", " ".join(warned.warnings))
        solver, messages = solve(hierarchy.GetOutput())
        self.assertEqual(messages.errors, [])
        radiosity = vtk_to_numpy(solver.GetOutput().GetCellData().GetArray("Radiosity"))
        self.assertTrue(np.isfinite(radiosity).all())
        # Away from the doubled face the furnace answer holds.
        self.assertLess(np.abs(np.median(radiosity[:840], axis=0) - 2.0).max(), 0.02)

    def test_negative_nan_or_infinite_emission(self):
        mesh = copy(self.sphere)
        emission = mesh.GetCellData().GetArray("Emission")
        emission.SetComponent(10, 0, -1.0)
        emission.SetComponent(11, 1, math.nan)
        emission.SetComponent(12, 2, math.inf)
        error = self.refused(mesh, "Emission must be finite and at least 0", f"3 of {self.faces} faces", "'Emission'")
        self.assertIn("negative, NaN or infinite", error)

    def test_refused_resolve_drops_the_old_results(self):
        solved, _ = solve(self.sphere)
        mesh = copy(solved.GetOutput())
        mesh.GetCellData().GetArray("Reflectance").SetComponent(0, 0, 1.0)
        self.refused(mesh, "Reflectance must be below 1")  # and no stale Radiosity on the output

    def test_grey_reflectance_is_checked_too(self):
        mesh = copy(self.sphere)
        rho = meshes.add_uniform_cell_array(mesh, "Reflectance", 0.5, components=1)
        rho.SetValue(9, 1.0)
        self.refused(mesh, "Reflectance must be below 1", f"1 of {self.faces} faces")

    def test_no_emitter_warns_and_gives_zero(self):
        mesh = copy(self.sphere)
        meshes.add_uniform_cell_array(mesh, "Emission", 0.0)
        solver, messages = solve(mesh)
        self.assertEqual(messages.errors, [])
        self.assertEqual(len(messages.warnings), 1)
        self.assertIn("no face emits; radiosity is zero", messages.warnings[0].lower())
        out = solver.GetOutput()
        self.assertTrue((vtk_to_numpy(out.GetCellData().GetArray("Radiosity")) == 0.0).all())
        self.assertTrue((vtk_to_numpy(out.GetCellData().GetArray("Irradiance")) == 0.0).all())
        self.assertIsNotNone(out.GetCellData().GetArray("Reflectance"))
        self.assertEqual(out.GetFieldData().GetArray("RadiositySolveEnergyResidual").GetValue(0), 0.0)
        self.assertGreater(solver.GetOutput(1).GetNumberOfCells(), 0)
        # Two-sided too (the root then stands for both sides, and is never opened).
        solver, messages = solve(mesh, TwoSided=True)
        self.assertEqual(messages.errors, [])
        self.assertTrue((vtk_to_numpy(solver.GetOutput().GetCellData().GetArray("RadiosityBack")) == 0.0).all())
        self.assertGreater(solver.GetOutput(1).GetNumberOfCells(), 0)

    def test_empty_input_warns(self):
        solver, messages = solve(vtkPolyData())
        self.assertEqual(messages.errors, [])
        self.assertEqual(len(messages.warnings), 1)
        self.assertIn("no cells", messages.warnings[0])
        self.assertEqual(solver.GetOutput().GetNumberOfCells(), 0)

    def test_a_loose_single_face(self):
        # One triangle: the whole scene is one face element; nothing to exchange.
        mesh = meshes.grid(1)
        mesh.GetPolys().Initialize()
        mesh.GetPolys().InsertNextCell(3, [0, 1, 2])
        meshes.add_uniform_cell_array(mesh, "Reflectance", 0.5)
        meshes.add_uniform_cell_array(mesh, "Emission", 2.0)
        solver, messages = solve(with_hierarchy(mesh))
        self.assertEqual(messages.errors, [])
        radiosity = vtk_to_numpy(solver.GetOutput().GetCellData().GetArray("Radiosity"))
        self.assertTrue(np.allclose(radiosity, 2.0))
        self.assertEqual(solver.GetOutput(1).GetNumberOfCells(), 1)


if __name__ == "__main__":
    unittest.main()
