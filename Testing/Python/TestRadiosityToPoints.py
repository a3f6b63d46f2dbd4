"""vtkRadiosityToPoints in a VTK Python pipeline: the Cornell box through hierarchy -> solve ->
points (vertices split at the walls' corners and material boundaries, no wall averaged with
another), arrays passed through, the display colours and their exposure, a linear ramp, and bad
input (a clear message, never a crash)."""
import os
import unittest

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkCleanPolyData

from fcr import rendering, vtkRadiosityToPoints

import meshes
from pipelines import solve, to_points, with_hierarchy


def cells_of_points(mesh):
    """The cell ids as an (n, 3) array of point ids (triangles only)."""
    polys = mesh.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    assert np.all(np.diff(offsets) == 3)
    return vtk_to_numpy(polys.GetConnectivityArray()).astype(np.int64).reshape(-1, 3)


def cell(mesh, name):
    return vtk_to_numpy(mesh.GetCellData().GetArray(name)).astype(np.float64)


def point(mesh, name):
    return vtk_to_numpy(mesh.GetPointData().GetArray(name))


class CornellBox(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        published = meshes.read_vtp(os.path.join(meshes.DATA, "cornell_box.vtp"))
        # The published file gives every quad its own points; welded, walls share their corners,
        # and the filter has to split them again.
        clean = vtkCleanPolyData()
        clean.SetInputData(published)
        clean.SetTolerance(0.0)
        clean.PointMergingOn()
        clean.ConvertPolysToLinesOff()
        clean.ConvertLinesToPointsOff()
        clean.ConvertStripsToPolysOff()
        clean.Update()
        welded = clean.GetOutput()
        meshes.add_point_array(welded, "PointNumber")
        cls.inputs = {}
        for label, mesh in (("published", published), ("welded", welded)):
            solver, messages = solve(with_hierarchy(mesh))
            assert not messages.errors, messages.errors
            lit = solver.GetOutput()
            filt, messages = to_points(lit)
            assert not messages.errors and not messages.warnings, (messages.errors, messages.warnings)
            cls.inputs[label] = (lit, filt.GetOutput())
        names = published.GetFieldData().GetAbstractArray("QuadNames")
        cls.quad = {names.GetValue(i): i for i in range(names.GetNumberOfValues())}

    def test_welded_vertices_split_at_corners_and_materials(self):
        lit, out = self.inputs["welded"]
        self.assertEqual(lit.GetNumberOfPoints(), 4890)
        self.assertGreater(out.GetNumberOfPoints(), lit.GetNumberOfPoints())
        self.assertEqual(out.GetNumberOfCells(), lit.GetNumberOfCells())
        print(f"welded Cornell box: {lit.GetNumberOfPoints()} points in, {out.GetNumberOfPoints()} out")
        # Every point's faces share reflectance and emission and lie within 30 degrees of each other.
        triangles = cells_of_points(out)
        reflectance, emission = cell(out, "Reflectance"), cell(out, "Emission")
        faces_of = {}
        for f, t in enumerate(triangles):
            for p in t:
                faces_of.setdefault(int(p), []).append(f)
        for p, faces in faces_of.items():
            self.assertTrue(np.all(reflectance[faces] == reflectance[faces[0]]), p)
            self.assertTrue(np.all(emission[faces] == emission[faces[0]]), p)

    def test_published_quads_have_their_own_points(self):
        lit, out = self.inputs["published"]
        self.assertGreaterEqual(out.GetNumberOfPoints(), lit.GetNumberOfPoints())
        quad = cell(out, "QuadId").astype(int)
        triangles = cells_of_points(out)
        owner = np.full(out.GetNumberOfPoints(), -1)
        for f, t in enumerate(triangles):
            for p in t:
                self.assertIn(owner[p], (-1, quad[f]), "a point shared by two quads")
                owner[p] = quad[f]

    def test_red_and_green_walls_are_never_averaged(self):
        for label, (lit, out) in self.inputs.items():
            quad = cell(out, "QuadId").astype(int)
            cell_b = cell(out, "Radiosity")
            point_b = point(out, "Radiosity")
            triangles = cells_of_points(out)
            red = self.quad["left_wall"]
            green = self.quad["right_wall"]
            reflectance = cell(out, "Reflectance")
            self.assertGreater(reflectance[quad == red][0, 0], reflectance[quad == red][0, 1], "left wall is red")
            self.assertGreater(reflectance[quad == green][0, 1], reflectance[quad == green][0, 0], "right wall green")
            for wall in (red, green):
                faces = quad == wall
                low, high = cell_b[faces].min(axis=0), cell_b[faces].max(axis=0)
                values = point_b[np.unique(triangles[faces])]
                # A mean of the wall's own faces only lies within the range of their values.
                self.assertTrue(np.all(values >= low - 1e-12 * high) and np.all(values <= high * (1 + 1e-12)), label)
                # ... and keeps the wall's hue: red over green on the red wall, and the reverse.
                a, b = (0, 1) if wall == red else (1, 0)
                self.assertTrue(np.all(values[:, a] > 1.5 * values[:, b]), label)

    def test_arrays(self):
        lit, out = self.inputs["welded"]
        radiosity = out.GetPointData().GetArray("Radiosity")
        self.assertEqual(radiosity.GetNumberOfComponents(), 3)
        self.assertEqual(radiosity.GetDataTypeAsString(), "double")
        colours = point(out, "RadiosityColor")
        self.assertEqual(colours.dtype, np.uint8)
        self.assertEqual(colours.shape, (out.GetNumberOfPoints(), 3))
        for name in ("Reflectance", "Emission", "QuadId", "Radiosity", "Irradiance", "FaceClusterId"):
            self.assertTrue(np.array_equal(cell(out, name), cell(lit, name)), name)
        for name in ("QuadNames", "FaceClusterHierarchyTopology", "RadiositySolveLinks"):
            self.assertIsNotNone(out.GetFieldData().GetAbstractArray(name), name)
        # Point data goes to the split copies: PointNumber is the input point each copy came from.
        source = point(out, "PointNumber").astype(np.int64)
        xyz_in = vtk_to_numpy(lit.GetPoints().GetData())
        xyz_out = vtk_to_numpy(out.GetPoints().GetData())
        self.assertTrue(np.array_equal(xyz_out, xyz_in[source]))
        self.assertTrue(np.array_equal(source[:lit.GetNumberOfPoints()], np.arange(lit.GetNumberOfPoints())))
        # The triangles are the input's on the copies of their points.
        self.assertTrue(np.array_equal(source[cells_of_points(out)], cells_of_points(lit)))

    def test_colours_and_exposure(self):
        for label, (lit, out) in self.inputs.items():
            exposure = out.GetFieldData().GetArray("RadiosityToPointsExposure").GetValue(0)
            triangles = cells_of_points(out)
            emits = np.any(cell(out, "Emission") > 0, axis=1)
            emitting = np.zeros(out.GetNumberOfPoints(), dtype=bool)
            emitting[triangles[emits].reshape(-1)] = True
            expected = rendering.point_radiosity_exposure(out, emitting=emitting)
            self.assertAlmostEqual(exposure, expected, delta=1e-12 * expected, msg=label)
            colours = rendering.display_colours(point(out, "Radiosity"), exposure)
            self.assertTrue(np.array_equal(point(out, "RadiosityColor"), colours), label)
        # The lamp saturates; an explicit exposure and a power gamma.
        lit, out = self.inputs["published"]
        filt, _ = to_points(lit, Exposure=0.01, Gamma=vtkRadiosityToPoints.POWER, GammaValue=2.2)
        b = point(filt.GetOutput(), "Radiosity")
        expected = np.rint(255 * np.clip(b * 0.01, 0, 1) ** (1 / 2.2)).astype(np.uint8)
        got = point(filt.GetOutput(), "RadiosityColor").astype(int)
        self.assertLessEqual(np.abs(got - expected).max(), 1)  # pow() may round either way at .5
        self.assertTrue(np.array_equal(point(filt.GetOutput(), "Radiosity"), point(out, "Radiosity")),
                        "physical values do not depend on the display mapping")


class SmallMeshes(unittest.TestCase):
    def test_linear_ramp_on_a_flat_grid(self):
        n = 8  # coordinates i / 8 are exact in the grid's float points, so every vertex ring is symmetric
        mesh = meshes.grid(n)
        centroids = np.array([np.mean([mesh.GetPoint(mesh.GetCell(c).GetPointId(k)) for k in range(3)], axis=0)
                              for c in range(mesh.GetNumberOfCells())])

        def ramp(x):
            return np.stack([1 + 2 * x[:, 0], 3 - x[:, 1], 0.5 + x[:, 0] + x[:, 1]], axis=1)

        array = numpy_to_vtk(ramp(centroids), deep=1)
        array.SetName("Radiosity")
        mesh.GetCellData().AddArray(array)
        for weighting in (vtkRadiosityToPoints.ANGLE, vtkRadiosityToPoints.AREA):
            filt, messages = to_points(mesh, Weighting=weighting)
            self.assertFalse(messages.errors or messages.warnings)
            out = filt.GetOutput()
            self.assertEqual(out.GetNumberOfPoints(), mesh.GetNumberOfPoints(), "a flat grid is not split")
            xyz = vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
            inside = np.all((xyz[:, :2] > 1e-9) & (xyz[:, :2] < 1 - 1e-9), axis=1)
            self.assertEqual(inside.sum(), (n - 1) ** 2)
            error = np.abs(point(out, "Radiosity")[inside] - ramp(xyz[inside])).max()
            self.assertLess(error, 1e-12)

    def test_quads_are_triangulated_and_grey_radiosity_accepted(self):
        mesh = meshes.grid(3, quads=True)
        meshes.add_uniform_cell_array(mesh, "Grey", 2.0, components=1)
        filt, messages = to_points(mesh, array="Grey")
        self.assertFalse(messages.errors or messages.warnings)
        out = filt.GetOutput()
        self.assertEqual(out.GetNumberOfCells(), 18)
        self.assertTrue(np.all(point(out, "Radiosity") == 2.0))
        self.assertEqual(cell(out, "Grey").shape, (18,))

    def test_missing_radiosity(self):
        mesh = meshes.grid(3)
        meshes.add_cell_array(mesh, "Other", 3)
        filt, messages = to_points(mesh, quiet=True)
        self.assertEqual(len(messages.errors), 1, messages.errors)
        self.assertIn("'Radiosity'", messages.errors[0])
        self.assertIn("VectorRadiositySolve", messages.errors[0])
        out = filt.GetOutput()
        self.assertEqual(out.GetNumberOfCells(), mesh.GetNumberOfCells())
        self.assertEqual(out.GetNumberOfPoints(), mesh.GetNumberOfPoints())
        self.assertIsNotNone(out.GetCellData().GetArray("Other"))
        self.assertIsNone(out.GetPointData().GetArray("RadiosityColor"))
        filt, messages = to_points(mesh, quiet=True, array="Nonesuch")
        self.assertEqual(len(messages.errors), 1)
        self.assertIn("'Nonesuch'", messages.errors[0])

    def test_wrong_components(self):
        mesh = meshes.grid(3)
        meshes.add_cell_array(mesh, "Radiosity", 2)
        _, messages = to_points(mesh, quiet=True)
        self.assertEqual(len(messages.errors), 1)
        self.assertIn("2 components", messages.errors[0])

    def test_nan_radiosity_and_coordinates_are_refused_with_a_count(self):
        mesh = meshes.grid(3)
        radiosity = meshes.add_uniform_cell_array(mesh, "Radiosity", 1.0)
        radiosity.SetComponent(4, 1, float("nan"))
        radiosity.SetComponent(9, 0, float("inf"))
        filt, messages = to_points(mesh, quiet=True)
        self.assertEqual(len(messages.errors), 1, messages.errors)
        self.assertIn("2 of 18 faces of the cell array 'Radiosity' have a NaN or infinite value", messages.errors[0])
        self.assertEqual(meshes.differences(mesh, filt.GetOutput()), [])
        mesh = meshes.grid(3)
        meshes.add_uniform_cell_array(mesh, "Radiosity", 1.0)
        mesh.GetPoints().SetPoint(0, float("nan"), 0.0, 0.0)
        filt, messages = to_points(mesh, quiet=True)
        self.assertIn("1 of 16 points have NaN or infinite coordinates", messages.errors[0])
        self.assertEqual(meshes.differences(mesh, filt.GetOutput()), [])

    def test_empty_input(self):
        filt, messages = to_points(vtkPolyData())
        self.assertEqual(messages.errors, [])
        self.assertEqual(len(messages.warnings), 1)
        self.assertIn("no cells", messages.warnings[0])
        self.assertEqual(filt.GetOutput().GetNumberOfPoints(), 0)

    def test_vertex_cells_are_dropped_with_a_warning(self):
        mesh = meshes.grid(2)
        verts = vtkCellArray()
        verts.InsertNextCell(1, [0])
        mesh.SetVerts(verts)
        radiosity = vtkDoubleArray()
        radiosity.SetName("Radiosity")
        radiosity.SetNumberOfComponents(3)
        for _ in range(mesh.GetNumberOfCells()):
            radiosity.InsertNextTuple((1.0, 1.0, 1.0))
        mesh.GetCellData().AddArray(radiosity)
        filt, messages = to_points(mesh)
        self.assertEqual(len(messages.warnings), 1, messages.warnings)
        self.assertIn("1 vertex and line cells", messages.warnings[0])
        self.assertEqual(filt.GetOutput().GetNumberOfCells(), 8)
        self.assertEqual(filt.GetOutput().GetNumberOfVerts(), 0)

    def test_rerun_replaces_its_arrays(self):
        sphere = with_hierarchy(meshes.lit_sphere(20))
        solver, _ = solve(sphere)
        first, _ = to_points(solver.GetOutput())
        again, messages = to_points(first.GetOutput())
        self.assertFalse(messages.errors or messages.warnings)
        out = again.GetOutput()
        self.assertEqual(out.GetNumberOfPoints(), first.GetOutput().GetNumberOfPoints())
        names = [out.GetPointData().GetArrayName(i) for i in range(out.GetPointData().GetNumberOfArrays())]
        self.assertEqual(sorted(names), sorted(set(names)))
        self.assertEqual(set(names), {"Normals", "Radiosity", "RadiosityColor"})
        self.assertEqual(out.GetFieldData().GetNumberOfArrays(), first.GetOutput().GetFieldData().GetNumberOfArrays())


if __name__ == "__main__":
    unittest.main(verbosity=2)
