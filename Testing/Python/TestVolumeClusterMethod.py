"""vtkVectorRadiositySolve with Method VolumeCluster (HRVC): no hierarchy needed, the Cornell box
close to the default face cluster result, only volume clusters and
faces in Transport Elements, its statistics, and TransferMode Scalar warned about."""
import os
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from fcr import files, metrics, vtkVectorRadiositySolve

from pipelines import solve, statistic, with_hierarchy

SOURCE = os.environ.get("FCR_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

# Measured on the Cornell box at the default Epsilon 1e-4 against a 1,024-path Monte Carlo reference
# (emitters left out, its own noise 0.017): VolumeCluster L1 0.091, FaceCluster 0.082; between the
# two 0.081. Deterministic: a bound a little above.
L1_BETWEEN_METHODS = 0.1


class VolumeCluster(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.box = files.read_mesh(os.path.join(SOURCE, "Data", "cornell_box.vtp"))
        cls.cluster, _ = solve(with_hierarchy(cls.box))
        cls.volume, cls.messages = solve(cls.box, Method=vtkVectorRadiositySolve.VOLUME_CLUSTER)
        cls.out = cls.volume.GetOutput()

    def test_cornell_box_close_to_face_cluster(self):
        self.assertEqual(self.messages.errors + self.messages.warnings, [])
        e = metrics.radiosity_errors(self.out, self.cluster.GetOutput(), exclude_emitters="Emission")
        print(f"VolumeCluster against FaceCluster on the Cornell box: L1 {e.l1:.4f}, L2 {e.l2:.4f} "
              f"({statistic(self.out, 'Links')} links against {statistic(self.cluster.GetOutput(), 'Links')})")
        self.assertLess(e.l1, L1_BETWEEN_METHODS)
        b = vtk_to_numpy(self.out.GetCellData().GetArray("Radiosity"))
        h = vtk_to_numpy(self.out.GetCellData().GetArray("Irradiance"))
        rho = vtk_to_numpy(self.box.GetCellData().GetArray("Reflectance"))
        emission = vtk_to_numpy(self.box.GetCellData().GetArray("Emission"))
        np.testing.assert_allclose(b, emission + rho * h, rtol=1e-9, atol=1e-9)

    def test_statistics_and_elements(self):
        self.assertEqual(statistic(self.out, "Method"), vtkVectorRadiositySolve.VOLUME_CLUSTER)
        self.assertEqual(statistic(self.cluster.GetOutput(), "Method"), vtkVectorRadiositySolve.FACE_CLUSTER)
        self.assertEqual(statistic(self.out, "FaceClusterElements"), 0)
        self.assertGreater(statistic(self.out, "VolumeClusterElements"), self.box.GetNumberOfCells() // 2)
        self.assertGreater(statistic(self.out, "FacePushes"), 0)
        self.assertEqual(statistic(self.cluster.GetOutput(), "FacePushes"), 0)
        self.assertEqual(statistic(self.out, "Converged"), 1)
        elements = self.volume.GetOutputDataObject(1)
        kinds = set(vtk_to_numpy(elements.GetCellData().GetArray("ElementKind")).tolist())
        self.assertTrue(kinds <= {0, 2, 3}, kinds)
        self.assertEqual(self.volume.GetMethodAsString(), "VolumeCluster")

    def test_scalar_transfer_is_warned_about(self):
        solver, messages = solve(self.box, quiet=True, Method=vtkVectorRadiositySolve.VOLUME_CLUSTER,
                                 TransferMode=vtkVectorRadiositySolve.SCALAR, Epsilon=1e-2)
        self.assertTrue(any("TransferMode applies to Method FaceCluster only" in m for m in messages.warnings),
                        messages.warnings)
        self.assertIsNotNone(solver.GetOutput().GetCellData().GetArray("Radiosity"))


if __name__ == "__main__":
    unittest.main()
