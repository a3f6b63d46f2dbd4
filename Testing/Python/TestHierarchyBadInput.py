"""Bad input to vtkFaceClusterHierarchy: a clear error or warning with a count, never a crash,
and the input's data passes through."""
import math
import unittest

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from fcr import vtkFaceClusterHierarchy
from fcr.messages import MessageCollector

import meshes


ADDED = ("FaceClusterId", "FaceClusterHierarchyVersion", "FaceClusterHierarchyMesh", "FaceClusterHierarchyTopology",
         "FaceClusterHierarchyFaceOrder", "FaceClusterHierarchyArea", "FaceClusterHierarchyNormalSum",
         "FaceClusterHierarchyCentroid", "FaceClusterHierarchyBox", "FaceClusterHierarchyMergeCost",
         "FaceClusterHierarchyChecksum")


def run(mesh, **properties):
    """Runs the filter; fails if it changed its input. Returns the output and the messages."""
    before = meshes.snapshot(mesh)
    f = vtkFaceClusterHierarchy()
    for name, value in properties.items():
        getattr(f, "Set" + name)(value)
    f.SetInputData(mesh)
    messages = MessageCollector(f)
    with meshes.quiet_pipeline():
        f.Update()
    changed = meshes.differences(before, mesh)
    if changed:
        raise AssertionError(f"the filter changed its input: {changed}")
    return f.GetOutput(), messages


def topology_nodes(out):
    array = out.GetFieldData().GetArray("FaceClusterHierarchyTopology")
    return array.GetNumberOfTuples() if array else 0


# The fin's face is refused by the manifold connectivity; its other two edges are free, so it
# stays a tree of its own.
NON_MANIFOLD_COUNTS = "1 faces do not fit a consistently oriented manifold"


