"""Mesh files: .obj with its .mtl (Kd -> Reflectance, Ke -> Emission), PLY colours and STL read
into the solver's arrays; .ply and .glb written with vertex colours and read back by VTK's own
readers."""
import os
import tempfile
import unittest

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOGeometry import vtkGLTFReader
from vtkmodules.vtkIOPLY import vtkPLYReader

import meshes
from fcr import files, gltf, materials


def cells(mesh, name):
    array = mesh.GetCellData().GetArray(name)
    return None if array is None else vtk_to_numpy(array)


class ObjWithMaterials(unittest.TestCase):
    def test_kd_and_ke_become_reflectance_and_emission(self):
        with tempfile.TemporaryDirectory() as tmp:
            meshes.write_text(os.path.join(tmp, "room.mtl"), "# a comment\nnewmtl red\nKd 0.6 0.05 0.05\nKs 0.1 0.1 0.1\n"
                       "newmtl white\nKd 0.75  # Kd with one value is grey\nnewmtl lamp\nKd 0.8 0.8 0.8\nKe 17 12 4\n")
            names = ["red", "white", "white", "white", "lamp", "red"]
            obj = meshes.cube_room_obj(os.path.join(tmp, "room.obj"), 2, lambda side: names[side])
            mesh = files.read_mesh(obj)
            self.assertEqual(mesh.GetNumberOfCells(), 24)
            notes = materials.add_materials(mesh, obj)
            self.assertEqual(notes, ["Reflectance from the diffuse colour Kd of 3 materials in room.mtl",
                                     "Emission from the emission Ke of 1 material (lamp: 4 of 24 faces emit)"])
            reflectance, emission = cells(mesh, "Reflectance"), cells(mesh, "Emission")
            side = numpy.repeat(numpy.arange(6), 4)
            expected = {"red": (0.6, 0.05, 0.05), "white": (0.75, 0.75, 0.75), "lamp": (0.8, 0.8, 0.8)}
            for k in range(6):
                # The first side's faces too: VTK 9.2's reader calls them NO_MATERIAL (see materials.py).
                numpy.testing.assert_allclose(reflectance[side == k], [expected[names[k]]] * 4)
                numpy.testing.assert_allclose(emission[side == k], [(17, 12, 4) if names[k] == "lamp" else (0, 0, 0)] * 4)

    def test_missing_kd_and_library_are_clear(self):
        with tempfile.TemporaryDirectory() as tmp:
            meshes.write_text(os.path.join(tmp, "room.mtl"), "newmtl wall\nKd 0.5 0.5 0.5\nnewmtl glass\nNs 90\n")
            obj = meshes.cube_room_obj(os.path.join(tmp, "room.obj"), 1, lambda side: "glass" if side == 3 else "wall")
            with self.assertRaisesRegex(materials.MaterialError,
                                        r"1 of 6 faces have no reflectance \(materials without a Kd line: glass\)"):
                materials.add_materials(files.read_mesh(obj), obj)
            mesh = files.read_mesh(obj)
            notes = materials.add_materials(mesh, obj, default_reflectance=0.3)
            self.assertIn("Reflectance 0.3 (grey, --default-reflectance) for 1 of 6 faces", notes)
            self.assertAlmostEqual(float(cells(mesh, "Reflectance")[3, 1]), 0.3)
            self.assertIsNone(cells(mesh, "Emission"))  # no Ke anywhere: no Emission array
            obj = meshes.cube_room_obj(os.path.join(tmp, "lost.obj"), 1, lambda side: "wall", mtllib="missing.mtl")
            with self.assertRaisesRegex(materials.MaterialError, "missing.mtl, which does not exist"):
                materials.add_materials(files.read_mesh(obj), obj)
            meshes.write_text(os.path.join(tmp, "bad.mtl"), "newmtl wall\nKd spectral wall.rfl\n")
            obj = meshes.cube_room_obj(os.path.join(tmp, "bad.obj"), 1, lambda side: "wall", mtllib="bad.mtl")
            with self.assertRaisesRegex(materials.MaterialError, r"bad.mtl, line 2: expected 'Kd r g b'"):
                materials.add_materials(files.read_mesh(obj), obj)

    def test_arrays_already_present_are_kept(self):
        with tempfile.TemporaryDirectory() as tmp:
            mesh = meshes.lit_sphere(8, reflectance=0.25)
            self.assertEqual(materials.add_materials(mesh, os.path.join(tmp, "sphere.vtp")), [])
            self.assertTrue(numpy.all(cells(mesh, "Reflectance") == 0.25))


