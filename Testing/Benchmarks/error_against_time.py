"""/usr/bin/python3 Testing/Benchmarks/error_against_time.py [--scenes cornell_box,bunny_box,museum] [--out Documentation] [--cache DIR] ...
   /usr/bin/python3 Testing/Benchmarks/error_against_time.py --mesh MY_SCENE.obj [--out DIR] ...

Error against time, issue 5's first chart, on each of --scenes (benchmark_scenes.py: the Cornell
box, the bunny in a finely tessellated Cornell box, the museum): face cluster radiosity (Method
FaceCluster) at a sweep of Epsilon, volume clustering (Method VolumeCluster, HRVC, when the build
has it) at a sweep of Epsilon, and progressive radiosity (Method Progressive) at a sweep of
ProgressiveTolerance, each timed (the median wall time of --runs updates of
vtkVectorRadiositySolve, a single one for settings slower than --single-run-above seconds; the
hierarchy, which FaceCluster needs and the others do not, is built once and its time written
apart) and measured against a Monte Carlo reference (vtkRadiosityReference, the scene's paths per
face; cached in --cache, since it takes minutes): the area-weighted relative L1 and L2 of the
radiosity with the emitters left out (fcr.metrics.radiosity_errors), per face and over the regions
of a fixed grid (fcr.metrics.grid_regions), and with --images the RMSE and PSNR of a picture from
the scene's camera against the reference's picture. Writes error-against-time-SCENE.csv to --out
and error_against_time_SCENE.png to --out/images (the settings run replace the rows of the same
method and value in an existing CSV, so methods and settings can be added one at a time), and
prints per scene the table of the fastest setting of each method that reaches each error in the
scene's targets (Documentation/methods.md quotes runs). --side-by-side ROUNDS then times the
settings that table pairs in turn, one solve each per round, and prints the median of the
rounds' ratios: the settings a minute apart in the sweep can meet the machine in different
states. PYTHONPATH=build/python; matplotlib
(python3-matplotlib) draws the charts; --images needs an X server (xvfb-run -a).

--mesh charts a scene of your own instead: any mesh file `python3 -m fcr solve` reads, with its
materials as that command takes them (cell arrays --reflectance and --emission, an .obj's .mtl, or
--default-reflectance), named after the file (MY_SCENE: error-against-time-MY_SCENE.csv), measured
with the sweeps of OWN_SCENE_SWEEP unless --epsilons and the like say otherwise, its pictures from
--camera (by default one fitted to its bounds); its CSV and chart go to the current directory unless --out says
where (never into Documentation/ by default).
"""
import argparse
import csv
import os
import statistics
import sys
import time

from typing import NamedTuple

import benchmark_scenes
from fcr import cli, files, metrics, vtkFaceClusterHierarchy, vtkRadiosityReference, vtkVectorRadiositySolve
from fcr.messages import MessageCollector

SOURCE = benchmark_scenes.SOURCE
# The methods and their accuracy knob, in the charts' order; a method the build lacks is skipped.
KNOBS = {"FaceCluster": "Epsilon", "VolumeCluster": "Epsilon", "Progressive": "ProgressiveTolerance"}
METHODS = {name: getattr(vtkVectorRadiositySolve, constant) for name, constant in
           (("FaceCluster", "FACE_CLUSTER"), ("VolumeCluster", "VOLUME_CLUSTER"), ("Progressive", "PROGRESSIVE"))
           if hasattr(vtkVectorRadiositySolve, constant)}


class Sweep(NamedTuple):
    """What a scene is measured with: the knob values of each method, the reference's paths per
    face, the grid of the region metric, the metric and the targets of the table, and a cap on
    Progressive's shots (0 none) that keeps its runs affordable on large scenes."""
    make: object
    values: dict
    paths: int
    grid: int
    table_metric: str
    targets: tuple
    maximum_shots: int = 0


# Both Epsilon sweeps start denser where the coarse answers lie: a factor of 3 between settings
# there hid the fastest setting to reach an error (on the bunny box FaceCluster's region L1 is
# 0.19 at 1e-2, 0.17 at 8e-3 in 4% more time, 0.13 at 3e-3), for both methods alike.
COARSE = (3e-2, 2e-2, 1e-2, 7e-3, 5e-3, 3e-3)

