"""/usr/bin/python3 Testing/Benchmarks/error_against_time.py [--out Documentation] [--cache DIR] ...

Error against time on the Cornell box (Data/cornell_box.vtp), issue 5's first chart: face
cluster radiosity (Method FaceCluster) at a sweep of Epsilon and progressive radiosity (Method
Progressive) at a sweep of ProgressiveTolerance, each timed (the median wall time of --runs
updates of vtkVectorRadiositySolve, a single one for settings slower than --single-run-above
seconds; the hierarchy, which FaceCluster needs and Progressive does
not, is built once and its time written apart) and measured against a Monte Carlo reference
(vtkRadiosityReference, --paths per face; cached in --cache, since it takes minutes): the
area-weighted relative L1 and L2 of the radiosity with the emitters left out
(fcr.metrics.radiosity_errors). Writes error-against-time.csv to --out and
error_against_time.png to --out/images, and prints the table of the fastest setting of each
method that reaches each error in --targets (Documentation/methods.md quotes a run).
PYTHONPATH=build/python; matplotlib (python3-matplotlib) draws the chart.
"""
import argparse
import csv
import os
import statistics
import sys
import time

from fcr import files, metrics, vtkFaceClusterHierarchy, vtkRadiosityReference, vtkVectorRadiositySolve

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
METHODS = {"FaceCluster": vtkVectorRadiositySolve.FACE_CLUSTER, "Progressive": vtkVectorRadiositySolve.PROGRESSIVE}


def numbers(text):
    return [float(v) for v in text.split(",") if v]


def cached_reference(mesh, paths, seed, threads, cache):
    """The Monte Carlo reference with `paths` per face, read from `cache` when computed before."""
    path = os.path.join(cache, f"cornell_box_reference_{paths}_seed{seed}.vtp")
    if os.path.isfile(path):
        print(f"reference: {path} (cached)", flush=True)
        return files.read_mesh(path)
    reference = vtkRadiosityReference()
    reference.SetInputData(mesh)
    reference.SetPathsPerFace(paths)
    reference.SetSeed(seed)
    reference.SetNumberOfThreads(threads)
    start = time.monotonic()
    reference.Update()
    print(f"reference: {paths} paths per face in {time.monotonic() - start:.1f} s -> {path}", flush=True)
    os.makedirs(cache, exist_ok=True)
    files.write_mesh(reference.GetOutput(), path)
    return reference.GetOutput()


def statistic(data, name):
    array = data.GetFieldData().GetArray("RadiositySolve" + name)
    return array.GetValue(0) if array is not None else None


def run(method, knob, value, hierarchy_output, threads, runs, single_above):
    """Median wall and CPU seconds (all threads) of `runs` solves (one only when it takes more
    than `single_above` seconds), how many ran, and the last solve's output."""
    seconds, cpu = [], []
    while len(seconds) < runs and not (seconds and seconds[0] > single_above):
        solver = vtkVectorRadiositySolve()
        solver.SetInputData(hierarchy_output)
        solver.SetMethod(METHODS[method])
        getattr(solver, "Set" + knob)(value)
        solver.SetNumberOfThreads(threads)
        start, start_cpu = time.monotonic(), time.process_time()
        solver.Update()
        seconds.append(time.monotonic() - start)
        cpu.append(time.process_time() - start_cpu)
    return statistics.median(seconds), statistics.median(cpu), len(seconds), solver.GetOutput()


def fastest_table(rows, targets):
    """Markdown: per target L1, the fastest setting of each method that reaches it."""
    lines = ["| L1 at most (emitters left out) | " + " | ".join(METHODS) + " |",
             "| --- |" + " --- |" * len(METHODS)]
    for target in targets:
        cells = []
        for method in METHODS:
            reached = [r for r in rows if r["method"] == method and r["l1"] <= target]
            if reached:
                best = min(reached, key=lambda r: r["seconds"])
                cells.append(f"{best['knob']} {best['value']:g}: {best['seconds']:.2f} s (L1 {best['l1']:.4f}, "
                             f"L2 {best['l2']:.4f})")
            else:
                cells.append("not reached in the sweep")
        lines.append(f"| {target:g} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def chart(rows, reference_row, path, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(1, 2, figsize=(12, 5))
    styles = {"FaceCluster": ("tab:blue", "o"), "Progressive": ("tab:orange", "s")}
    for axis, error, label in ((axes[0], "l1", "relative L1"), (axes[1], "l2", "relative L2")):
        for method, (colour, marker) in styles.items():
            points = [r for r in rows if r["method"] == method]  # in the sweep's order
            if not points:
                continue
            axis.plot([r["seconds"] for r in points], [r[error] for r in points], marker=marker, color=colour,
                      label=f"{method} ({points[0]['knob']})")
            for r in points:
                axis.annotate(f"{r['value']:g}", (r["seconds"], r[error]), textcoords="offset points",
                              xytext=(4, 4), fontsize=7, color=colour)
        noise = reference_row["noise_" + error]
        axis.axhline(noise, color="grey", linestyle="--", label="the reference's own noise")
        axis.set_xscale("log")
        axis.set_yscale("log")
        times = [r["seconds"] for r in rows]
        axis.set_xlim(min(times) / 1.5, max(times) * 2.5)  # room for the labels
        axis.set_xlabel("solve wall time, s (median of 3 runs; 1 run where one takes over 30 s)")
        axis.set_ylabel(f"{label} of radiosity, emitters left out")
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=8, loc="lower left")
    figure.suptitle(title)
    figure.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    figure.savefig(path, dpi=100)
    plt.close(figure)


