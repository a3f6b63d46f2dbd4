"""python3 -m fcr: help, the hierarchy command with its progress report, and clear errors."""
import os
import subprocess
import sys
import tempfile
import unittest

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

SOURCE = os.environ.get("FCR_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BUNNY = os.path.join(SOURCE, "Data", "bunny.vtp")


def fcr(*args):
    return subprocess.run([sys.executable, "-m", "fcr", *args], capture_output=True, text=True, timeout=120)


class CommandLine(unittest.TestCase):
    def test_help(self):
        result = fcr("--help")
        self.assertEqual(result.returncode, 0)
        self.assertIn("hierarchy", result.stdout)
        result = fcr("hierarchy", "--help")
        self.assertEqual(result.returncode, 0)
        for option in ("--clusters", "--png", "--shape-weight", "--balance-weight", "--size-weight", "--coverage-weight"):
            self.assertIn(option, result.stdout)

    def test_hierarchy_writes_a_vtp_and_reports_progress(self):
        with tempfile.TemporaryDirectory() as tmp:
            output = os.path.join(tmp, "bunny-clusters.vtp")
            result = fcr("hierarchy", BUNNY, "-o", output, "--clusters", "30")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("3674 faces, 7347 hierarchy nodes in 1 trees", result.stdout)
            # Not a terminal: one progress line per tenth, ending at 100%.
            self.assertIn("Face cluster hierarchy: 100%", result.stderr)
            reader = vtkXMLPolyDataReader()
            reader.SetFileName(output)
            reader.Update()
            mesh = reader.GetOutput()
            self.assertEqual(mesh.GetNumberOfCells(), 3674)
            self.assertEqual(mesh.GetCellData().GetArray("FaceClusterId").GetRange(), (0.0, 29.0))
            self.assertIsNotNone(mesh.GetFieldData().GetArray("FaceClusterHierarchyBox"))

    def test_quiet_has_no_progress(self):
        with tempfile.TemporaryDirectory() as tmp:
            result = fcr("hierarchy", BUNNY, "-o", os.path.join(tmp, "b.vtp"), "-q")
            self.assertEqual(result.returncode, 0)
            self.assertEqual(result.stderr, "")

    def test_missing_and_unknown_files_are_clear_errors(self):
        with tempfile.TemporaryDirectory() as tmp:
            result = fcr("hierarchy", os.path.join(tmp, "nothing.vtp"), "-o", os.path.join(tmp, "o.vtp"))
            self.assertEqual(result.returncode, 2)
            self.assertIn("no such file", result.stderr)
            self.assertNotIn("Traceback", result.stderr)
            odd = os.path.join(tmp, "mesh.xyz")
            open(odd, "w").close()
            result = fcr("hierarchy", odd, "-o", os.path.join(tmp, "o.vtp"))
            self.assertEqual(result.returncode, 2)
            self.assertIn("unknown mesh format '.xyz'", result.stderr)

    def test_bad_mesh_is_an_error_exit(self):
        from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
        import math
        import meshes

        with tempfile.TemporaryDirectory() as tmp:
            mesh = meshes.grid(2)
            mesh.GetPoints().SetPoint(4, math.nan, 0.5, 0.0)
            bad = os.path.join(tmp, "nan.vtp")
            writer = vtkXMLPolyDataWriter()
            writer.SetDataModeToBinary()
            writer.SetFileName(bad)
            writer.SetInputData(mesh)
            writer.Write()
            result = fcr("hierarchy", bad, "-o", os.path.join(tmp, "o.vtp"), "-q")
            self.assertEqual(result.returncode, 1)
            self.assertIn("error: Cannot build a face cluster hierarchy: 1 of 9 points have NaN", result.stderr)
            self.assertFalse(os.path.exists(os.path.join(tmp, "o.vtp")))

    def test_unreadable_file_is_an_error_exit(self):
        with tempfile.TemporaryDirectory() as tmp:
            broken = os.path.join(tmp, "broken.vtk")
            with open(broken, "w") as f:
                f.write("# vtk DataFile Version 3.0\nbroken\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0\n")
            result = fcr("hierarchy", broken, "-o", os.path.join(tmp, "o.vtp"), "-q")
            # VTK's legacy reader only warns about the short file; what it read has no faces.
            self.assertEqual(result.returncode, 1)
            self.assertIn(f"error: {broken} has no faces to cluster", result.stderr)
            self.assertFalse(os.path.exists(os.path.join(tmp, "o.vtp")))


if __name__ == "__main__":
    unittest.main()
