"""A hierarchy that comes back from a file or from other code: .vtp files whose hierarchy arrays
were edited or truncated, files cut short, and id arrays of 32 and 64 bits. Every one is read
and solved without a crash; what does not add up is refused with a message naming it, and the
input passes through unchanged."""
import os
import re
import subprocess
import sys
import tempfile
import unittest

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray, vtkTypeInt64Array, vtkTypeUInt64Array
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

from fcr.messages import MessageCollector

import meshes
from pipelines import solve, statistic, with_hierarchy

RESULTS = ("Radiosity", "Irradiance")


def converted(mesh, name, array_type):
    """A copy of `mesh` whose field array `name` has the same values in another array type
    (64-bit values keep their bits, so a checksum survives a signed/unsigned change)."""
    copy = meshes.snapshot(mesh)
    old = copy.GetFieldData().GetArray(name)
    new = array_type()
    new.SetName(name)
    new.SetNumberOfComponents(old.GetNumberOfComponents())
    new.SetNumberOfTuples(old.GetNumberOfTuples())
    values, target = vtk_to_numpy(old), vtk_to_numpy(new)
    same_width = values.dtype.itemsize == target.dtype.itemsize and values.dtype.kind in "iu" and target.dtype.kind in "iu"
    target[...] = values.view(target.dtype) if same_width else values.astype(target.dtype)
    copy.GetFieldData().RemoveArray(name)
    copy.GetFieldData().AddArray(new)
    return copy


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    messages = MessageCollector(reader)
    with meshes.quiet_pipeline():
        reader.Update()
    return reader.GetOutput(), messages