def redraw(args):
    with open(os.path.join(args.out, "error-against-time.csv"), newline="") as f:
        rows = [{k: (v if k in ("scene", "method", "knob") else float(v) if v not in ("", "None") else None)
                 for k, v in row.items()} for row in csv.DictReader(f)]
    draw(rows, args.out)
    print(fastest_table(rows, numbers(args.targets)))
    return 0


def draw(rows, out):
    picture = os.path.join(out, "images", "error_against_time.png")
    chart(rows, rows[0], picture, f"Cornell box, {int(rows[0]['faces'])} faces: error against a Monte Carlo "
          f"reference ({int(rows[0]['reference_paths'])} paths per face) and solve time")
    return picture


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--epsilons", default="1e-2,3e-3,1e-3,3e-4,1e-4,3e-5,1e-5,3e-6",
                        help="FaceCluster's Epsilon sweep")
    parser.add_argument("--tolerances", default="5e-1,3e-1,1e-1,3e-2,1e-2",
                        help="Progressive's ProgressiveTolerance sweep")
    parser.add_argument("--paths", type=int, default=4096, help="reference paths per face")
    parser.add_argument("--seed", type=int, default=1999, help="the reference's seed")
    parser.add_argument("--runs", type=int, default=3, help="timed runs per setting (the median counts)")
    parser.add_argument("--single-run-above", type=float, default=30.0,
                        help="settings whose first run takes longer are run once")
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--targets", default="0.2,0.1,0.05,0.03", help="L1 errors for the table")
    parser.add_argument("--out", default=os.path.join(SOURCE, "Documentation"))
    parser.add_argument("--cache", default="error-against-time-cache", help="where the reference is kept")
    parser.add_argument("--redraw", action="store_true",
                        help="only draw the chart and print the table again from --out's CSV")
    args = parser.parse_args()
    if args.redraw:
        return redraw(args)

    mesh = files.read_mesh(os.path.join(SOURCE, "Data", "cornell_box.vtp"))
    reference = cached_reference(mesh, args.paths, args.seed, args.threads, args.cache)
    hierarchy = vtkFaceClusterHierarchy()
    hierarchy.SetInputData(mesh)
    start = time.monotonic()
    hierarchy.Update()
    hierarchy_seconds = time.monotonic() - start
    print(f"hierarchy: {hierarchy_seconds:.2f} s (FaceCluster's one-off preparation, not in its solve time)")

    rows = []
    sweeps = [("FaceCluster", "Epsilon", numbers(args.epsilons)),
              ("Progressive", "ProgressiveTolerance", numbers(args.tolerances))]
    for method, knob, values in sweeps:
        for value in values:
            seconds, cpu, runs, output = run(method, knob, value, hierarchy.GetOutput(), args.threads, args.runs,
                                        args.single_run_above)
            e = metrics.radiosity_errors(output, reference, exclude_emitters="Emission")
            row = dict(scene="cornell_box", faces=mesh.GetNumberOfCells(), method=method, knob=knob, value=value,
                       seconds=seconds, cpu_seconds=cpu, runs=runs, l1=e.l1, l2=e.l2, noise_l1=e.reference_noise_l1,
                       noise_l2=e.reference_noise_l2, rays=statistic(output, "RaysCast"),
                       energy_residual=statistic(output, "EnergyResidual"),
                       leaves=statistic(output, "LeafElements"), links=statistic(output, "Links"),
                       shots=statistic(output, "Shots"), unshot_fraction=statistic(output, "UnshotFraction"),
                       hierarchy_seconds=hierarchy_seconds if method == "FaceCluster" else 0.0,
                       reference_paths=args.paths)
            rows.append(row)
            print(f"{method} {knob} {value:g}: {seconds:.3f} s (CPU {cpu:.3f} s), L1 {e.l1:.4f}, L2 {e.l2:.4f} "
                  f"(reference noise {e.reference_noise_l1:.4f}, {e.reference_noise_l2:.4f})", flush=True)

    os.makedirs(args.out, exist_ok=True)
    table = os.path.join(args.out, "error-against-time.csv")
    with open(table, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    picture = draw(rows, args.out)
    print(f"-> {table}, {picture}\n")
    print(fastest_table(rows, numbers(args.targets)))

    # What the smoke run checks: every setting measured, errors finite and below 100%.
    bad = [r for r in rows if not (0.0 <= r["l1"] < 1.0 and 0.0 <= r["l2"] < 1.0 and r["seconds"] > 0.0)]
    if bad or len(rows) != sum(len(values) for _, _, values in sweeps):
        print(f"error: {len(bad)} settings measured no finite error below 1 (or settings are missing)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