class ColoursAndStl(unittest.TestCase):
    PLY = ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
           "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 2\n"
           "property list uchar int vertex_indices\n{face}end_header\n"
           "0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 255 255 255\n{faces}")

    def test_ply_face_colours_become_reflectance(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = meshes.write_text(os.path.join(tmp, "f.ply"), self.PLY.format(
                face="property uchar red\nproperty uchar green\nproperty uchar blue\n",
                faces="3 0 1 2 188 0 255\n3 0 2 3 128 128 128\n"))
            mesh = files.read_mesh(path)
            notes = materials.add_materials(mesh, path)
            self.assertEqual(notes, ["Reflectance from the cell colours RGB (sRGB decoded, capped at 0.95)"])
            # sRGB 188 is linear 0.5029, 128 is 0.2159; 255 (1.0) is capped.
            numpy.testing.assert_allclose(cells(mesh, "Reflectance"), [[0.5029, 0, 0.95], [0.2159] * 3], atol=1e-4)

    def test_ply_vertex_colours_are_averaged_over_each_face(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = meshes.write_text(os.path.join(tmp, "v.ply"), self.PLY.format(face="", faces="3 0 1 2\n3 0 2 3\n"))
            mesh = files.read_mesh(path)
            self.assertIn("point colours RGB", materials.add_materials(mesh, path)[0])
            numpy.testing.assert_allclose(cells(mesh, "Reflectance"), [[1 / 3] * 3, [2 / 3, 1 / 3, 2 / 3]])

    def test_stl_has_no_materials_and_takes_the_default(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = meshes.write_stl(meshes.grid(3), os.path.join(tmp, "grid.stl"))
            mesh = files.read_mesh(path)
            self.assertEqual(mesh.GetNumberOfCells(), 18)
            self.assertEqual(materials.add_materials(mesh, path), [])
            self.assertIsNone(cells(mesh, "Reflectance"))
            materials.add_materials(mesh, path, default_reflectance=0.4)
            self.assertTrue(numpy.all(cells(mesh, "Reflectance") == 0.4))


def coloured_sphere():
    """A UV sphere (482 points) with a uint8 RGB point array RadiosityColor that differs per point."""
    source = vtkSphereSource()
    source.SetThetaResolution(24)
    source.SetPhiResolution(22)
    source.Update()
    mesh = source.GetOutput()
    ids = numpy.arange(mesh.GetNumberOfPoints())
    colours = numpy.stack([ids % 256, (7 * ids) % 256, 255 - ids % 256], axis=1).astype(numpy.uint8)
    array = numpy_to_vtk(colours, deep=1)
    array.SetName("RadiosityColor")
    mesh.GetPointData().AddArray(array)
    return mesh, colours


class Writing(unittest.TestCase):
    def test_ply_vertex_colours_round_trip(self):
        mesh, colours = coloured_sphere()
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "sphere.ply")
            files.write_mesh(mesh, path)
            reader = vtkPLYReader()
            reader.SetFileName(path)
            reader.Update()
            back = reader.GetOutput()
            self.assertEqual((back.GetNumberOfPoints(), back.GetNumberOfCells()),
                             (mesh.GetNumberOfPoints(), mesh.GetNumberOfCells()))
            numpy.testing.assert_array_equal(vtk_to_numpy(back.GetPointData().GetArray("RGB")), colours)

    def test_glb_round_trip_and_structure(self):
        mesh, colours = coloured_sphere()
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "sphere.glb")
            files.write_mesh(mesh, path)
            document, binary = gltf.read_chunks(path)
            primitive = document["meshes"][0]["primitives"][0]
            self.assertEqual(set(primitive["attributes"]), {"POSITION", "NORMAL", "COLOR_0"})
            self.assertEqual(document["extensionsUsed"], ["KHR_materials_unlit"])
            self.assertIn("KHR_materials_unlit", document["materials"][primitive["material"]]["extensions"])
            # glTF 2.0's rules a viewer relies on: accessors aligned to their component size, vertex
            # attributes in 4-byte elements, everything inside the binary chunk.
            sizes = {5121: 1, 5123: 2, 5125: 4, 5126: 4}
            for accessor in document["accessors"]:
                view = document["bufferViews"][accessor["bufferView"]]
                offset = view["byteOffset"] + accessor.get("byteOffset", 0)
                self.assertEqual(offset % sizes[accessor["componentType"]], 0, accessor)
                self.assertLessEqual(view["byteOffset"] + view["byteLength"], len(binary))
            colour = document["accessors"][primitive["attributes"]["COLOR_0"]]
            self.assertEqual((colour["componentType"], colour["type"]), (5126, "VEC3"))

            reader = vtkGLTFReader()
            reader.SetFileName(path)
            reader.Update()
            blocks = reader.GetOutput().NewIterator()
            blocks.InitTraversal()
            back = blocks.GetCurrentDataObject()
            self.assertEqual((back.GetNumberOfPoints(), back.GetNumberOfCells()),
                             (mesh.GetNumberOfPoints(), mesh.GetNumberOfCells()))
            numpy.testing.assert_allclose(vtk_to_numpy(back.GetPoints().GetData()),
                                          vtk_to_numpy(mesh.GetPoints().GetData()), atol=1e-6)
            normals = vtk_to_numpy(back.GetPointData().GetArray("NORMAL"))
            numpy.testing.assert_allclose(numpy.linalg.norm(normals, axis=1), 1.0, atol=1e-5)
            # Outward on the sphere: along the position.
            positions = vtk_to_numpy(back.GetPoints().GetData())
            self.assertGreater(numpy.min(numpy.sum(normals * positions, axis=1) / numpy.linalg.norm(positions, axis=1)),
                               0.95)
            # The colours went in linear; encoded back to sRGB they are the bytes they were.
            linear = vtk_to_numpy(back.GetPointData().GetArray("COLOR_0"))
            encoded = numpy.where(linear <= 0.0031308, 12.92 * linear, 1.055 * numpy.power(linear, 1 / 2.4) - 0.055)
            numpy.testing.assert_array_equal(numpy.rint(255 * encoded).astype(numpy.uint8), colours)

    def test_unknown_output_format(self):
        mesh, _ = coloured_sphere()
        with self.assertRaisesRegex(files.MeshFileError, r"cannot write '.gltf'; writable are .vtp, .vtk, .ply, .glb"):
            files.write_mesh(mesh, "sphere.gltf")


if __name__ == "__main__":
    unittest.main()
