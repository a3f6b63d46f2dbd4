"""Space-filling and disconnected geometry (issue 6), the face cluster paper's stated weakness: a
pile of separate pebbles (vtkRadiositySceneSource) and a "tree" of randomly oriented small
triangles in a closed room (meshes.tree_in_room). Face cluster radiosity may lose its speed
advantage there, but must not be less accurate than hierarchical radiosity with volume
clustering (Method VolumeCluster): both at the default Epsilon, against a Monte Carlo reference
(vtkRadiosityReference, 256 paths per face, emitters left out)."""
import os
import unittest

from fcr import metrics, vtkRadiosityReference, vtkVectorRadiositySolve
from fcr.scenes import make_scene

import meshes
from pipelines import solve, statistic, with_hierarchy

# Measured (errors are deterministic; the reference's own noise L1 0.017 / 0.018), with the form
# factor closure (which counts only the lit sides of one-sided faces as enclosing):
#   pebbles (300, 4,000 faces):   FaceCluster L1 0.082, VolumeCluster 0.093 (L2 0.121, 0.122)
#   tree (2,000 leaves, 2,768 faces): FaceCluster L1 0.037, VolumeCluster 0.041 (L2 0.076, 0.076)
# since scattered receivers are calibrated on their samples' clipped cosines (LinkEstimator.cxx,
# ScatteredNormalLength); before, VolumeCluster 0.141 (L2 0.622) and 0.043 (0.116), FaceCluster
# on the tree 0.042 (0.106).
# (before the closure 0.046 and 0.048; with a closure that took the leaves' backs for enclosing
# walls, 0.088 and 0.078: this test found that).
BOUNDS = {"pebbles": 0.10, "tree": 0.06}
L2_BOUNDS = {"pebbles": 0.14, "tree": 0.09}  # the tree's overlit leaves gave 0.106
MARGIN = 0.005  # FaceCluster may trail VolumeCluster by this much at most


def scene(name):
    if name == "tree":
        return meshes.tree_in_room(2000)
    source = make_scene("pebbles", faces=4000, pebbles=300)
    source.Update()
    return source.GetOutput()


class SpaceFilling(unittest.TestCase):
    def check(self, name):
        mesh = scene(name)
        reference = vtkRadiosityReference()
        reference.SetInputData(mesh)
        reference.SetPathsPerFace(256)
        reference.Update()
        face_cluster, _ = solve(with_hierarchy(mesh))
        volume_cluster, _ = solve(mesh, Method=vtkVectorRadiositySolve.VOLUME_CLUSTER)
        errors = {}
        for method, solver in (("FaceCluster", face_cluster), ("VolumeCluster", volume_cluster)):
            e = metrics.radiosity_errors(solver.GetOutput(), reference.GetOutput(), exclude_emitters="Emission")
            errors[method] = e
            print(f"{name} ({mesh.GetNumberOfCells()} faces), {method}: L1 {e.l1:.4f}, L2 {e.l2:.4f} "
                  f"(reference noise L1 {e.reference_noise_l1:.4f}); {statistic(solver.GetOutput(), 'Links')} links")
        self.assertLess(errors["FaceCluster"].l1, BOUNDS[name])
        self.assertLess(errors["FaceCluster"].l2, L2_BOUNDS[name])
        self.assertLessEqual(errors["FaceCluster"].l1, errors["VolumeCluster"].l1 + MARGIN)
        self.assertLessEqual(errors["FaceCluster"].l2, errors["VolumeCluster"].l2 + MARGIN)

    def test_pebbles(self):
        self.check("pebbles")

    def test_tree(self):
        self.check("tree")

    def test_closed_pebbles_carry_their_own_light(self):
        """Data/pebbles_300.vtp decimated to 13,324 triangles (as cost_against_polygons.py --mesh
        does): some pebbles' face clusters close so exactly that their normal sum was rounding
        error (|S| = 1e-17 A), and the radiosity their power vector carried, P^T S / |S|^2, came to
        3e14 where their faces had 0.05. Through the cluster's self link the closure lit the pile
        thousands of times brighter than its lamp, and the refinement chased that light: 95,479
        elements, 2.8M links, 12.8 s (2,233 at 3,997 triangles, 1,765 at 39,972). A cluster under
        |S| = 0.05 A now carries its scalar mean: 2,709 elements. Checked: the element count, and
        every face's radiosity within what the brightest lamp and reflectance allow, e / (1 - rho)."""
        import numpy
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from fcr import files

        original = files.read_mesh(os.path.join(os.environ["FCR_SOURCE_DIR"], "Data", "pebbles_300.vtp"))
        mesh, _ = meshes.decimate(original, original, 13324)
        self.assertEqual(mesh.GetNumberOfCells(), 13322)  # as measured; another VTK may decimate otherwise
        solver, messages = solve(with_hierarchy(mesh))
        self.assertEqual(messages.errors, [])
        output = solver.GetOutput()
        elements = statistic(output, "Elements")
        cells = output.GetCellData()
        radiosity = vtk_to_numpy(cells.GetArray("Radiosity"))
        emission = vtk_to_numpy(cells.GetArray("Emission"))
        reflectance = vtk_to_numpy(cells.GetArray("Reflectance"))
        brightest = emission.max() / (1.0 - reflectance.max())
        print(f"decimated pebbles ({mesh.GetNumberOfCells()} faces): {elements} elements, "
              f"{statistic(output, 'Links')} links, brightest face {radiosity.max():.4g} (bound {brightest:.4g})")
        self.assertLess(elements, 10000)
        self.assertLessEqual(float(numpy.max(radiosity)), brightest)


if __name__ == "__main__":
    unittest.main()
