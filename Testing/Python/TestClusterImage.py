"""Regression image: the bunny's face clusters at a 60-cluster cut, neighbours in different colours, compared
with Testing/Data/Baseline/BunnyClusters.png by VTK's image comparison (vtkTesting).

Needs an X server (ctest runs under xvfb-run). With --write-baseline PATH the picture is written
there instead, to be looked at before it replaces the baseline."""
import os
import sys
import unittest

from fcr import rendering, vtkFaceClusterHierarchy

import meshes
from images import image_error

SOURCE = os.environ.get("FCR_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BASELINE = os.path.join(SOURCE, "Testing", "Data", "Baseline", "BunnyClusters.png")
# vtkTesting's error (vtkImageDifference summed over the image, after its small-shift search) is
# 0 for identical renderings. Measured here against the 60-cluster baseline: the 61-cut scores
# 2105, the 59-cut 3141, the 40-cut 4215. VTK's own default threshold, 10, tolerates
# rasterisation noise and rejects these changes of the clustering.
THRESHOLD = 10.0


def render_window(cluster_count=60):
    hierarchy = vtkFaceClusterHierarchy()
    hierarchy.SetInputData(meshes.bunny())
    hierarchy.SetClusterCount(cluster_count)
    hierarchy.Update()
    return rendering.cluster_scene(hierarchy.GetOutput(), size=(400, 400))


class ClusterImage(unittest.TestCase):
    def test_matches_baseline(self):
        passed, error = image_error(render_window(), BASELINE, THRESHOLD)
        print(f"image difference {error:.3f} (threshold {THRESHOLD})")
        self.assertTrue(passed, f"the rendering differs from {BASELINE} by {error}")

    def test_comparison_catches_a_different_clustering(self):
        # Guard against a comparison that passes anything.
        with meshes.quiet_pipeline():
            passed, error = image_error(render_window(cluster_count=59), BASELINE, THRESHOLD)
        self.assertFalse(passed)
        self.assertGreater(error, 3 * THRESHOLD)


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--write-baseline":
        rendering.save_png(render_window(), sys.argv[2])
        print(f"wrote {sys.argv[2]}")
    else:
        unittest.main()
