"""vtkRadiosityToPoints with RefinedMesh on: the published Cornell box with one pair of triangles per
quad (Data/cornell_box_coarse.vtp, 32 triangles), lit by the solver, comes out as the solver's sub-faces
(shadows of the blocks inside the floor's two triangles), with the faces' means kept, no T-junctions,
every input array on the refined cells, and a warning (the unrefined mesh) without sub-faces."""
import os
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkCleanPolyData

import meshes
from pipelines import solve, to_points, with_hierarchy


def cell(mesh, name):
    return vtk_to_numpy(mesh.GetCellData().GetArray(name)).astype(np.float64)


def triangles(mesh):
    return vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).astype(np.int64).reshape(-1, 3)


def areas(mesh):
    p = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    t = triangles(mesh)
    return 0.5 * np.linalg.norm(np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]]), axis=1)


def once_used_edge_length(mesh):
    """Total length of the edges that only one triangle uses, after welding equal points: the
    mesh's boundary, plus every T-junction's long edge (which no triangle shares)."""
    clean = vtkCleanPolyData()
    clean.SetInputData(mesh)
    clean.SetTolerance(0.0)
    clean.Update()
    welded = clean.GetOutput()
    p = vtk_to_numpy(welded.GetPoints().GetData()).astype(np.float64)
    edges = {}
    for t in triangles(welded):
        for k in range(3):
            a, b = sorted((t[k], t[(k + 1) % 3]))
            edges[(a, b)] = edges.get((a, b), 0) + 1
    return sum(np.linalg.norm(p[a] - p[b]) for (a, b), n in edges.items() if n == 1)


def luminance(rgb):
    return rgb @ np.array([0.2126, 0.7152, 0.0722])


class RefinedCornellBox(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.coarse = meshes.read_vtp(os.path.join(meshes.DATA, "cornell_box_coarse.vtp"))
        solver, messages = solve(with_hierarchy(cls.coarse))
        assert not messages.errors, messages.errors
        cls.lit = solver.GetOutput()
        filt, messages = to_points(cls.lit, RefinedMesh=True)
        assert not messages.errors and not messages.warnings, (messages.errors, messages.warnings)
        cls.refined = filt.GetOutput()
        filt, messages = to_points(cls.lit)
        cls.unrefined = filt.GetOutput()

    def test_the_sub_faces_are_the_cells(self):
        sub_faces = self.lit.GetFieldData().GetArray("SubFaceInputFace").GetNumberOfTuples()
        print(f"32 input faces, {sub_faces} sub-faces, {self.refined.GetNumberOfCells()} refined cells, "
              f"{self.refined.GetNumberOfPoints()} points")
        self.assertGreater(sub_faces, 1000)
        self.assertGreaterEqual(self.refined.GetNumberOfCells(), sub_faces)
        self.assertEqual(self.unrefined.GetNumberOfCells(), self.coarse.GetNumberOfCells())
        face = cell(self.refined, "InputFaceId").astype(np.int64)
        self.assertEqual(set(face), set(range(self.coarse.GetNumberOfCells())))

    def test_each_face_keeps_its_mean(self):
        face = cell(self.refined, "InputFaceId").astype(np.int64)
        a = areas(self.refined)
        b = cell(self.refined, "Radiosity")
        coarse_b = cell(self.lit, "Radiosity")
        coarse_a = areas(self.lit)
        for f in range(self.coarse.GetNumberOfCells()):
            mine = face == f
            self.assertAlmostEqual(a[mine].sum() / coarse_a[f], 1.0, places=5)
            mean = (a[mine, None] * b[mine]).sum(axis=0) / a[mine].sum()
            np.testing.assert_allclose(mean, coarse_b[f], rtol=1e-6, atol=1e-9)

    def test_the_blocks_shadows_show_inside_the_floor(self):
        names = self.coarse.GetFieldData().GetAbstractArray("QuadNames")
        floor = [i for i in range(names.GetNumberOfValues()) if names.GetValue(i) == "floor"][0]
        on_floor = cell(self.refined, "QuadId").astype(np.int64) == floor
        level = luminance(cell(self.refined, "Radiosity")[on_floor])
        ratio = np.percentile(level, 95) / np.percentile(level, 5)
        print(f"floor: 95th / 5th percentile of the sub-faces' luminance {ratio:.2f}")
        # Whole triangles would give 1 to 1.1 (two faces); the blocks' shadows and the light's
        # falloff give the refined floor a wide range.
        self.assertGreater(ratio, 2.0)
        point_level = luminance(vtk_to_numpy(self.refined.GetPointData().GetArray("Radiosity")).astype(np.float64))
        self.assertTrue(np.all(np.isfinite(point_level)))

    def test_no_t_junctions(self):
        boundary = once_used_edge_length(self.unrefined)
        refined = once_used_edge_length(self.refined)
        print(f"edge length used by one triangle only: unrefined {boundary:.1f} mm, refined {refined:.1f} mm")
        self.assertAlmostEqual(refined / boundary, 1.0, places=6)

    def test_every_input_array_is_on_the_refined_cells(self):
        for i in range(self.lit.GetCellData().GetNumberOfArrays()):
            name = self.lit.GetCellData().GetArrayName(i)
            array = self.refined.GetCellData().GetArray(name)
            self.assertIsNotNone(array, name)
            self.assertEqual(array.GetNumberOfTuples(), self.refined.GetNumberOfCells())
        face = cell(self.refined, "InputFaceId").astype(np.int64)
        np.testing.assert_array_equal(cell(self.refined, "Reflectance"), cell(self.lit, "Reflectance")[face])
        self.assertIsNotNone(self.refined.GetFieldData().GetAbstractArray("QuadNames"))
        self.assertIsNotNone(self.refined.GetPointData().GetArray("RadiosityColor"))

    def test_without_sub_faces_a_warning_and_the_unrefined_mesh(self):
        stripped = type(self.lit)()
        stripped.ShallowCopy(self.lit)
        stripped.GetFieldData().RemoveArray("SubFaceCorners")
        filt, messages = to_points(stripped, quiet=True, RefinedMesh=True)
        self.assertEqual(len(messages.warnings), 1, messages.warnings)
        self.assertIn("SubFace", messages.warnings[0])
        self.assertEqual(filt.GetOutput().GetNumberOfCells(), self.coarse.GetNumberOfCells())

    def test_edited_sub_faces_are_refused_with_a_warning(self):
        edited = type(self.lit)()
        edited.DeepCopy(self.lit)
        faces = edited.GetFieldData().GetArray("SubFaceInputFace")
        faces.SetValue(0, 1000)
        filt, messages = to_points(edited, quiet=True, RefinedMesh=True)
        self.assertEqual(len(messages.warnings), 1, messages.warnings)
        self.assertIn("face 1000", messages.warnings[0])
        self.assertEqual(filt.GetOutput().GetNumberOfCells(), self.coarse.GetNumberOfCells())


if __name__ == "__main__":
    unittest.main()
