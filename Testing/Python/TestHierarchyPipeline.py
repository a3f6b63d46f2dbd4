"""vtkFaceClusterHierarchy in a VTK Python pipeline: arrays in and out, the cut, the round trip
through .vtp, and refusal of a hierarchy that does not belong to its mesh."""
import os
import tempfile
import unittest

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkPolyData

from fcr import vtkFaceClusterHierarchy
from fcr.messages import MessageCollector

import meshes
import pipelines

HIERARCHY_ARRAYS = [
    "FaceClusterHierarchyVersion", "FaceClusterHierarchyMesh", "FaceClusterHierarchyTopology",
    "FaceClusterHierarchyFaceOrder", "FaceClusterHierarchyArea", "FaceClusterHierarchyNormalSum",
    "FaceClusterHierarchyCentroid", "FaceClusterHierarchyBox", "FaceClusterHierarchyMergeCost",
    "FaceClusterHierarchyChecksum",
]


def run(mesh, **properties):
    with meshes.quiet_pipeline():
        return run_loud(mesh, **properties)


def run_loud(mesh, **properties):
    f = vtkFaceClusterHierarchy()
    for name, value in properties.items():
        getattr(f, "Set" + name)(value)
    f.SetInputData(mesh)
    messages = MessageCollector(f)
    f.Update()
    return f.GetOutput(), messages


def write_and_read(mesh, path):
    return meshes.read_vtp(meshes.write_vtp(mesh, path))


