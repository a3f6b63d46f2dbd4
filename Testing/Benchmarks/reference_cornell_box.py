"""/usr/bin/python3 Testing/Benchmarks/reference_cornell_box.py [--paths 64,256,1024,4096] [--out DIR] [--png]

The Monte Carlo reference on the Cornell box (Data/cornell_box.vtp) at several path counts per
face: seconds, rays, and the mean standard error relative to the mean radiosity; then the error
of the solver's default result (as `python3 -m fcr solve` computes it) against the reference
with the most paths, next to that reference's own noise. Prints a Markdown table and writes
reference-cornell-box.csv (Documentation/reference.md quotes a run). With --png (needs an X
server: xvfb-run -a), also pictures of the solve and of each reference from the Cornell box camera
at the exposure of the reference with the most paths, and their RMSE and PSNR against that one's.
PYTHONPATH=build/python.
"""
import argparse
import csv
import os
import subprocess
import sys
import time

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy

from fcr import files, metrics, vtkRadiosityReference
from fcr.rendering import _cell_areas

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def reference(mesh, paths, threads):
    r = vtkRadiosityReference()
    r.SetInputData(mesh)
    r.SetPathsPerFace(paths)
    r.SetNumberOfThreads(threads)
    r.Update()
    return r.GetOutput()


def compare_pictures(solve, outputs, out):
    from fcr import rendering

    best = max(outputs)
    exposure = rendering.radiosity_exposure(outputs[best])
    pictures = {}
    for name, mesh in [("solve", solve)] + [(f"reference_{p}", m) for p, m in sorted(outputs.items())]:
        pictures[name] = os.path.join(out, f"cornell_box_{name}.png")
        rendering.save_png(rendering.radiosity_scene(mesh, rendering.CORNELL_BOX_CAMERA, exposure=exposure),
                           pictures[name])
    for name, path in pictures.items():
        if name != f"reference_{best}":
            e = metrics.image_errors(path, pictures[f"reference_{best}"])
            print(f"picture of the {name} against the reference at {best} (exposure {exposure:.4g}): "
                  f"RMSE {e.rmse:.2f} of 255, PSNR {e.psnr:.2f} dB")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--paths", default="64,256,1024,4096")
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--out", default=".")
    parser.add_argument("--png", action="store_true", help="also compare pictures (needs an X server)")
    args = parser.parse_args()
    mesh_file = os.path.join(SOURCE, "Data", "cornell_box.vtp")
    mesh = files.read_mesh(mesh_file)
    os.makedirs(args.out, exist_ok=True)
    solved = os.path.join(args.out, "cornell_box_solve.vtp")
    start = time.monotonic()
    subprocess.run([sys.executable, "-m", "fcr", "solve", mesh_file, "-o", solved, "-q"], check=True)
    solve_seconds = time.monotonic() - start
    solve = files.read_mesh(solved)
    areas = _cell_areas(mesh)
    rows = []
    outputs = {}
    for paths in [int(p) for p in args.paths.split(",")]:
        out = reference(mesh, paths, args.threads)
        outputs[paths] = out
        fd = out.GetFieldData()
        b = vtk_to_numpy(out.GetCellData().GetArray("Radiosity"))
        se = vtk_to_numpy(out.GetCellData().GetArray("RadiosityStandardError"))
        relative = float((areas[:, None] * se).sum() / (areas[:, None] * b).sum())
        errors = metrics.radiosity_errors(solve, out)
        walls = metrics.radiosity_errors(solve, out, exclude_emitters="Emission")
        row = dict(paths=paths, seconds=fd.GetArray("RadiosityReferenceSeconds").GetValue(0),
                   rays=fd.GetArray("RadiosityReferenceRays").GetValue(0), relative_standard_error=relative,
                   solver_l1=errors.l1, solver_l2=errors.l2, noise_l1=errors.reference_noise_l1,
                   noise_l2=errors.reference_noise_l2, solver_l1_walls=walls.l1, solver_l2_walls=walls.l2,
                   noise_l1_walls=walls.reference_noise_l1, noise_l2_walls=walls.reference_noise_l2)
        rows.append(row)
        print(row, flush=True)
        files.write_mesh(out, os.path.join(args.out, f"cornell_box_reference_{paths}.vtp"))
    with open(os.path.join(args.out, "reference-cornell-box.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(f"\nsolver default: {solve_seconds:.2f} s for `fcr solve` (hierarchy, solve, writing)\n")
    print("| paths per face | seconds | rays | mean standard error / mean radiosity | solver L1 (noise) | "
          "solver L2 (noise) | solver L1, emitters left out (noise) | solver L2, emitters left out (noise) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print(f"| {r['paths']} | {r['seconds']:.1f} | {r['rays'] / 1e6:.1f} M | {r['relative_standard_error']:.4f} | "
              f"{r['solver_l1']:.4f} ({r['noise_l1']:.4f}) | {r['solver_l2']:.4f} ({r['noise_l2']:.4f}) | "
              f"{r['solver_l1_walls']:.4f} ({r['noise_l1_walls']:.4f}) | "
              f"{r['solver_l2_walls']:.4f} ({r['noise_l2_walls']:.4f}) |")
    if args.png:
        compare_pictures(solve, outputs, args.out)
    # What a smoke run checks: errors fall with more paths, and the solve is not far off.
    errors = [r["relative_standard_error"] for r in rows]
    if not all(0.0 < b < a for a, b in zip(errors, errors[1:])) or not rows[-1]["solver_l1_walls"] < 0.5:
        print("error: the standard error does not fall with the paths, or the solver is more than 50% off")
        return 1
    # Two references against the best: their difference is noise only, of the size predicted.
    best = max(outputs)
    for paths, out in sorted(outputs.items()):
        if paths != best:
            e = metrics.radiosity_errors(out, outputs[best])
            print(f"reference at {paths} against the one at {best}: L1 {e.l1:.4f}, L2 {e.l2:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