class HierarchyFiles(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.mesh = with_hierarchy(meshes.lit_sphere(30))  # 840 faces
        cls.nodes = cls.mesh.GetFieldData().GetArray("FaceClusterHierarchyTopology").GetNumberOfTuples()
        solver, messages = solve(cls.mesh)
        assert messages.errors == [], messages.errors
        cls.radiosity = vtk_to_numpy(solver.GetOutput().GetCellData().GetArray("Radiosity")).copy()
        cls.folder = tempfile.TemporaryDirectory()

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def path(self, name):
        return os.path.join(self.folder.name, name)

    def refused(self, mesh, *expected):
        """Solves `mesh`: exactly one error holding every expected text, and the output is the
        input, unchanged, without results. Returns the error."""
        before = meshes.snapshot(mesh)
        solver, messages = solve(mesh, quiet=True)
        self.assertEqual(len(messages.errors), 1, messages.errors)
        for text in expected:
            self.assertIn(text, messages.errors[0])
        self.assertEqual(meshes.differences(before, mesh), [], "the input was changed")
        self.assertEqual(meshes.differences(mesh, solver.GetOutput()), [], "the output is not the input")
        return messages.errors[0]

    def solves_alike(self, mesh, as_written=1):
        """Solves `mesh` to the same radiosity; `as_written`: whether its hierarchy's checksum
        should match (HierarchyAsWritten)."""
        solver, messages = solve(mesh)
        self.assertEqual(messages.errors, [])
        radiosity = vtk_to_numpy(solver.GetOutput().GetCellData().GetArray("Radiosity"))
        self.assertTrue(np.array_equal(radiosity, self.radiosity))
        self.assertEqual(statistic(solver.GetOutput(), "HierarchyAsWritten"), as_written)

    def test_checksum_spares_the_checks_only_for_the_arrays_as_written(self):
        self.solves_alike(self.mesh)
        self.solves_alike(meshes.read_vtp(meshes.write_vtp(self.mesh, self.path("as-written.vtp"))))
        # A value nothing checks (a merge cost) edited: the checksum no longer matches, the
        # arrays are checked in full, and they pass.
        edited = meshes.snapshot(self.mesh)
        cost = edited.GetFieldData().GetArray("FaceClusterHierarchyMergeCost")
        cost.SetValue(self.nodes - 1, cost.GetValue(self.nodes - 1) + 1.0)
        self.solves_alike(edited, as_written=0)
        # No checksum, or one that is not a 64-bit integer: checked in full.
        edited = meshes.snapshot(self.mesh)
        edited.GetFieldData().RemoveArray("FaceClusterHierarchyChecksum")
        self.solves_alike(edited, as_written=0)
        self.solves_alike(converted(self.mesh, "FaceClusterHierarchyChecksum", vtkDoubleArray), as_written=0)
        # An area edited under the old checksum: checked, and refused.
        edited = meshes.snapshot(self.mesh)
        area = edited.GetFieldData().GetArray("FaceClusterHierarchyArea")
        area.SetValue(self.nodes - 1, 2.0 * area.GetValue(self.nodes - 1))
        self.refused(edited, "not the sum of their children's")

    def test_32_and_64_bit_hierarchy_id_arrays_are_read_alike(self):
        for array_type in (vtkIntArray, vtkTypeInt64Array):
            mesh = converted(self.mesh, "FaceClusterHierarchyTopology", array_type)
            mesh = converted(mesh, "FaceClusterHierarchyFaceOrder", array_type)
            mesh = converted(mesh, "FaceClusterHierarchyMesh", vtkTypeInt64Array if array_type is vtkTypeInt64Array
                             else vtkTypeUInt64Array)
            with self.subTest(array_type.__name__):
                self.solves_alike(mesh)

    def test_32_bit_mesh_connectivity_solves_alike(self):
        mesh = meshes.snapshot(self.mesh)
        self.assertTrue(mesh.GetPolys().ConvertTo32BitStorage())
        self.solves_alike(mesh)

    def test_hierarchy_ids_as_floating_point_are_refused(self):
        mesh = converted(self.mesh, "FaceClusterHierarchyTopology", vtkDoubleArray)
        self.refused(mesh, "FaceClusterHierarchyTopology has type vtkDoubleArray, expected an integer array")

    def test_ids_beyond_64_bits_signed_are_refused(self):
        mesh = converted(self.mesh, "FaceClusterHierarchyTopology", vtkTypeUInt64Array)
        # -1 (no parent, no child) read back as 2^64 - 1
        error = self.refused(mesh, "FaceClusterHierarchyTopology has", "values beyond the 64-bit signed range")
        self.assertIn(f"{2 * 840 + 1} of {5 * self.nodes} values", error)  # 2 per leaf and the root's parent

    def test_edited_values_in_a_vtp_file_are_refused_with_a_count(self):
        # An ASCII file, edited as text: the area of the root changed.
        path = self.path("edited.vtp")
        writer = vtkXMLPolyDataWriter()
        writer.SetDataModeToAscii()
        writer.SetFileName(path)
        writer.SetInputData(self.mesh)
        self.assertEqual(writer.Write(), 1)
        with open(path) as f:
            text = f.read()
        block = re.search(r'(Name="FaceClusterHierarchyArea"[^>]*>)([^<]*)<', text)
        values = block.group(2).split()
        self.assertEqual(len(values), self.nodes)
        values[-1] = repr(float(values[-1]) * 1.001)
        text = text[:block.start(2)] + "\n" + " ".join(values) + "\n" + text[block.end(2):]
        with open(path, "w") as f:
            f.write(text)
        mesh, messages = read(path)
        self.assertEqual(messages.errors, [])
        self.refused(mesh, f"1 of {self.nodes} nodes have an area that is not the sum of their children's",
                     "Apply FaceClusterHierarchy")

    def test_the_command_line_says_error_for_an_edited_file(self):
        mesh = meshes.snapshot(self.mesh)
        centroid = mesh.GetFieldData().GetArray("FaceClusterHierarchyCentroid")
        centroid.SetComponent(self.nodes - 1, 2, centroid.GetComponent(self.nodes - 1, 2) + 0.5)  # the root's
        scene = meshes.write_vtp(mesh, self.path("edited-centroid.vtp"))
        output = self.path("never.vtp")
        result = subprocess.run([sys.executable, "-m", "fcr", "solve", scene, "-o", output, "-q"],
                                capture_output=True, text=True, timeout=120)
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertIn(f"error: The input's face cluster hierarchy cannot be reused: the hierarchy arrays are "
                      f"inconsistent: 1 of {self.nodes} nodes have a centroid that is not their children's",
                      result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        self.assertFalse(os.path.exists(output))

    def test_a_leaf_edited_consistently_is_caught_against_the_mesh(self):
        mesh = meshes.snapshot(self.mesh)
        box = mesh.GetFieldData().GetArray("FaceClusterHierarchyBox")
        box.SetComponent(5, 12, 0.5 * box.GetComponent(5, 12))  # leaf 5's box halved along one axis
        self.refused(mesh, "1 of 840 leaves do not match the area, normal, centroid or bounds of their face")

    def test_truncated_arrays_in_a_vtp_file_are_refused(self):
        for name, components in (("FaceClusterHierarchyBox", 15), ("FaceClusterHierarchyFaceOrder", 1),
                                 ("FaceClusterHierarchyTopology", 5)):
            with self.subTest(name):
                mesh = meshes.snapshot(self.mesh)
                mesh.GetFieldData().GetArray(name).SetNumberOfTuples(100)
                mesh, messages = read(meshes.write_vtp(mesh, self.path("truncated.vtp")))
                self.assertEqual(messages.errors, [])
                error = self.refused(mesh, name)
                self.assertTrue("has 100 tuples of" in error or "100 nodes (FaceClusterHierarchyTopology) for 840 faces" in error, error)

    def test_a_file_cut_short_never_crashes(self):
        whole = meshes.write_vtp(self.mesh, self.path("whole.vtp"))
        with open(whole, "rb") as f:
            data = f.read()
        for fraction in (0.3, 0.6, 0.9, 0.99):
            with self.subTest(fraction=fraction):
                path = self.path("cut.vtp")
                with open(path, "wb") as f:
                    f.write(data[:int(len(data) * fraction)])
                mesh, reading = read(path)
                self.assertGreater(len(reading.errors), 0, "the reader says the file is broken")
                solver, messages = solve(mesh, quiet=True)
                # Whatever the reader salvaged is refused or, if empty, warned about; never solved.
                self.assertEqual(len(messages.errors) + len(messages.warnings), 1, (messages.errors, messages.warnings))
                self.assertIsNone(solver.GetOutput().GetCellData().GetArray("Radiosity"))


if __name__ == "__main__":
    unittest.main()