SWEEPS = {
    "cornell_box": Sweep(benchmark_scenes.cornell_box,
                         {"FaceCluster": COARSE + (1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6),
                          "VolumeCluster": COARSE + (1e-3, 3e-4, 1e-4, 3e-5, 1e-5),
                          "Progressive": (5e-1, 3e-1, 1e-1, 3e-2, 1e-2)},
                         4096, 8, "l1", (0.2, 0.1, 0.05, 0.03)),
    "bunny_box": Sweep(benchmark_scenes.bunny_box,
                       {"FaceCluster": COARSE + (1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6),
                        "VolumeCluster": COARSE + (1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6),
                        "Progressive": (5e-1, 4.5e-1, 4e-1, 3.5e-1, 3e-1, 2.5e-1, 2e-1, 1.5e-1)},
                       512, 8, "region_l1", (0.2, 0.1, 0.05, 0.03), maximum_shots=40000),
    "museum": Sweep(benchmark_scenes.museum,
                    {"FaceCluster": COARSE + (1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6),
                     "VolumeCluster": COARSE + (1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6),
                     "Progressive": (5e-1, 3e-1, 1e-1, 3e-2, 1e-2)},
                    2048, 8, "l1", (0.2, 0.1, 0.05, 0.03)),
}


# A scene of the user's own (--mesh): sweeps that reach from a coarse answer to a few percent in
# minutes on a scene of some 10k to 100k faces; Progressive capped (more tightly than on the bunny box), since its
# cost grows with the square of the faces; errors of region means, robust to the reference's noise.
OWN_SCENE_SWEEP = dict(values={"FaceCluster": (1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5),
                               "VolumeCluster": (1e-2, 3e-3, 1e-3, 3e-4, 1e-4),
                               "Progressive": (5e-1, 3e-1, 1e-1)},
                       paths=256, grid=8, table_metric="region_l1", targets=(0.2, 0.1, 0.05, 0.03),
                       maximum_shots=6000)


def numbers(text):
    return [float(v) for v in text.split(",") if v]


def cached_reference(scene, mesh, paths, seed, threads, cache, fingerprint=""):
    """The Monte Carlo reference with `paths` per face, read from `cache` when computed before."""
    key = f"_{fingerprint}" if fingerprint else ""
    path = os.path.join(cache, f"{scene}_{mesh.GetNumberOfCells()}{key}_reference_{paths}_seed{seed}.vtp")
    if os.path.isfile(path):
        print(f"reference: {path} (cached)", flush=True)
        return files.read_mesh(path)
    reference = vtkRadiosityReference()
    reference.SetInputData(mesh)
    reference.SetPathsPerFace(paths)
    reference.SetSeed(seed)
    reference.SetNumberOfThreads(threads)
    start = time.monotonic()
    messages = MessageCollector(reference)
    reference.Update()
    if messages.errors:
        raise benchmark_scenes.SceneError(f"vtkRadiosityReference refused it: {messages.errors[0]}")
    print(f"reference: {paths} paths per face in {time.monotonic() - start:.1f} s -> {path}", flush=True)
    os.makedirs(cache, exist_ok=True)
    files.write_mesh(reference.GetOutput(), path)
    return reference.GetOutput()


def statistic(data, name):
    array = data.GetFieldData().GetArray("RadiositySolve" + name)
    return array.GetValue(0) if array is not None else None


def run(method, knob, value, hierarchy_output, threads, runs, single_above, maximum_shots, time_limit, stepped):
    """Median wall and CPU seconds (all threads) of `runs` solves (one only when it takes more
    than `single_above` seconds), how many ran, and the last solve's output. `maximum_shots`
    caps Progressive, `time_limit` (seconds) the refinement of the others (0: no cap), `stepped`
    switches their SteppedRefinement on."""
    seconds, cpu = [], []
    while len(seconds) < runs and not (seconds and seconds[0] > single_above):
        solver = vtkVectorRadiositySolve()
        solver.SetInputData(hierarchy_output)
        solver.SetMethod(METHODS[method])
        getattr(solver, "Set" + knob)(value)
        solver.SetNumberOfThreads(threads)
        if method == "Progressive":
            solver.SetMaximumShots(maximum_shots)
        else:
            solver.SetTimeLimit(time_limit)
            solver.SetSteppedRefinement(stepped)
        start, start_cpu = time.monotonic(), time.process_time()
        messages = MessageCollector(solver)
        solver.Update()
        if messages.errors:
            raise benchmark_scenes.SceneError(f"{method} refused it: {messages.errors[0]}")
        seconds.append(time.monotonic() - start)
        cpu.append(time.process_time() - start_cpu)
    return statistics.median(seconds), statistics.median(cpu), len(seconds), solver.GetOutput()