class HierarchyPipeline(unittest.TestCase):
    def test_bunny_is_one_tree_with_requested_cut(self):
        bunny = meshes.bunny()
        out, messages = run(bunny, ClusterCount=50)
        self.assertEqual(messages.errors, [])
        faces = bunny.GetNumberOfCells()
        self.assertEqual(out.GetNumberOfCells(), faces)
        topology = vtk_to_numpy(out.GetFieldData().GetArray("FaceClusterHierarchyTopology"))
        self.assertEqual(topology.shape, (2 * faces - 1, 5))  # the bunny is connected: one tree
        ids = vtk_to_numpy(out.GetCellData().GetArray("FaceClusterId"))
        self.assertEqual(len(set(ids.tolist())), 50)
        self.assertEqual(ids.min(), 0)
        self.assertEqual(ids.max(), 49)
        # Root area is the mesh's area, and S of the root is the summed area-weighted normals.
        area = vtk_to_numpy(out.GetFieldData().GetArray("FaceClusterHierarchyArea"))
        root = [n for n in range(len(topology)) if topology[n, 0] == -1]
        self.assertEqual(len(root), 1)
        from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter
        sizes = vtkCellSizeFilter()
        sizes.SetInputData(bunny)
        sizes.Update()
        total = vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Area")).sum()
        self.assertAlmostEqual(area[root[0]] / total, 1.0, places=10)

    def test_input_arrays_pass_through_unchanged(self):
        mesh = meshes.grid(6)
        meshes.add_cell_array(mesh, "Reflectance", 3)
        point_array = meshes.add_point_array(mesh, "Temperature", 1.5)
        out, messages = run(mesh)
        self.assertEqual(messages.warnings, [])
        self.assertTrue((vtk_to_numpy(out.GetCellData().GetArray("Reflectance")) ==
                         vtk_to_numpy(mesh.GetCellData().GetArray("Reflectance"))).all())
        self.assertTrue((vtk_to_numpy(out.GetPointData().GetArray("Temperature")) ==
                         vtk_to_numpy(point_array)).all())
        self.assertTrue((vtk_to_numpy(out.GetPoints().GetData()) ==
                         vtk_to_numpy(mesh.GetPoints().GetData())).all())
        # The input itself is left alone.
        self.assertIsNone(mesh.GetCellData().GetArray("FaceClusterId"))
        self.assertIsNone(mesh.GetFieldData().GetArray("FaceClusterHierarchyTopology"))

    def test_quads_are_triangulated_with_their_cell_data(self):
        mesh = meshes.grid(4, quads=True)
        meshes.add_cell_array(mesh, "Emission")
        note = vtkStringArray()
        note.SetName("Note")
        note.InsertNextValue("scanned 2026")
        mesh.GetFieldData().AddArray(note)
        out, _ = run(mesh)
        self.assertEqual(out.GetFieldData().GetAbstractArray("Note").GetValue(0), "scanned 2026")
        self.assertEqual(out.GetNumberOfCells(), 32)
        emission = vtk_to_numpy(out.GetCellData().GetArray("Emission"))
        # Each quad's value appears on its two triangles.
        self.assertEqual(sorted(emission.tolist()), sorted([q * 0.5 for q in range(16)] * 2))

    def test_round_trip_through_vtp_is_exact(self):
        out, _ = run(meshes.bunny())
        with tempfile.TemporaryDirectory() as tmp:
            back = write_and_read(out, os.path.join(tmp, "bunny.vtp"))
            for name in HIERARCHY_ARRAYS:
                written = vtk_to_numpy(out.GetFieldData().GetArray(name))
                read = vtk_to_numpy(back.GetFieldData().GetArray(name))
                self.assertEqual(written.shape, read.shape, name)
                self.assertTrue((written == read).all(), name)
            # The read-back hierarchy is accepted for its mesh and gives the same cut.
            again, messages = run(back, ReuseInputHierarchy=True)
            self.assertEqual(messages.errors, [])
            self.assertTrue((vtk_to_numpy(again.GetCellData().GetArray("FaceClusterId")) ==
                             vtk_to_numpy(out.GetCellData().GetArray("FaceClusterId"))).all())

    def test_reuse_recuts_without_rebuilding(self):
        out, _ = run(meshes.bunny(), ClusterCount=10)
        recut, messages = run(out, ReuseInputHierarchy=True, ClusterCount=200)
        self.assertEqual(messages.errors, [])
        self.assertEqual(len(set(vtk_to_numpy(recut.GetCellData().GetArray("FaceClusterId")).tolist())), 200)
        # The same hierarchy arrays (shared, not rebuilt).
        self.assertEqual(recut.GetFieldData().GetArray("FaceClusterHierarchyTopology"),
                         out.GetFieldData().GetArray("FaceClusterHierarchyTopology"))

    def test_moved_point_is_refused(self):
        out, _ = run(meshes.bunny())
        edited = vtkPolyData()
        edited.DeepCopy(out)
        x, y, z = edited.GetPoint(10)
        edited.GetPoints().SetPoint(10, x + 1e-4, y, z)
        result, messages = run(edited, ReuseInputHierarchy=True)
        self.assertEqual(len(messages.errors), 1)
        self.assertIn("changed since the hierarchy was built", messages.errors[0])
        # Nothing of the input is lost: the output is the input.
        self.assertEqual(result.GetNumberOfCells(), edited.GetNumberOfCells())
        self.assertIsNotNone(result.GetFieldData().GetArray("FaceClusterHierarchyTopology"))

    def test_truncated_or_foreign_arrays_are_refused(self):
        out, _ = run(meshes.bunny())
        cases = {
            "FaceClusterHierarchyFaceOrder": "tuples",
            "FaceClusterHierarchyBox": "tuples",
        }
        for name, expected in cases.items():
            edited = vtkPolyData()
            edited.DeepCopy(out)
            edited.GetFieldData().GetArray(name).SetNumberOfTuples(5)
            _, messages = run(edited, ReuseInputHierarchy=True)
            self.assertEqual(len(messages.errors), 1, name)
            self.assertIn(name, messages.errors[0])
            self.assertIn(expected, messages.errors[0])
        edited = vtkPolyData()
        edited.DeepCopy(out)
        edited.GetFieldData().GetArray("FaceClusterHierarchyVersion").SetValue(0, 99)
        _, messages = run(edited, ReuseInputHierarchy=True)
        self.assertIn("version 99", messages.errors[0])
        edited = vtkPolyData()
        edited.DeepCopy(out)
        topology = edited.GetFieldData().GetArray("FaceClusterHierarchyTopology")
        topology.SetComponent(100, 0, 7)  # a parent below its child
        _, messages = run(edited, ReuseInputHierarchy=True)
        self.assertIn("inconsistent", messages.errors[0])
        # With reuse off, the bad hierarchy is simply replaced.
        rebuilt, messages = run(edited)
        self.assertEqual(messages.errors, [])
        self.assertEqual(rebuilt.GetFieldData().GetArray("FaceClusterHierarchyTopology").GetComponent(100, 0),
                         out.GetFieldData().GetArray("FaceClusterHierarchyTopology").GetComponent(100, 0))


class ProgressAndAbort(unittest.TestCase):
    def test_progress_rises_to_one(self):
        f = vtkFaceClusterHierarchy()
        f.SetInputData(meshes.grid(120))  # 28,800 faces: progress every 16,384 merges
        pipelines.check_progress_rises(self, f)

    def test_abort_is_honoured(self):
        f = vtkFaceClusterHierarchy()
        f.SetInputData(meshes.grid(120))
        messages = pipelines.update_aborting(f)
        self.assertEqual(messages.errors, [])
        self.assertTrue(any("aborted" in w for w in messages.warnings), messages.warnings)
        self.assertIsNone(f.GetOutput().GetFieldData().GetArray("FaceClusterHierarchyTopology"))


if __name__ == "__main__":
    unittest.main()
