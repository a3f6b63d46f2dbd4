"""python3 -m fcr: help, the hierarchy and solve commands with their progress reports, the solve's
pictures (need an X server: ctest runs under xvfb-run), and clear errors."""
import os
import subprocess
import sys
import tempfile
import unittest

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import meshes

SOURCE = os.environ.get("FCR_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BUNNY = os.path.join(SOURCE, "Data", "bunny.vtp")
CORNELL_BOX = os.path.join(SOURCE, "Data", "cornell_box.vtp")


def fcr(*args):
    return subprocess.run([sys.executable, "-m", "fcr", *args], capture_output=True, text=True, timeout=120)


class CommandLine(unittest.TestCase):
    def test_help(self):
        result = fcr("--help")
        self.assertEqual(result.returncode, 0)
        self.assertIn("hierarchy", result.stdout)
        self.assertIn("solve", result.stdout)
        result = fcr("hierarchy", "--help")
        self.assertEqual(result.returncode, 0)
        for option in ("--clusters", "--png", "--shape-weight", "--balance-weight", "--size-weight", "--coverage-weight"):
            self.assertIn(option, result.stdout)
        result = fcr("solve", "--help")
        self.assertEqual(result.returncode, 0)
        for option in ("--elements", "--reflectance", "--emission", "--epsilon", "--samples", "--two-sided",
                       "--transfer", "--threads", "--seed", "--max-iterations", "--clusters", "--png",
                       "--elements-png", "--camera", "--exposure", "--points", "--feature-angle", "--ply", "--glb",
                       "--default-reflectance", "--fast-ray-scene"):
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
        import math

        with tempfile.TemporaryDirectory() as tmp:
            mesh = meshes.grid(2)
            mesh.GetPoints().SetPoint(4, math.nan, 0.5, 0.0)
            bad = meshes.write_vtp(mesh, os.path.join(tmp, "nan.vtp"))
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


class SolveCommand(unittest.TestCase):
    def test_solve_writes_radiosity_and_reports(self):
        with tempfile.TemporaryDirectory() as tmp:
            scene = meshes.write_vtp(meshes.lit_sphere(40), os.path.join(tmp, "sphere.vtp"))  # 1,520 triangles
            output, elements = os.path.join(tmp, "lit.vtp"), os.path.join(tmp, "elements.vtp")
            result = fcr("solve", scene, "-o", output, "--elements", elements)
            self.assertEqual(result.returncode, 0, result.stderr)
            summary = result.stdout.splitlines()[0]
            for text in ("1520 faces", "hierarchy", "solve", "refine", "gather", "push-pull", "elements", "leaves",
                         "links", "energy residual", output):
                self.assertIn(text, summary)
            self.assertIn("Radiosity solve: 100%", result.stderr)
            lit = meshes.read_vtp(output)
            radiosity = lit.GetCellData().GetArray("Radiosity")
            self.assertEqual(radiosity.GetNumberOfTuples(), 1520)
            low, high = radiosity.GetRange(0)
            self.assertTrue(1.8 < low <= high < 2.2, (low, high))  # e / (1 - rho) = 2
            self.assertIsNotNone(lit.GetFieldData().GetArray("RadiositySolveEnergyResidual"))
            self.assertIsNotNone(lit.GetFieldData().GetArray("FaceClusterHierarchyTopology"))
            self.assertGreater(meshes.read_vtp(elements).GetNumberOfCells(), 0)
            # The solved file brings its hierarchy, which is reused; the options reach the solver.
            again = os.path.join(tmp, "again.vtp")
            result = fcr("solve", output, "-o", again, "-q", "--two-sided", "--transfer", "scalar")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertEqual(result.stderr, "")
            self.assertIsNotNone(meshes.read_vtp(again).GetCellData().GetArray("RadiosityBack"))
            fast = os.path.join(tmp, "fast.vtp")
            result = fcr("solve", output, "-o", fast, "-q", "--fast-ray-scene", "--epsilon", "0.05")
            self.assertEqual(result.returncode, 0, result.stderr)
            fields = meshes.read_vtp(fast).GetFieldData()
            self.assertLess(fields.GetArray("RadiositySolveRaysCast").GetValue(0), 4 * 1520)
            self.assertEqual(fields.GetArray("RadiositySolveRaySceneRebuildSeconds").GetValue(0), 0.0)

    def test_other_array_names(self):
        with tempfile.TemporaryDirectory() as tmp:
            mesh = meshes.inward_sphere(30)
            meshes.add_uniform_cell_array(mesh, "albedo", 0.3, components=1)
            meshes.add_uniform_cell_array(mesh, "lamps", 1.0, components=1)
            scene = meshes.write_vtp(mesh, os.path.join(tmp, "sphere.vtp"))
            result = fcr("solve", scene, "-o", os.path.join(tmp, "lit.vtp"), "-q")
            self.assertEqual(result.returncode, 1)
            self.assertIn("no cell array 'Reflectance'", result.stderr)
            self.assertIn("no cell array 'Emission'", result.stderr)
            result = fcr("solve", scene, "-o", os.path.join(tmp, "lit.vtp"), "-q", "--reflectance", "albedo",
                         "--emission", "lamps")
            self.assertEqual(result.returncode, 0, result.stderr)

    def test_mesh_without_materials_is_a_clear_error(self):
        with tempfile.TemporaryDirectory() as tmp:
            output = os.path.join(tmp, "o.vtp")
            result = fcr("solve", BUNNY, "-o", output)
            self.assertEqual(result.returncode, 1)
            self.assertIn("has no cell array 'Reflectance'", result.stderr)
            self.assertIn("--reflectance and --emission", result.stderr)
            self.assertNotIn("Traceback", result.stderr)
            self.assertFalse(os.path.exists(output))

    def test_obj_with_mtl_lights_a_closed_room(self):
        import numpy
        from vtkmodules.util.numpy_support import vtk_to_numpy

        with tempfile.TemporaryDirectory() as tmp:
            # Every wall emits 1 and reflects (0.5, 0.25, 0) under two names: B = e / (1 - rho) = (2, 4/3, 1).
            meshes.write_text(os.path.join(tmp, "room.mtl"), "newmtl paint\nKd 0.5 0.25 0\nKe 1 1 1\n"
                              "newmtl same_paint\nKd 0.5 0.25 0\nKe 1 1 1\n")
            room = meshes.cube_room_obj(os.path.join(tmp, "room.obj"), 4, lambda side: ("paint", "same_paint")[side % 2])
            output = os.path.join(tmp, "room.ply")
            result = fcr("solve", room, "-o", output, "-q", "--ply", os.path.join(tmp, "again.ply"))
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("materials: Reflectance from the diffuse colour Kd of 2 materials in room.mtl", result.stdout)
            self.assertIn("materials: Emission from the emission Ke of 2 materials (paint, same_paint: 96 of 96 faces "
                          "emit)", result.stdout)
            self.assertIn(f"192 faces", result.stdout)  # the quads, triangulated
            self.assertIn("vertex radiosity:", result.stdout)  # .ply turns --points on
            from vtkmodules.vtkIOPLY import vtkPLYReader

            for path in (output, os.path.join(tmp, "again.ply")):
                reader = vtkPLYReader()
                reader.SetFileName(path)
                reader.Update()
                colours = vtk_to_numpy(reader.GetOutput().GetPointData().GetArray("RGB")).astype(float)
                self.assertEqual(reader.GetOutput().GetNumberOfCells(), 192)
                # Uniform light: every vertex the same colour, red brightest, blue darkest.
                self.assertLess(numpy.ptp(colours, axis=0).max(), 3)
                self.assertTrue(colours[0, 0] > colours[0, 1] > colours[0, 2], colours[0])
            lit = os.path.join(tmp, "room.vtp")
            result = fcr("solve", room, "-o", lit, "-q")
            self.assertEqual(result.returncode, 0, result.stderr)
            radiosity = vtk_to_numpy(meshes.read_vtp(lit).GetCellData().GetArray("Radiosity"))
            numpy.testing.assert_allclose(radiosity.mean(axis=0), (2.0, 4.0 / 3.0, 1.0), rtol=0.01)
            numpy.testing.assert_allclose(radiosity, numpy.broadcast_to((2.0, 4.0 / 3.0, 1.0), radiosity.shape),
                                          rtol=0.03)

    def test_files_without_materials_say_how_to_add_them(self):
        with tempfile.TemporaryDirectory() as tmp:
            stl = meshes.write_stl(meshes.inward_sphere(12), os.path.join(tmp, "sphere.stl"))
            result = fcr("solve", stl, "-o", os.path.join(tmp, "o.vtp"), "-q")
            self.assertEqual(result.returncode, 1)
            for text in ("no cell array 'Reflectance'", "no cell array 'Emission'", "save the mesh as .vtp or .vtk",
                         ".mtl giving Kd and, for the lights, Ke", "--default-reflectance R"):
                self.assertIn(text, result.stderr)
            result = fcr("solve", stl, "-o", os.path.join(tmp, "o.vtp"), "-q", "--default-reflectance", "0.5")
            self.assertEqual(result.returncode, 1)
            self.assertIn("materials: Reflectance 0.5 (grey, --default-reflectance) for 120 of 120 faces", result.stdout)
            self.assertIn("has no cell array 'Emission'", result.stderr)
            self.assertNotIn("--default-reflectance R", result.stderr)
            result = fcr("solve", stl, "-o", os.path.join(tmp, "o.vtp"), "-q", "--default-reflectance", "1")
            self.assertEqual(result.returncode, 2)
            self.assertIn("expected a reflectance in [0, 1), not '1'", result.stderr)
            meshes.write_text(os.path.join(tmp, "room.mtl"), "newmtl wall\nKd 0.5 0.5 0.5\n")
            room = meshes.cube_room_obj(os.path.join(tmp, "room.obj"), 1, lambda side: "wall")
            result = fcr("solve", room, "-o", os.path.join(tmp, "o.vtp"), "-q")
            self.assertEqual(result.returncode, 1)
            self.assertIn("no cell array 'Emission'", result.stderr)
            self.assertIn("the lights an emission 'Ke r g b'", result.stderr)
            result = fcr("solve", room, "-o", os.path.join(tmp, "o.gltf"), "-q")
            self.assertEqual(result.returncode, 2)
            self.assertIn("cannot write '.gltf'", result.stderr)

    def test_bad_reflectance_is_an_error_exit(self):
        with tempfile.TemporaryDirectory() as tmp:
            mesh = meshes.lit_sphere(30)
            mesh.GetCellData().GetArray("Reflectance").SetComponent(5, 0, 1.0)
            scene = meshes.write_vtp(mesh, os.path.join(tmp, "sphere.vtp"))
            output = os.path.join(tmp, "o.vtp")
            result = fcr("solve", scene, "-o", output, "-q")
            self.assertEqual(result.returncode, 1)
            self.assertIn("error: Reflectance must be below 1", result.stderr)
            self.assertIn(f"1 of {mesh.GetNumberOfCells()} faces", result.stderr)
            self.assertFalse(os.path.exists(output))


def read_png(path):
    """The PNG as a (rows, columns, 3) uint8 array, top row first."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    columns, rows, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(rows, columns, -1)
    return pixels[::-1, :, :3]


class WholeJob(unittest.TestCase):
    def test_one_command_writes_vtp_ply_glb_and_png(self):
        import numpy
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkIOGeometry import vtkGLTFReader
        from vtkmodules.vtkIOPLY import vtkPLYReader

        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "box")
            result = fcr("solve", CORNELL_BOX, "-o", out)
            self.assertEqual(result.returncode, 0, result.stderr)
            summary = result.stdout.splitlines()[0]
            for text in ("9470 faces", "hierarchy", "solve", "elements", "links", "energy residual",
                         f"-> {out}.vtp, {out}.ply, {out}.glb"):
                self.assertIn(text, summary)
            self.assertIn(f"-> {out}.png", result.stdout)
            self.assertIn("Radiosity solve: 100%", result.stderr)
            points = meshes.read_vtp(out + ".vtp")
            self.assertEqual((points.GetNumberOfPoints(), points.GetNumberOfCells()), (5230, 9470))
            colours = vtk_to_numpy(points.GetPointData().GetArray("RadiosityColor"))
            self.assertIsNotNone(points.GetCellData().GetArray("Radiosity"))
            reader = vtkPLYReader()
            reader.SetFileName(out + ".ply")
            reader.Update()
            self.assertEqual((reader.GetOutput().GetNumberOfPoints(), reader.GetOutput().GetNumberOfCells()), (5230, 9470))
            numpy.testing.assert_array_equal(vtk_to_numpy(reader.GetOutput().GetPointData().GetArray("RGB")), colours)
            reader = vtkGLTFReader()
            reader.SetFileName(out + ".glb")
            reader.Update()
            blocks = reader.GetOutput().NewIterator()
            blocks.InitTraversal()
            glb = blocks.GetCurrentDataObject()
            self.assertEqual((glb.GetNumberOfPoints(), glb.GetNumberOfCells()), (5230, 9470))
            self.assertEqual(glb.GetPointData().GetArray("COLOR_0").GetNumberOfTuples(), 5230)
            image = read_png(out + ".png").astype(float)
            red = image[300:500, 40:140].reshape(-1, 3).mean(axis=0)
            self.assertGreater(red[0], 2 * red[1], red)


class SolvePictures(unittest.TestCase):
    def test_cornell_box_pictures(self):
        import numpy

        with tempfile.TemporaryDirectory() as tmp:
            radiosity, elements = os.path.join(tmp, "radiosity.png"), os.path.join(tmp, "elements.png")
            result = fcr("solve", CORNELL_BOX, "-o", os.path.join(tmp, "lit.vtp"), "-q", "--png", radiosity,
                         "--elements-png", elements)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn(f"the published Cornell box camera) -> {radiosity}", result.stdout)
            self.assertIn(f"the published Cornell box camera) -> {elements}", result.stdout)
            image = read_png(radiosity).astype(float)
            self.assertEqual(image.shape, (800, 800, 3))
            # The published camera: red wall on the left, green on the right, the light at the top.
            red = image[300:500, 40:140].reshape(-1, 3).mean(axis=0)
            green = image[300:500, 660:760].reshape(-1, 3).mean(axis=0)
            self.assertGreater(red[0], 2 * red[1], red)
            self.assertGreater(green[1], 1.3 * green[0], green)
            self.assertGreater(red[0], green[0] + 40, (red, green))
            self.assertGreater(green[1], red[1] + 40, (red, green))
            self.assertGreater(image[105:122, 350:450].min(), 240)  # the light saturates to white
            back_wall = image[150:300, 300:500].mean()
            self.assertTrue(60 < back_wall < 230, back_wall)  # exposed for the walls
            self.assertLess(image[5:10, 5:795].max(), 1)  # black beyond the box's front opening
            # The elements: many colours of the palette, outlines in dark lines, a dark background rim.
            image = read_png(elements)
            self.assertEqual(image.shape, (800, 800, 3))
            self.assertGreater(len(numpy.unique(image.reshape(-1, 3), axis=0)), 40)
            self.assertGreater(numpy.mean(image.max(axis=2) < 40), 0.02)

    def test_cornell_box_points(self):
        import numpy

        with tempfile.TemporaryDirectory() as tmp:
            flat, smooth = os.path.join(tmp, "flat.png"), os.path.join(tmp, "smooth.png")
            output = os.path.join(tmp, "points.vtp")
            result = fcr("solve", CORNELL_BOX, "-o", os.path.join(tmp, "lit.vtp"), "-q", "--png", flat)
            self.assertEqual(result.returncode, 0, result.stderr)
            result = fcr("solve", CORNELL_BOX, "-o", output, "-q", "--points", "--png", smooth)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("vertex radiosity: 5230 points (from 5230)", result.stdout)
            self.assertIn("smooth RadiosityColor (exposure", result.stdout)
            self.assertIn(f"the published Cornell box camera) -> {smooth}", result.stdout)
            points = meshes.read_vtp(output)
            self.assertEqual(points.GetNumberOfCells(), 9470)
            colours = points.GetPointData().GetArray("RadiosityColor")
            self.assertEqual((colours.GetDataTypeAsString(), colours.GetNumberOfComponents()), ("unsigned char", 3))
            self.assertIsNotNone(points.GetCellData().GetArray("Radiosity"))
            image = read_png(smooth).astype(float)
            red = image[300:500, 40:140].reshape(-1, 3).mean(axis=0)
            green = image[300:500, 660:760].reshape(-1, 3).mean(axis=0)
            self.assertGreater(red[0], 2 * red[1], red)
            self.assertGreater(green[1], 1.3 * green[0], green)
            self.assertGreater(image[105:122, 350:450].min(), 240)  # the light saturates to white

            # Smoother than one flat colour per face: neighbouring pixels on the back wall differ less.
            def roughness(picture):
                wall = picture[150:300, 300:500].mean(axis=2)
                return numpy.abs(numpy.diff(wall, axis=0)).mean() + numpy.abs(numpy.diff(wall, axis=1)).mean()

            rough, soft = roughness(read_png(flat).astype(float)), roughness(image)
            print(f"back wall roughness: flat faces {rough:.3f}, vertex colours {soft:.3f}")
            # Measured: flat 0.705, vertex colours 0.638 (0.74 and 0.62 before the reflection
            # weights; the flat faces' steps are small since the clustering's costs are rounded;
            # an unsmoothed picture scores the same as flat).
            self.assertLess(soft, 0.95 * rough)

    def test_progressive_method(self):
        import numpy
        from vtkmodules.util.numpy_support import vtk_to_numpy

        with tempfile.TemporaryDirectory() as tmp:
            # Inside a closed sphere of uniform rho 0.5 and emission 1: B = 2 (lit_sphere's defaults).
            scene = meshes.write_vtp(meshes.lit_sphere(12), os.path.join(tmp, "sphere.vtp"))
            lit = os.path.join(tmp, "lit.vtp")
            result = fcr("solve", scene, "-o", lit, "-q", "--method", "progressive", "--progressive-tolerance", "0.01")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("progressive radiosity", result.stdout)
            self.assertRegex(result.stdout, r"\d+ shots, \d+ rays, unshot 0\.0\d+ of the emitted power")
            b = vtk_to_numpy(meshes.read_vtp(lit).GetCellData().GetArray("Radiosity")).mean()
            print(f"progressive, closed sphere: mean radiosity {b:.4f} (exact 2, 1% of the power left unshot)")
            self.assertAlmostEqual(b / 2.0, 1.0, delta=0.02)
            result = fcr("solve", scene, "-o", lit, "-q", "--method", "progressive", "--elements-png",
                         os.path.join(tmp, "e.png"))
            self.assertEqual(result.returncode, 1)
            self.assertIn("no transport elements", result.stderr)

    def test_picture_options(self):
        with tempfile.TemporaryDirectory() as tmp:
            scene = meshes.write_vtp(meshes.lit_sphere(20), os.path.join(tmp, "sphere.vtp"))
            picture = os.path.join(tmp, "sphere.png")
            result = fcr("solve", scene, "-o", os.path.join(tmp, "lit.vtp"), "-q", "--png", picture,
                         "--exposure", "0.25")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("exposure 0.25, a camera fitting the mesh", result.stdout)
            # B = 2 everywhere (within the solver's error): 0.5 linear, sRGB 188, where the inside of the far
            # half is seen (the near half turns its back to the camera and is culled).
            centre = read_png(picture)[400, 400].astype(int)
            self.assertTrue(all(abs(c - 188) <= 8 for c in centre), centre)
            result = fcr("solve", scene, "-o", os.path.join(tmp, "lit.vtp"), "-q", "--png", picture,
                         "--camera", "0,0,5,0,0,-1,0,1,0,30")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("the given camera", result.stdout)
            for bad in ("1,2,3", "0,0,5,0,0,0,0,1,0,30", "0,0,5,0,1,0,0,2,0,30", "cornel"):
                result = fcr("solve", scene, "-o", os.path.join(tmp, "lit.vtp"), "-q", "--camera", bad)
                self.assertEqual(result.returncode, 2)
                self.assertIn("argument --camera", result.stderr)


if __name__ == "__main__":
    unittest.main()