METRIC_NAMES = {"l1": "L1", "l2": "L2", "region_l1": "region L1", "region_l2": "region L2"}


def fastest_table(rows, targets, metric="l1"):
    """Markdown: per target error (`metric`, a CSV column), the fastest setting of each method
    that reaches it."""
    methods = [m for m in KNOBS if any(r["method"] == m for r in rows)]
    others = [m for m in methods if m != "FaceCluster"] if "FaceCluster" in methods else []
    other = "l2" if metric == "l1" else "region_l2" if metric == "region_l1" else "l1"
    lines = [f"| {METRIC_NAMES[metric]} at most (emitters left out) | " + " | ".join(methods) + " | "
             + " | ".join(f"FaceCluster faster than {m} by" for m in others) + " |",
             "| --- |" + " --- |" * (len(methods) + len(others))]
    for target in targets:
        cells, best = [], {}
        for method in methods:
            reached = [r for r in rows if r["method"] == method and r.get(metric) is not None and r[metric] <= target]
            if reached:
                best[method] = min(reached, key=lambda r: r["seconds"])
                b = best[method]
                cells.append(f"{b['knob']} {b['value']:g}: {b['seconds']:.2f} s ({METRIC_NAMES[metric]} "
                             f"{b[metric]:.4f}, {METRIC_NAMES[other]} {b[other]:.4f})")
            else:
                cells.append("not reached in the sweep")
        for method in others:
            if "FaceCluster" in best and method in best:
                ratio = best[method]["seconds"] / best["FaceCluster"]["seconds"]
                cells.append(f"{ratio:.0f}x" if ratio >= 100 else f"{ratio:.3g}x")
            else:
                cells.append("-" if "FaceCluster" in best else "FaceCluster not there")
        lines.append(f"| {target:g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def side_by_side_pairs(rows, targets, metric, single_above):
    """The pairs of settings the table compares, FaceCluster's first, for each target and other
    method: "reach" (each the fastest setting to reach the target) and "match" (the other's
    fastest to reach it against FaceCluster's fastest with an error no larger than that
    setting's). Settings slower than `single_above` seconds are left out."""
    def fastest(method, bound):
        reached = [r for r in rows if r["method"] == method and r.get(metric) is not None and r[metric] <= bound
                   and r["seconds"] <= single_above]
        return min(reached, key=lambda r: r["seconds"]) if reached else None

    pairs = []
    for target in targets:
        for method in [m for m in KNOBS if m != "FaceCluster" and any(r["method"] == m for r in rows)]:
            other = fastest(method, target)
            if other is None:
                continue
            for kind, bound in (("reach", target), ("match", other[metric])):
                pairs.append(dict(target=target, kind=kind, face=fastest("FaceCluster", bound), other=other))
    return pairs


def side_by_side(pairs, hierarchy_output, args, maximum_shots):
    """Times each pair's two settings in turn, one solve each per round (the order alternating),
    so that both meet the same state of the machine; the median of the rounds' ratios."""
    settings = {}
    for pair in pairs:
        for row in (pair["face"], pair["other"]):
            if row is not None:
                settings[(row["method"], row["value"])] = row
    seconds = {key: [] for key in settings}
    keys = list(settings)
    for round_ in range(args.side_by_side):
        for key in (keys if round_ % 2 == 0 else reversed(keys)):
            method, value = key
            took, _, _, _ = run(method, KNOBS[method], value, hierarchy_output, args.threads, 1, args.single_run_above,
                                maximum_shots, args.time_limit, args.stepped_refinement)
            seconds[key].append(took)
    lines = [f"Side by side, {args.side_by_side} rounds (one solve of each setting per round; median seconds, median "
             f"and range of the rounds' ratios):",
             "| target | pairing | FaceCluster | other | FaceCluster faster by (median of rounds) | range |",
             "| --- | --- | --- | --- | --- | --- |"]
    results = []
    for pair in pairs:
        other = (pair["other"]["method"], pair["other"]["value"])
        if pair["face"] is None:
            lines.append(f"| {pair['target']:g} | {pair['kind']} | no setting in the sweep | {other[0]} "
                         f"{KNOBS[other[0]]} {other[1]:g} | - | - |")
            continue
        face = (pair["face"]["method"], pair["face"]["value"])
        ratios = [o / f for o, f in zip(seconds[other], seconds[face])]
        result = dict(pair, ratio=statistics.median(ratios), low=min(ratios), high=max(ratios),
                      face_seconds=statistics.median(seconds[face]), other_seconds=statistics.median(seconds[other]))
        results.append(result)
        lines.append(f"| {pair['target']:g} | {pair['kind']} | Epsilon {face[1]:g}: {result['face_seconds']:.4f} s | "
                     f"{other[0]} {KNOBS[other[0]]} {other[1]:g}: {result['other_seconds']:.3f} s | "
                     f"{result['ratio']:.3g}x | {result['low']:.3g}x to {result['high']:.3g}x |")
    print("\n".join(lines) + "\n", flush=True)
    return results


def chart(rows, reference_row, path, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [("l1", "relative L1 per face"), ("l2", "relative L2 per face")]
    if reference_row.get("region_l1") is not None:
        grid = int(reference_row["grid"])
        panels += [("region_l1", f"relative L1 of region means ({grid}^3 grid x 6 directions)"),
                   ("region_l2", f"relative L2 of region means ({grid}^3 grid x 6 directions)")]
    if reference_row.get("image_rmse") is not None:
        panels += [("image_rmse", "RMSE of the picture against the reference's, of 255"),
                   ("image_psnr", "PSNR of the picture against the reference's, dB")]
    figure, axes = plt.subplots(len(panels) // 2, 2, figsize=(12, 5 * (len(panels) // 2)), squeeze=False)
    styles = {"FaceCluster": ("tab:blue", "o"), "VolumeCluster": ("tab:green", "^"), "Progressive": ("tab:orange", "s")}
    for axis, (error, label) in zip(axes.flat, panels):
        for method, (colour, marker) in styles.items():
            points = [r for r in rows if r["method"] == method and r.get(error) is not None]  # in the sweep's order
            if not points:
                continue
            axis.plot([r["seconds"] for r in points], [r[error] for r in points], marker=marker, color=colour,
                      label=f"{method} ({points[0]['knob']})")
            for r in points:
                axis.annotate(f"{r['value']:g}", (r["seconds"], r[error]), textcoords="offset points",
                              xytext=(4, 4), fontsize=7, color=colour)
        if reference_row.get("noise_" + error) is not None:
            axis.axhline(reference_row["noise_" + error], color="grey", linestyle="--",
                         label="the reference's own noise")
        axis.set_xscale("log")
        axis.set_yscale("linear" if error == "image_psnr" else "log")
        times = [r["seconds"] for r in rows]
        axis.set_xlim(min(times) / 1.5, max(times) * 2.5)  # room for the labels
        axis.set_xlabel("solve wall time, s (median of 3 runs; 1 run where one takes over 30 s)")
        axis.set_ylabel(label if error.startswith("image") else f"{label}, emitters left out", fontsize=9)
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=8, loc="best" if error.startswith("image") else "lower left")
    figure.suptitle(title)
    figure.tight_layout(rect=(0, 0, 1, 0.98))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    figure.savefig(path, dpi=100)
    plt.close(figure)


def csv_path(out, scene):
    return os.path.join(out, f"error-against-time-{scene}.csv")


def read_rows(out, scene):
    """The rows of the scene's CSV, numbers as floats and empty cells as None; [] without one."""
    if not os.path.isfile(csv_path(out, scene)):
        return []
    with open(csv_path(out, scene), newline="") as f:
        return [{k: (v if k in ("scene", "method", "knob", "description") else float(v) if v not in ("", "None")
                     else None) for k, v in row.items()} for row in csv.DictReader(f)]


def draw(rows, out, scene):
    picture = os.path.join(out, "images", f"error_against_time_{scene}.png")
    first = rows[0]
    description = first.get("description") or f"Cornell box, {int(first['faces']):,} faces"  # CSVs before scenes
    chart(rows, first, picture, f"{description}: error against a Monte Carlo reference "
          f"({int(first['reference_paths'])} paths per face) and solve time")
    return picture


def redraw(args):
    for scene in args.scenes:
        rows = read_rows(args.out, scene)
        if not rows:
            print(f"error: no {csv_path(args.out, scene)} to redraw")
            return 1
        draw(rows, args.out, scene)
        print(f"{scene}:\n" + fastest_table(rows, args.targets or SWEEPS[scene].targets, SWEEPS[scene].table_metric))
    return 0


def reference_picture(scene_data, reference, cache, name):
    """The reference's picture from the scene's camera (exposure from the reference) and that
    exposure; also written to `cache` to look at."""
    from fcr import rendering

    exposure = rendering.radiosity_exposure(reference)
    image = rendering.window_image(rendering.radiosity_scene(reference, scene_data.camera, exposure=exposure))
    from vtkmodules.vtkIOImage import vtkPNGWriter

    writer = vtkPNGWriter()
    writer.SetFileName(os.path.join(cache, f"{name}_reference.png"))
    writer.SetInputData(image)
    writer.Write()
    return image, exposure


def picture_errors(output, scene_data, exposure, reference_image):
    from fcr import rendering

    image = rendering.window_image(rendering.radiosity_scene(output, scene_data.camera, exposure=exposure))
    return metrics.image_errors(image, reference_image)


def measure_scene(scene, args):
    """Runs the sweeps of args.methods on `scene`, returns the rows (all methods of the CSV)."""
    sweep = SWEEPS[scene]
    scene_data = sweep.make(**args.scene_options.get(scene, {}))
    mesh = scene_data.mesh
    paths = args.paths or sweep.paths
    print(f"{scene}: {scene_data.description}", flush=True)
    fingerprint = benchmark_scenes.mesh_fingerprint(mesh) if scene == args.own_scene else ""
    reference = cached_reference(scene, mesh, paths, args.seed, args.threads, args.cache, fingerprint)
    regions = metrics.grid_regions(reference, sweep.grid)
    print(f"regions: {len(set(regions.tolist()))} ({sweep.grid}^3 grid x 6 directions, "
          f"{mesh.GetNumberOfCells() / len(set(regions.tolist())):.0f} faces each on average)")
    images = reference_picture(scene_data, reference, args.cache, scene) if args.images else None
    hierarchy = vtkFaceClusterHierarchy()
    hierarchy.SetInputData(mesh)
    start = time.monotonic()
    hierarchy.Update()
    hierarchy_seconds = time.monotonic() - start
    print(f"hierarchy: {hierarchy_seconds:.2f} s (FaceCluster's one-off preparation, not in its solve time)")

    sweeps = {m: args.values.get(m) or sweep.values[m] for m in args.methods}
    maximum_shots = sweep.maximum_shots if args.maximum_shots is None else args.maximum_shots
    rows = [r for r in read_rows(args.out, scene) if r["method"] in KNOBS and r["value"] not in sweeps.get(r["method"], ())]
    measured = 0
    for method in args.methods:
        if method not in METHODS:
            print(f"{method}: not in this build of vtkVectorRadiositySolve, skipped", flush=True)
            continue
        knob = KNOBS[method]
        values = sweeps[method]
        for value in values:
            seconds, cpu, runs, output = run(method, knob, value, hierarchy.GetOutput(), args.threads, args.runs,
                                             args.single_run_above, maximum_shots, args.time_limit,
                                             args.stepped_refinement)
            e = metrics.radiosity_errors(output, reference, exclude_emitters="Emission")
            g = metrics.radiosity_errors(output, reference, exclude_emitters="Emission", regions=regions)
            picture = picture_errors(output, scene_data, images[1], images[0]) if images else None
            row = dict(scene=scene, description=scene_data.description, faces=mesh.GetNumberOfCells(), method=method,
                       knob=knob, value=value, seconds=seconds, cpu_seconds=cpu, runs=runs, l1=e.l1, l2=e.l2,
                       noise_l1=e.reference_noise_l1, noise_l2=e.reference_noise_l2, grid=sweep.grid,
                       region_l1=g.l1, region_l2=g.l2, noise_region_l1=g.reference_noise_l1,
                       noise_region_l2=g.reference_noise_l2,
                       image_rmse=picture.rmse if picture else None, image_psnr=picture.psnr if picture else None,
                       rays=statistic(output, "RaysCast"), energy_residual=statistic(output, "EnergyResidual"),
                       leaves=statistic(output, "LeafElements"), links=statistic(output, "Links"),
                       shots=statistic(output, "Shots"), unshot_fraction=statistic(output, "UnshotFraction"),
                       budget_reached=statistic(output, "BudgetReached"),
                       hierarchy_seconds=hierarchy_seconds if method == "FaceCluster" else 0.0,
                       reference_paths=paths)
            rows.append(row)
            measured += 1
            shown = f", picture RMSE {picture.rmse:.2f} PSNR {picture.psnr:.2f} dB" if picture else ""
            print(f"{method} {knob} {value:g}: {seconds:.3f} s (CPU {cpu:.3f} s), L1 {e.l1:.4f}, L2 {e.l2:.4f} "
                  f"(reference noise {e.reference_noise_l1:.4f}, {e.reference_noise_l2:.4f}); regions L1 {g.l1:.4f}, "
                  f"L2 {g.l2:.4f} (noise {g.reference_noise_l1:.4f}, {g.reference_noise_l2:.4f}){shown}", flush=True)
    rows.sort(key=lambda r: (list(KNOBS).index(r["method"]), -r["value"]))  # each sweep from coarse to fine
    metric = sweep.table_metric
    if args.side_by_side > 0 and "FaceCluster" in METHODS:
        pairs = [p for p in side_by_side_pairs(rows, args.targets or sweep.targets, metric, args.single_run_above)
                 if p["other"]["method"] in METHODS and p["other"]["method"] in args.methods]
        results = side_by_side(pairs, hierarchy.GetOutput(), args, maximum_shots)
        if any(not r["low"] > 0.0 for r in results):
            print(f"error: {scene}: a side-by-side solve took no time")
    measured_errors = [r[metric] for r in rows if r.get(metric) is not None]
    noise = rows[0].get("noise_" + metric) if rows else None
    if measured_errors and noise is not None and noise > 0.5 * min(measured_errors):
        # The error axis is only to be trusted where the reference's noise is well below it.
        print(f"note: the reference's own noise ({METRIC_NAMES[metric]} {noise:.4f}) is over half the smallest error "
              f"measured ({min(measured_errors):.4f}): the errors measure the reference as much as the methods; "
              f"--paths {4 * paths} halves its noise", flush=True)
    return rows, measured


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", default="cornell_box", help=f"comma-separated, of {', '.join(SWEEPS)}")
    parser.add_argument("--mesh", help="chart this scene of your own instead (any mesh file `python3 -m fcr solve` "
                                       "reads, with reflectance and emission); see the description above")
    benchmark_scenes.add_material_options(parser)
    parser.add_argument("--camera", type=cli.camera_option, default="auto",
                        help="--mesh: the camera of --images, as `python3 -m fcr solve --camera` takes it: 'auto' "
                             "(the Cornell box camera for Data/cornell_box.vtp, else 'fit'), 'fit' (the whole mesh "
                             "from the front, a little above and to the right), 'cornell', or "
                             "x,y,z,dx,dy,dz,upx,upy,upz,angle: eye, viewing direction, up, vertical view angle")
    parser.add_argument("--methods", default=",".join(KNOBS), help="comma-separated, of " + ", ".join(KNOBS))
    parser.add_argument("--epsilons", help="FaceCluster's Epsilon sweep (default: the scene's)")
    parser.add_argument("--volume-epsilons", help="VolumeCluster's Epsilon sweep (default: the scene's)")
    parser.add_argument("--tolerances", help="Progressive's ProgressiveTolerance sweep (default: the scene's)")
    parser.add_argument("--paths", type=int, help="reference paths per face (default: the scene's)")
    parser.add_argument("--maximum-shots", type=int,
                        help="Progressive's MaximumShots (default: the scene's; 0: no cap)")
    parser.add_argument("--seed", type=int, default=1999, help="the reference's seed")
    parser.add_argument("--runs", type=int, default=3, help="timed runs per setting (the median counts)")
    parser.add_argument("--targets", help="comma-separated errors for the table and --side-by-side (default: the "
                                          "scene's, 0.2,0.1,0.05,0.03)")
    parser.add_argument("--side-by-side", type=int, default=0, metavar="ROUNDS",
                        help="then time the pairs of settings the table compares (and, per target, FaceCluster's "
                             "fastest with an error no larger than the other's) in turn for ROUNDS rounds, and print "
                             "the median ratio (settings over --single-run-above seconds left out)")
    parser.add_argument("--single-run-above", type=float, default=30.0,
                        help="settings whose first run takes longer are run once")
    parser.add_argument("--time-limit", type=float, default=0.0,
                        help="TimeLimit of FaceCluster and VolumeCluster runs, seconds (default 0: none). A limit "
                             "is a budget, under which the solver refines in steps of falling Epsilon: it changes "
                             "what is measured (bunny box, Epsilon 1e-4: 0.71 s and 21 iterations with 600 s, 0.61 s "
                             "and 17 without)")
    parser.add_argument("--stepped-refinement", action="store_true",
                        help="FaceCluster and VolumeCluster with SteppedRefinement on (as under any budget); into a "
                             "--out of its own, since the rows are named by method and setting only")
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--bunny-subdivisions", type=int, default=2,
                        help="bunny_box: Loop subdivisions of the bunny (the box gets one fewer)")
    parser.add_argument("--museum-faces", type=int, default=10000, help="museum: about how many faces")
    parser.add_argument("--images", action="store_true",
                        help="also the RMSE and PSNR of each result's picture (needs an X server)")
    parser.add_argument("--out", help="where the CSVs and charts go (default Documentation/; with --mesh the "
                                      "current directory)")
    parser.add_argument("--cache", default="error-against-time-cache", help="where the references are kept")
    parser.add_argument("--redraw", action="store_true",
                        help="only draw the charts and print the tables again from --out's CSVs")
    args = parser.parse_args()
    args.scenes = [s for s in args.scenes.split(",") if s]
    args.methods = [m for m in args.methods.split(",") if m]
    args.targets = tuple(numbers(args.targets or ""))
    args.own_scene = None
    args.out = args.out or (os.getcwd() if args.mesh else os.path.join(SOURCE, "Documentation"))
    if args.mesh:
        try:
            name, scene_data = benchmark_scenes.own_scene(args, taken=SWEEPS)
        except benchmark_scenes.SceneError as error:
            print(f"error: {error}")
            return 1
        SWEEPS[name] = Sweep(lambda: scene_data, **OWN_SCENE_SWEEP)
        args.scenes, args.own_scene = [name], name
    unknown = [s for s in args.scenes if s not in SWEEPS] + [m for m in args.methods if m not in KNOBS]
    if unknown:
        print(f"error: unknown scenes or methods: {', '.join(unknown)}")
        return 1
    if args.redraw:
        return redraw(args)
    args.values = {"FaceCluster": numbers(args.epsilons or ""), "VolumeCluster": numbers(args.volume_epsilons or ""),
                   "Progressive": numbers(args.tolerances or "")}
    args.scene_options = {"bunny_box": {"subdivisions": args.bunny_subdivisions},
                          "museum": {"faces": args.museum_faces}}
    os.makedirs(args.cache, exist_ok=True)
    os.makedirs(args.out, exist_ok=True)
    failed = 0
    for scene in args.scenes:
        try:
            rows, measured = measure_scene(scene, args)
        except benchmark_scenes.SceneError as error:
            print(f"error: {scene}: {error}")
            failed += 1
            continue
        if not rows:
            continue
        with open(csv_path(args.out, scene), "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(max(rows, key=len)))
            writer.writeheader()
            writer.writerows(rows)
        picture = draw(rows, args.out, scene)
        print(f"-> {csv_path(args.out, scene)}, {picture}\n")
        print(fastest_table(rows, args.targets or SWEEPS[scene].targets, SWEEPS[scene].table_metric) + "\n")
        # What the smoke run checks: every setting measured, errors finite and below 100%.
        bad = [r for r in rows if not (0.0 <= r["l1"] < 1.0 and 0.0 <= r["l2"] < 1.0 and r["seconds"] > 0.0)]
        expected = sum(len(args.values.get(m) or SWEEPS[scene].values[m]) for m in args.methods if m in METHODS)
        if bad or measured != expected:
            print(f"error: {scene}: {len(bad)} settings measured no finite error below 1, or "
                  f"{measured} of {expected} settings measured")
            failed += 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
