"""Regression images of lit scenes, compared by VTK's image comparison (vtkTesting) with baselines in
Testing/Data/Baseline/ that were looked at before they were committed:

- CornellBoxPoints.png: the published Cornell box (Data/cornell_box.vtp) through the three filters
  with default settings, RadiosityColor drawn smoothly: red and green walls bleeding onto the
  blocks, soft shadows, crisp corners.
- CornellBoxRefined.png: the same box with one pair of triangles per quad
  (Data/cornell_box_coarse.vtp), drawn as the solver's refined mesh (vtkRadiosityToPoints with
  RefinedMesh on): the blocks' shadows inside the floor's two triangles, no cracks.
- MuseumPoints.png: the finely tessellated object scene, the museum of vtkRadiositySceneSource at
  100k faces (subdivided bunnies, a polygonised podium, a displaced stone floor): skylight, a lamp,
  the red wall bleeding onto the floor, the flagstones' shades; no dark seams at the walls' feet.

Needs an X server (ctest runs under xvfb-run). `--write-baselines DIR` writes the pictures there
instead, to be looked at before they replace the baselines."""
import os
import sys
import unittest

from fcr import rendering

import meshes
from images import lit_image_error
from pipelines import solve, to_points, with_hierarchy

SOURCE = os.environ.get("FCR_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BASELINES = os.path.join(SOURCE, "Testing", "Data", "Baseline")
# vtkImageDifference's thresholded error with a per-pixel threshold of 8 (summed over R, G, B;
# vtkTesting's 105 passes any smooth change of the lighting: see images.lit_image_error). 0 for
# identical renderings. Measured here against the default Cornell box: another Seed 0.15, the
# exposure 5% higher 0.0, 10% higher 2.4, Epsilon 3e-4 3.5, Epsilon 1e-3 152; the coarse box
# unrefined against its refined baseline 3111.
PIXEL_THRESHOLD = 8
THRESHOLD = 1.0
SIZE = (400, 400)


def lit_points(name, **point_properties):
    if isinstance(name, str):
        mesh = meshes.read_vtp(os.path.join(meshes.DATA, name))
    else:  # a scene of vtkRadiositySceneSource: (name, faces)
        from fcr.scenes import make_scene

        source = make_scene(name[0], faces=name[1])
        source.Update()
        mesh = source.GetOutput()
    solver, messages = solve(with_hierarchy(mesh), **point_properties.pop("solver", {}))
    assert not messages.errors, messages.errors
    filt, messages = to_points(solver.GetOutput(), **point_properties)
    assert not messages.errors, messages.errors
    return filt.GetOutput()


def window(points, camera=rendering.CORNELL_BOX_CAMERA):
    return rendering.point_colour_scene(points, camera, size=SIZE)


# The museum seen from its front right corner (as Documentation/images/museum.png).
MUSEUM_CAMERA = rendering.Camera((11.0, 2.3, 0.4), (-4.8, -1.5, 4.2), (0.0, 1.0, 0.0), 65.0)


PICTURES = {
    "CornellBoxPoints.png": lambda: window(lit_points("cornell_box.vtp")),
    "CornellBoxRefined.png": lambda: window(lit_points("cornell_box_coarse.vtp", RefinedMesh=True)),
    "MuseumPoints.png": lambda: window(lit_points(("museum", 100_000)), MUSEUM_CAMERA),
}


def compare(window, name):
    """(passed, error) of the window against the baseline `name`; on failure the rendering and
    the difference are written beside the temporary files, to be looked at."""
    import tempfile

    from vtkmodules.vtkIOImage import vtkPNGWriter

    error, image, difference = lit_image_error(window, os.path.join(BASELINES, name), PIXEL_THRESHOLD)
    if error > THRESHOLD:
        for suffix, data in (("", image), (".diff", difference)):
            writer = vtkPNGWriter()
            writer.SetFileName(os.path.join(tempfile.gettempdir(), name.replace(".png", suffix + ".png")))
            writer.SetInputData(data)
            writer.Write()
    return error <= THRESHOLD, error


class RadiosityImages(unittest.TestCase):
    def check(self, name):
        passed, error = compare(PICTURES[name](), name)
        print(f"{name}: image difference {error:.3f} (threshold {THRESHOLD})")
        self.assertTrue(passed, f"the rendering differs from the baseline {name} by {error}")

    def test_cornell_box_points(self):
        self.check("CornellBoxPoints.png")

    def test_cornell_box_refined(self):
        self.check("CornellBoxRefined.png")

    def test_museum_points(self):
        self.check("MuseumPoints.png")

    def test_comparison_catches_the_unrefined_mesh(self):
        # Guard against a comparison that passes anything: the coarse box without its sub-faces.
        passed, error = compare(window(lit_points("cornell_box_coarse.vtp")), "CornellBoxRefined.png")
        print(f"unrefined against the refined baseline: {error:.1f}")
        self.assertFalse(passed)
        self.assertGreater(error, 100 * THRESHOLD)

    def test_comparison_catches_a_coarser_solution(self):
        passed, error = compare(window(lit_points("cornell_box.vtp", solver={"Epsilon": 1e-3})), "CornellBoxPoints.png")
        print(f"Epsilon 1e-3 against the default's baseline: {error:.1f}")
        self.assertFalse(passed)
        self.assertGreater(error, 10 * THRESHOLD)


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--write-baselines":
        os.makedirs(sys.argv[2], exist_ok=True)
        for name, make in PICTURES.items():
            rendering.save_png(make(), os.path.join(sys.argv[2], name))
            print(f"wrote {os.path.join(sys.argv[2], name)}")
    else:
        unittest.main()
