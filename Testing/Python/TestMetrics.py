"""fcr.metrics and `python3 -m fcr compare` on inputs whose errors are known by hand."""
import math
import os
import subprocess
import sys
import tempfile
import unittest

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkPolyData
from vtkmodules.vtkIOImage import vtkPNGWriter

import meshes
from fcr import metrics


def two_triangles(values, name="Radiosity"):
    """Triangles of areas 1 and 2 in the plane z = 0, with the given per-face RGB values."""
    points = vtkPoints()
    for p in ((0, 0, 0), (1, 0, 0), (0, 2, 0), (3, 0, 0), (3, 2, 0)):
        points.InsertNextPoint(*p)
    cells = vtkCellArray()
    cells.InsertNextCell(3, [0, 1, 2])  # area 1
    cells.InsertNextCell(3, [1, 3, 4])  # area 2
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    add(mesh, name, values)
    return mesh


def add(mesh, name, values):
    array = vtkDoubleArray()
    array.SetName(name)
    array.SetNumberOfComponents(3)
    for v in values:
        array.InsertNextTuple3(*v)
    mesh.GetCellData().AddArray(array)


def image(width, height, pixels=None):
    data = vtkImageData()
    data.SetDimensions(width, height, 1)
    scalars = vtkUnsignedCharArray()
    scalars.SetNumberOfComponents(3)
    scalars.SetNumberOfTuples(width * height)
    for i in range(width * height):
        scalars.SetTuple3(i, 100, 150, 200)
    for i, rgb in (pixels or {}).items():
        scalars.SetTuple3(i, *rgb)
    data.GetPointData().SetScalars(scalars)
    return data


class RadiosityErrors(unittest.TestCase):
    def test_area_weighted_relative_l1_and_l2(self):
        # Areas: face 0 is 1, face 1 is 2 (base 2, height 2 over (1,0)-(3,0)-(3,2)).
        reference = two_triangles([(1, 1, 1), (1, 1, 1)])
        areas = meshes.cell_areas(reference)
        self.assertAlmostEqual(areas[0], 1.0)
        self.assertAlmostEqual(areas[1], 2.0)
        # Off by 0.3 in one channel of the small face: L1 = 1 * 0.3 / (3 * 3), L2 = sqrt(0.09 / 9).
        result = two_triangles([(1.3, 1, 1), (1, 1, 1)])
        e = metrics.radiosity_errors(result, reference)
        self.assertAlmostEqual(e.l1, 0.3 / 9.0)
        self.assertAlmostEqual(e.l2, math.sqrt(0.09 / 9.0))
        self.assertIsNone(e.reference_noise_l1)
        # The same error on the large face weighs twice as much.
        e = metrics.radiosity_errors(two_triangles([(1, 1, 1), (1.3, 1, 1)]), reference)
        self.assertAlmostEqual(e.l1, 0.6 / 9.0)
        self.assertAlmostEqual(e.l2, math.sqrt(0.18 / 9.0))
        self.assertEqual(metrics.radiosity_errors(reference, reference).l1, 0.0)

    def test_reference_noise_and_emitters_left_out(self):
        reference = two_triangles([(1, 1, 1), (10, 10, 10)])
        add(reference, "RadiosityStandardError", [(0.01, 0.01, 0.01), (0.0, 0.0, 0.0)])
        add(reference, "Emission", [(0, 0, 0), (9, 9, 9)])
        result = two_triangles([(1.3, 1, 1), (10, 10, 10)])
        e = metrics.radiosity_errors(result, reference)
        self.assertAlmostEqual(e.l1, 0.3 / (3 + 60))
        self.assertAlmostEqual(e.reference_noise_l1, math.sqrt(2 / math.pi) * 0.03 / 63)
        self.assertAlmostEqual(e.reference_noise_l2, math.sqrt(3 * 1e-4) / math.sqrt(3 + 600))
        walls = metrics.radiosity_errors(result, reference, exclude_emitters="Emission")
        self.assertAlmostEqual(walls.l1, 0.1)
        self.assertAlmostEqual(walls.l2, math.sqrt(0.09 / 3))

    def test_region_means(self):
        # Both faces face +z. One grid cell: one region, whose means are (1 * 1.3 + 2 * 1) / 3 = 1.1
        # against 1 in channel 0: L1 = 0.1 / 3, L2 = 0.1 / sqrt(3).
        reference = two_triangles([(1, 1, 1), (1, 1, 1)])
        add(reference, "RadiosityStandardError", [(0.03, 0.03, 0.03), (0.0, 0.0, 0.0)])
        result = two_triangles([(1.3, 1, 1), (1, 1, 1)])
        one = metrics.grid_regions(reference, cells=1)
        self.assertEqual(len(set(one.tolist())), 1)
        e = metrics.radiosity_errors(result, reference, regions=one)
        self.assertAlmostEqual(e.l1, 0.1 / 3.0)
        self.assertAlmostEqual(e.l2, 0.1 / math.sqrt(3.0))
        # The region mean's standard error is 1 * 0.03 / 3 = 0.01 in each channel.
        self.assertAlmostEqual(e.reference_noise_l1, math.sqrt(2.0 / math.pi) * 0.01)
        self.assertAlmostEqual(e.reference_noise_l2, 0.01)
        # Cubes of 1.5 (bounds 3 x 2): the centroids (1/3, 2/3) and (7/3, 4/3) fall apart, as faces.
        two = metrics.grid_regions(reference, cells=2)
        self.assertEqual(len(set(two.tolist())), 2)
        self.assertAlmostEqual(metrics.radiosity_errors(result, reference, regions=two).l1,
                               metrics.radiosity_errors(result, reference).l1)
        # A face turned over gets a region of its own even in the same cube.
        flipped = two_triangles([(1, 1, 1), (1, 1, 1)])
        turned = vtkCellArray()
        turned.InsertNextCell(3, [0, 1, 2])
        turned.InsertNextCell(3, [1, 4, 3])
        flipped.SetPolys(turned)
        self.assertEqual(len(set(metrics.grid_regions(flipped, cells=1).tolist())), 2)
        with self.assertRaises(metrics.MetricsError):
            metrics.radiosity_errors(result, reference, regions=one[:1])

    def test_mismatches_are_refused(self):
        reference = two_triangles([(1, 1, 1), (1, 1, 1)])
        with self.assertRaisesRegex(metrics.MetricsError, "2 faces and the reference 8"):
            metrics.radiosity_errors(reference, meshes.grid(2))
        moved = two_triangles([(1, 1, 1), (1, 1, 1)])
        moved.GetPoints().SetPoint(4, 3, 5, 0)
        with self.assertRaisesRegex(metrics.MetricsError, "1 of 2 faces differ in area"):
            metrics.radiosity_errors(moved, reference)
        with self.assertRaisesRegex(metrics.MetricsError, "no cell array 'Irradiance'"):
            metrics.radiosity_errors(reference, reference, array="Irradiance")
        with self.assertRaisesRegex(metrics.MetricsError, "zero everywhere"):
            dark = two_triangles([(0, 0, 0), (0, 0, 0)])
            metrics.radiosity_errors(dark, dark)


