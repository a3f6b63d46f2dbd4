"""vtkVectorRadiositySolve with Method Progressive: the Cornell box close to the default face
cluster result, its statistics, an empty Transport Elements output, no hierarchy needed, and
bad settings refused or warned about."""
import os
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from fcr import files, metrics, vtkVectorRadiositySolve

import meshes
from pipelines import check_progress_rises, solve, statistic, update_aborting, with_hierarchy

SOURCE = os.environ.get("FCR_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

STATISTICS = ["Method", "Converged", "Shots", "UnshotFraction", "RaysCast", "SetupSeconds", "ShootSeconds",
              "EmittedPower", "AbsorbedPower", "EnergyResidual"]

# Measured: L1 0.103, L2 0.108 between Progressive shot to 10% unshot and FaceCluster's default
# on the Cornell box (emitters left out); against the Monte Carlo reference, Progressive at 10%
# (4 rays) is 0.126 off, FaceCluster 0.081 (Documentation/methods.md). Deterministic: a bound a little above.
L1_BOUND = 0.12


class Progressive(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.box = files.read_mesh(os.path.join(SOURCE, "Data", "cornell_box.vtp"))
        cls.prepared = with_hierarchy(cls.box)
        cls.cluster, _ = solve(cls.prepared)
        # Shooting to 10% unshot with one visibility ray per receiver: about 9000 shots, 25 s.
        cls.progressive, cls.messages = solve(cls.box, Method=vtkVectorRadiositySolve.PROGRESSIVE,
                                              ProgressiveTolerance=0.1, VisibilityRays=1)
        cls.out = cls.progressive.GetOutput()

    def test_cornell_box_close_to_face_cluster(self):
        self.assertEqual(self.messages.errors + self.messages.warnings, [])
        e = metrics.radiosity_errors(self.out, self.cluster.GetOutput(), exclude_emitters="Emission")
        print(f"Progressive against FaceCluster on the Cornell box: L1 {e.l1:.4f}, L2 {e.l2:.4f} "
              f"({statistic(self.out, 'Shots')} shots, {statistic(self.out, 'ShootSeconds'):.2f} s)")
        self.assertLess(e.l1, L1_BOUND)
        self.assertLess(e.l2, L1_BOUND)
        b = vtk_to_numpy(self.out.GetCellData().GetArray("Radiosity"))
        h = vtk_to_numpy(self.out.GetCellData().GetArray("Irradiance"))
        rho = vtk_to_numpy(self.box.GetCellData().GetArray("Reflectance"))
        emission = vtk_to_numpy(self.box.GetCellData().GetArray("Emission"))
        np.testing.assert_allclose(b, emission + rho * h, rtol=1e-12, atol=1e-12)

    def test_statistics_and_outputs(self):
        fd = self.out.GetFieldData()
        names = sorted(fd.GetArrayName(i) for i in range(fd.GetNumberOfArrays())
                       if fd.GetArrayName(i).startswith("RadiositySolve"))
        self.assertEqual(names, sorted("RadiositySolve" + s for s in STATISTICS))
        self.assertEqual(statistic(self.out, "Method"), vtkVectorRadiositySolve.PROGRESSIVE)
        self.assertEqual(statistic(self.cluster.GetOutput(), "Method"), vtkVectorRadiositySolve.FACE_CLUSTER)
        self.assertEqual(statistic(self.out, "Converged"), 1)
        self.assertLessEqual(statistic(self.out, "UnshotFraction"), 0.1)
        self.assertGreater(statistic(self.out, "Shots"), 10)
        self.assertGreater(statistic(self.out, "RaysCast"), statistic(self.out, "Shots"))
        self.assertEqual(self.progressive.GetOutputDataObject(1).GetNumberOfCells(), 0, "Transport Elements is empty")
        self.assertEqual(self.out.GetNumberOfCells(), self.box.GetNumberOfCells())

    def test_settings_refused_or_warned(self):
        lit = meshes.lit_sphere(12)
        _, messages = solve(lit, quiet=True, Method=3)
        self.assertTrue(any("Unknown Method 3" in m for m in messages.errors), messages.errors)
        solver, messages = solve(lit, quiet=True, Method=vtkVectorRadiositySolve.PROGRESSIVE, TwoSided=True)
        self.assertTrue(any("TwoSided applies to Method FaceCluster only" in m for m in messages.warnings))
        self.assertIsNotNone(solver.GetOutput().GetCellData().GetArray("Radiosity"))
        solver, messages = solve(lit, quiet=True, Method=vtkVectorRadiositySolve.PROGRESSIVE, MaximumShots=3,
                                 ProgressiveTolerance=1e-6)
        self.assertTrue(any("stopped at MaximumShots 3" in m for m in messages.warnings), messages.warnings)
        self.assertEqual(statistic(solver.GetOutput(), "Shots"), 3)
        self.assertEqual(statistic(solver.GetOutput(), "Converged"), 0)

    def test_progress_and_abort(self):
        lit = meshes.lit_sphere(12)
        solver = vtkVectorRadiositySolve()
        solver.SetMethodToProgressive()
        solver.SetInputData(lit)
        check_progress_rises(self, solver)
        aborting = vtkVectorRadiositySolve()
        aborting.SetMethodToProgressive()
        aborting.SetInputData(lit)
        messages = update_aborting(aborting)
        self.assertTrue(any("aborted" in m for m in messages.warnings), messages.warnings)
        self.assertEqual(aborting.GetOutput().GetNumberOfCells(), 0)


if __name__ == "__main__":
    unittest.main()