class BadInput(unittest.TestCase):
    def test_empty_input_warns(self):
        out, messages = run(vtkPolyData())
        self.assertEqual(messages.errors, [])
        self.assertEqual(len(messages.warnings), 1)
        self.assertIn("no cells", messages.warnings[0])
        self.assertEqual(out.GetNumberOfCells(), 0)

    def test_points_without_polygons_warn(self):
        mesh = meshes.grid(2)
        mesh.SetPolys(vtkCellArray())
        out, messages = run(mesh)
        self.assertEqual(messages.errors, [])
        self.assertEqual(out.GetNumberOfPoints(), mesh.GetNumberOfPoints())

    def test_nan_and_inf_coordinates_are_refused_with_a_count(self):
        mesh = meshes.grid(3)
        mesh.GetPoints().SetPoint(2, math.nan, 0, 0)
        mesh.GetPoints().SetPoint(5, 0, math.inf, 0)
        meshes.add_cell_array(mesh, "Reflectance")
        out, messages = run(mesh)
        self.assertEqual(len(messages.errors), 1)
        self.assertIn("2 of 16 points have NaN or infinite coordinates", messages.errors[0])
        # The input passes through untouched.
        self.assertEqual(out.GetNumberOfCells(), 18)
        self.assertEqual(meshes.differences(mesh, out), [])

    def test_zero_area_and_duplicate_faces_warn_and_still_build(self):
        mesh = meshes.grid(3)
        polys = mesh.GetPolys()
        polys.InsertNextCell(3, [0, 1, 2])   # collinear points: zero area
        polys.InsertNextCell(3, [5, 6, 10])  # repeats face 4's... (a, b, c) of square (1, 1)
        polys.InsertNextCell(3, [4, 4, 9])   # a repeated vertex: zero area
        out, messages = run(mesh)
        self.assertEqual(messages.errors, [])
        text = " | ".join(messages.warnings)
        self.assertIn("2 of 21 faces have zero area", text)
        self.assertIn("1 faces repeat the vertices of another face", text)
        # The collinear face is refused by the manifold connectivity (its edge 0-1 runs the way
        # the grid's does) and joined across free edges; the duplicate has no free edge left.
        self.assertIn("2 faces do not fit a consistently oriented manifold", text)
        self.assertIn("1 of them were joined", text)
        # Three trees: the grid (with the collinear face), the duplicate, the repeated-vertex face.
        self.assertEqual(topology_nodes(out), 2 * 21 - 3)
        ids = vtk_to_numpy(out.GetCellData().GetArray("FaceClusterId"))
        self.assertEqual(len(ids), 21)

    def test_vertex_and_line_cells_are_dropped_with_a_count(self):
        mesh = meshes.grid(2)
        verts = vtkCellArray()
        for p in range(3):
            verts.InsertNextCell(1, [p])
        lines = vtkCellArray()
        lines.InsertNextCell(2, [0, 4])
        mesh.SetVerts(verts)
        mesh.SetLines(lines)
        out, messages = run(mesh)
        self.assertEqual(messages.errors, [])
        self.assertEqual(len(messages.warnings), 1)
        self.assertIn("Dropped 3 vertex and 1 line cells", messages.warnings[0])
        self.assertEqual(out.GetNumberOfCells(), 8)
        self.assertEqual(topology_nodes(out), 15)

    def test_point_ids_out_of_range_are_refused(self):
        mesh = meshes.grid(2)
        mesh.GetPolys().InsertNextCell(3, [0, 1, 999])
        out, messages = run(mesh)
        self.assertEqual(len(messages.errors), 1)
        self.assertIn("1 of 9 triangles name points that do not exist", messages.errors[0])
        self.assertEqual(meshes.differences(mesh, out), [])

    def test_non_manifold_edge_warns_with_counts(self):
        # A fin standing on the interior edge 0-4 of a 2 x 2 grid: three faces on one edge.
        mesh = meshes.grid(2)
        top = mesh.GetPoints().InsertNextPoint(0.5, 0.5, 1.0)
        mesh.GetPolys().InsertNextCell(3, [0, 4, top])
        meshes.add_cell_array(mesh, "Reflectance")
        out, messages = run(mesh)
        self.assertEqual(messages.errors, [])
        self.assertEqual(len(messages.warnings), 1, messages.warnings)
        self.assertIn("non-manifold edge incidences were ignored", messages.warnings[0])
        self.assertIn(NON_MANIFOLD_COUNTS, messages.warnings[0])
        self.assertIn("0 of them were joined", messages.warnings[0])
        self.assertIn("1 non-manifold edge incidences were ignored", messages.warnings[0])
        self.assertEqual(topology_nodes(out), 2 * 9 - 2)  # the grid's tree and the fin's
        self.assertEqual(meshes.differences(mesh, out, ignore=ADDED), [])

    def test_open_mesh_is_accepted_without_a_message(self):
        # Open scenes are ordinary (a room without a ceiling, a single wall): no warning.
        mesh = meshes.grid(4)
        polys = vtkCellArray()
        for cell in range(mesh.GetNumberOfCells()):
            if cell not in (10, 11):  # a hole in the middle
                ids = mesh.GetCell(cell).GetPointIds()
                polys.InsertNextCell(3, [ids.GetId(i) for i in range(3)])
        mesh.SetPolys(polys)
        out, messages = run(mesh)
        self.assertEqual((messages.errors, messages.warnings), ([], []))
        self.assertEqual(topology_nodes(out), 2 * 30 - 1)

    def test_32_and_64_bit_connectivity_give_the_same_hierarchy(self):
        mesh64 = meshes.bunny()
        mesh32 = meshes.snapshot(mesh64)
        self.assertTrue(mesh32.GetPolys().ConvertTo32BitStorage())
        self.assertFalse(mesh32.GetPolys().IsStorage64Bit())
        out64, _ = run(mesh64)
        out32, messages = run(mesh32)
        self.assertEqual((messages.errors, messages.warnings), ([], []))
        for name in ADDED:
            self.assertEqual(meshes.differences(out64, out32, ignore=[n for n in ADDED if n != name] + ["polys"]), [])

    def test_million_faces_with_one_flipped(self):
        n = 708  # 2 n^2 = 1,002,528 triangles
        mesh = meshes.grid(n)
        polys = mesh.GetPolys()
        flipped = 2 * (n * (n // 2) + n // 2) + 1  # an interior face
        ids = vtk_to_numpy(polys.GetConnectivityArray())
        a, b = ids[3 * flipped + 1], ids[3 * flipped + 2]
        ids[3 * flipped + 1], ids[3 * flipped + 2] = b, a
        polys.GetConnectivityArray().Modified()
        out, messages = run(mesh)
        self.assertEqual(messages.errors, [])
        self.assertEqual(len(messages.warnings), 1)
        self.assertIn("1 faces do not fit a consistently oriented manifold", messages.warnings[0])
        self.assertIn("1 of them were joined to neighbours", messages.warnings[0])
        faces = 2 * n * n
        self.assertEqual(out.GetNumberOfCells(), faces)
        self.assertEqual(topology_nodes(out), 2 * faces - 1)  # still one tree


if __name__ == "__main__":
    unittest.main()