class ImageErrors(unittest.TestCase):
    def test_rmse_and_psnr(self):
        a = image(4, 4)
        b = image(4, 4, {5: (110, 150, 200)})  # one channel of one pixel off by 10
        e = metrics.image_errors(a, b)
        rmse = math.sqrt(100 / (16 * 3))
        self.assertEqual(e.pixels, 16)
        self.assertAlmostEqual(e.rmse, rmse)
        self.assertAlmostEqual(e.psnr, 20 * math.log10(255 / rmse))
        self.assertEqual(metrics.image_errors(a, a).psnr, math.inf)
        with self.assertRaisesRegex(metrics.MetricsError, "differ in size"):
            metrics.image_errors(a, image(4, 5))


class CompareCommand(unittest.TestCase):
    def command(self, *args):
        return subprocess.run([sys.executable, "-m", "fcr", "compare", *args], capture_output=True, text=True)

    def test_meshes_and_images(self):
        with tempfile.TemporaryDirectory() as tmp:
            reference = meshes.write_vtp(two_triangles([(1, 1, 1), (1, 1, 1)]), os.path.join(tmp, "reference.vtp"))
            result = meshes.write_vtp(two_triangles([(1.3, 1, 1), (1, 1, 1)]), os.path.join(tmp, "result.vtp"))
            done = self.command(result, reference)
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertIn("2 faces, 'Radiosity' relative L1 0.0333, L2 0.1000", done.stdout)
            other = meshes.write_vtp(meshes.grid(2), os.path.join(tmp, "grid.vtp"))
            refused = self.command(other, reference)
            self.assertEqual(refused.returncode, 1)
            self.assertIn("error: the result has 8 faces and the reference 2", refused.stderr)
            pictures = []
            for name, data in (("a.png", image(4, 4)), ("b.png", image(4, 4, {5: (110, 150, 200)}))):
                writer = vtkPNGWriter()
                writer.SetFileName(os.path.join(tmp, name))
                writer.SetInputData(data)
                writer.Write()
                pictures.append(os.path.join(tmp, name))
            done = self.command(*pictures)
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertIn("16 pixels, RMSE 1.443 (of 255), PSNR 44.94 dB", done.stdout)


if __name__ == "__main__":
    unittest.main()
