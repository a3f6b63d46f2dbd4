"""/usr/bin/python3 Testing/Benchmarks/cost_against_polygons.py [--out Documentation] [--cache DIR] ...

Cost against polygon count, issue 5's second chart (the paper's figure 7): one fixed layout, the
museum of vtkRadiositySceneSource made once at --largest triangles and reduced by VTK's
vtkQuadricDecimation to each smaller size of --sizes. Decimation drops cell data, so each
decimated face takes every cell array of the original face nearest to its centroid
(vtkStaticCellLocator); the emitted power of each size is printed against the original's.
Meshes (and FaceCluster's hierarchy of each) are kept in --cache.

For each size and method (FaceCluster at Epsilon --epsilon over a hierarchy built once per size,
its time written apart; Progressive at --progressive-tolerance; VolumeCluster, HRVC, when the
build has it) every solve runs in its own child process with a --limit seconds time limit: solve
wall and CPU seconds, peak resident memory of the child (VmHWM) after reading the mesh and after
the solve (their difference is the solve's own memory), and the solve's statistics (elements,
links, rays, the solver's phases and the filter's own stages). The filter's wall seconds are
split into the solve phases (refine, gather, push-pull, post-process: what the paper's figure 7
plots) and the setup (the solver's setup with the ray scene, and the filter's input, hierarchy
decoding and checks, and outputs), drawn as lines of their own for FaceCluster; the growth of
all three is printed. --keep-other-rows keeps the rows of the CSV in --out for the methods and
sizes not run now. A method over the limit at one size is not run at larger sizes. Runs shorter than
--single-run-above seconds are repeated --runs times (the median counts). Writes
cost-against-polygons.csv to --out and cost_against_polygons.png to --out/images, and prints the
growth of each method's solve time between sizes (Documentation/cost-against-polygons.md quotes a
run). --interleaved-rounds N then measures FaceCluster's growth between the two --growth sizes
again, one solve at each size in turn N times, and prints the median of the rounds' ratios: the
sizes are measured minutes apart above, and the machine drifts by several percent in that time.
PYTHONPATH=build/python; matplotlib (python3-matplotlib) draws the chart.

--mesh does the same for a scene of your own in place of the museum: any mesh file `python3 -m fcr
solve` reads, its materials as that command takes them (--reflectance, --emission,
--default-reflectance), triangulated, at its own size and decimated to each smaller size of
--sizes (default: 1/3, 1/10, 1/30 and 1/100 of it, none under 1,000). Named after the file
(MY_SCENE: cost-against-polygons-MY_SCENE.csv, images/cost_against_polygons_MY_SCENE.png), written
to --out, by default the current directory; the growth is printed between its smallest and largest
size unless --growth says otherwise.
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import time

from fcr import files, vtkFaceClusterHierarchy, vtkVectorRadiositySolve

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE, "Testing", "Python"))
from meshes import cell_areas, decimate  # noqa: E402 (the tests' helpers)
import benchmark_scenes  # noqa: E402 (next to this script)
# The methods in the order they are run and drawn; a method the build lacks is skipped.
METHOD_NAMES = {"FaceCluster": "FACE_CLUSTER", "VolumeCluster": "VOLUME_CLUSTER", "Progressive": "PROGRESSIVE"}
STATISTICS = ("Elements", "LeafElements", "Links", "RaysCast", "Shots", "Converged", "UnshotFraction",
              "EmittedPower", "EnergyResidual", "SetupSeconds", "RefineSeconds", "ClosureSeconds", "GatherSeconds", "PushPullSeconds",
              "PostProcessSeconds", "InputSeconds", "HierarchyDecodeSeconds", "HierarchyMeshCheckSeconds",
              "RaySceneSeconds", "OutputSeconds", "ElementOutputSeconds", "FilterSeconds")
# The solve proper (what the paper's figure 7 plots): the solver's phases after its setup.
SOLVE_PHASES = ("RefineSeconds", "GatherSeconds", "PushPullSeconds", "PostProcessSeconds")
# Work per face around them: the solver's setup (with the ray scene) and the filter's own stages.
SETUP_STAGES = ("SetupSeconds", "InputSeconds", "HierarchyDecodeSeconds", "HierarchyMeshCheckSeconds", "OutputSeconds",
                "ElementOutputSeconds")


def phase_sums(row):
    """The row's solve seconds and setup seconds (None where the statistics lack a phase:
    Progressive, or a row measured before the filter timed its own stages)."""
    def total(names):
        values = [row.get(name) for name in names]
        return sum(values) if all(isinstance(v, (int, float)) for v in values) else None
    return dict(solve_seconds=total(SOLVE_PHASES), setup_seconds=total(SETUP_STAGES))


def numbers(text, kind=float):
    return [kind(float(v)) for v in text.split(",") if v]


def available_methods():
    """Method name -> value for the methods vtkVectorRadiositySolve of this build has."""
    found = {}
    for name, constant in METHOD_NAMES.items():
        if hasattr(vtkVectorRadiositySolve, constant):
            found[name] = getattr(vtkVectorRadiositySolve, constant)
        else:
            print(f"{name}: not in this build (vtkVectorRadiositySolve.{constant} missing), skipped", flush=True)
    return found


def peak_mib():
    """The process's peak and current resident memory, MiB (Linux /proc/self/status)."""
    values = {}
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(("VmHWM:", "VmRSS:")):
                key, amount = line.split(":")
                values[key] = float(amount.split()[0]) / 1024.0
    return values["VmHWM"]


# --- The meshes -----------------------------------------------------------------------------

def emitted_power(mesh):
    """Sum over faces of area x emission (mean of the channels), W."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    emission = vtk_to_numpy(mesh.GetCellData().GetArray("Emission")).reshape(mesh.GetNumberOfCells(), -1)
    return float((cell_areas(mesh) * emission.mean(axis=1)).sum())


def museum_meshes(sizes, largest, cache):
    """Path of the cached museum mesh of each size (made when missing), printing each one's
    emitted power against the original's."""
    from fcr.scenes import make_scene

    os.makedirs(cache, exist_ok=True)
    original_path = os.path.join(cache, f"museum_{largest}.vtp")
    if os.path.isfile(original_path):
        original = files.read_mesh(original_path)
    else:
        start = time.monotonic()
        source = make_scene("museum", faces=largest)
        source.Update()
        original = source.GetOutput()
        files.write_mesh(original, original_path)
        print(f"museum: {original.GetNumberOfCells():,} triangles in {time.monotonic() - start:.1f} s "
              f"-> {original_path}", flush=True)
    return decimated_meshes("museum", original, original_path, sizes, largest, cache)


def triangulated(mesh):
    """The mesh's polygons as triangles (each with its polygon's cell arrays): the decimation
    takes triangles only."""
    from vtkmodules.vtkFiltersCore import vtkTriangleFilter

    triangles = vtkTriangleFilter()
    triangles.SetInputData(mesh)
    triangles.PassLinesOff()
    triangles.PassVertsOff()
    triangles.Update()
    return triangles.GetOutput()


def own_meshes(name, original, sizes, cache):
    """As museum_meshes for a --mesh (benchmark_scenes.own_scene, triangulated): kept in the cache
    under its name and a hash of its contents, and decimated from there."""
    os.makedirs(cache, exist_ok=True)
    prefix = f"{name}_{benchmark_scenes.mesh_fingerprint(original)}"
    original_path = os.path.join(cache, f"{prefix}.vtp")
    if not os.path.isfile(original_path):
        files.write_mesh(original, original_path)
    return decimated_meshes(prefix, original, original_path, sizes, original.GetNumberOfCells(), cache, label=name)


def decimated_meshes(prefix, original, original_path, sizes, largest, cache, label="museum"):
    """Path, triangles and emitted power ratio of `original` (at `largest` and above) and of its
    decimation to each smaller size (cached as PREFIX_LARGEST_to_SIZE.vtp, or
    PREFIX_LARGEST_to_SIZE_via_LARGER.vtp when decimated from the next larger size LARGER; made
    when missing)."""
    power = emitted_power(original)
    meshes = {}
    larger, larger_size = original, largest  # each size is decimated from the next larger one: far fewer collapses
    for size in sorted(sizes, reverse=True):
        # The chain is in the name: the same size decimated from another one is another mesh.
        via = "" if larger_size >= largest else f"_via_{larger_size}"
        path = original_path if size >= largest else os.path.join(cache, f"{prefix}_{largest}_to_{size}{via}.vtp")
        note = "the original"
        if size < largest and not os.path.isfile(path):
            start = time.monotonic()
            reduced, flipped = decimate(original, larger, size)
            files.write_mesh(reduced, path)
            note = f"decimated in {time.monotonic() - start:.1f} s, {flipped:,} faces turned over"
        elif size < largest:
            note = "cached"
        mesh = original if path == original_path else files.read_mesh(path)
        larger, larger_size = mesh, size
        ratio = emitted_power(mesh) / power if power > 0.0 else float("nan")
        print(f"{label} at {size:,}: {mesh.GetNumberOfCells():,} triangles ({note}); emitted power "
              f"{emitted_power(mesh):.4g} W, {ratio:.4f} of the original's {power:.4g} W", flush=True)
        meshes[size] = dict(path=path, triangles=mesh.GetNumberOfCells(), power_ratio=ratio)
    return meshes


# --- One child process per measurement ------------------------------------------------------

def child_hierarchy(mesh_path, out_path):
    """Child: builds the face cluster hierarchy of the mesh and writes the mesh with it."""
    mesh = files.read_mesh(mesh_path)
    loaded = peak_mib()
    hierarchy = vtkFaceClusterHierarchy()
    hierarchy.SetInputData(mesh)
    start, start_cpu = time.monotonic(), time.process_time()
    hierarchy.Update()
    seconds, cpu = time.monotonic() - start, time.process_time() - start_cpu
    peak = peak_mib()
    files.write_mesh(hierarchy.GetOutput(), out_path)
    return dict(seconds=seconds, cpu_seconds=cpu, load_mib=loaded, peak_mib=peak)


def child_solve(mesh_path, method, settings):
    """Child: one solve of the mesh by `method`; its times, memory and statistics."""
    mesh = files.read_mesh(mesh_path)
    loaded = peak_mib()
    solver = vtkVectorRadiositySolve()
    solver.SetInputData(mesh)
    solver.SetMethod(method)
    solver.SetEpsilon(settings["epsilon"])
    solver.SetProgressiveTolerance(settings["progressive_tolerance"])
    solver.SetNumberOfThreads(settings["threads"])
    start, start_cpu = time.monotonic(), time.process_time()
    solver.Update()
    seconds, cpu = time.monotonic() - start, time.process_time() - start_cpu
    result = dict(seconds=seconds, cpu_seconds=cpu, load_mib=loaded, peak_mib=peak_mib())
    field = solver.GetOutput().GetFieldData()
    for name in STATISTICS:
        array = field.GetArray("RadiositySolve" + name)
        result[name] = array.GetValue(0) if array is not None else None
    if field.GetArray("RadiositySolveMethod") is None:
        result["error"] = "the solve wrote no statistics (refused its input?)"
    return result


def in_child(arguments, limit):
    """Runs this script with `arguments` in a child process; its JSON answer, "over" when it
    took longer than `limit` seconds (the child is killed), or an error text."""
    command = [sys.executable, os.path.abspath(__file__)] + arguments
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=limit)
    except subprocess.TimeoutExpired:
        return "over"
    lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
    if done.returncode != 0 or not lines:
        return f"exit status {done.returncode}: {done.stderr.strip()[-500:]}"
    answer = json.loads(lines[-1])
    return answer.get("error", answer)


def hierarchy_of(mesh, limit, reuse):
    """The mesh with its hierarchy, built in a child (or, with `reuse`, kept from before in the
    cache) and the build's measurement."""
    path = mesh["path"].replace(".vtp", "_hierarchy.vtp")
    record = path.replace(".vtp", ".json")
    if reuse and os.path.isfile(path) and os.path.isfile(record):
        with open(record) as f:
            return path, json.load(f)
    answer = in_child(["--child-hierarchy", mesh["path"], path], limit)
    if not isinstance(answer, dict):
        return None, answer
    with open(record, "w") as f:
        json.dump(answer, f)
    return path, answer


def measure(method_name, method, mesh_path, settings, args):
    """Median of up to --runs child solves (one when the first takes over --single-run-above s),
    or the reason there is none ("over" the limit, or an error)."""
    answers = []
    while len(answers) < args.runs and not (answers and answers[0]["seconds"] > args.single_run_above):
        answer = in_child(["--child-solve", mesh_path, str(method), json.dumps(settings)], args.limit)
        if not isinstance(answer, dict):
            return answer
        answers.append(answer)
    row = {key: statistics.median(a[key] for a in answers) for key in ("seconds", "cpu_seconds", "load_mib", "peak_mib")}
    row.update({name: answers[-1][name] for name in STATISTICS})
    sums = [phase_sums(a) for a in answers]
    for key in ("solve_seconds", "setup_seconds"):
        values = [s[key] for s in sums if s[key] is not None]
        row[key] = statistics.median(values) if len(values) == len(sums) else None
    row["runs"] = len(answers)
    return row


def recorded(method_name, method, mesh_path, settings, args):
    """measure(), its answer (a measurement or "over") kept in --cache with the time it was
    taken; with the method in --reuse, an answer kept before is used instead of a new run."""
    setting = "_".join(f"{key}{value:g}" for key, value in sorted(settings.items()))
    path = os.path.join(args.cache, f"measured_{method_name}_{os.path.basename(mesh_path)[:-4]}_{setting}.json")
    if method_name in args.reuse.split(",") and os.path.isfile(path):
        with open(path) as f:
            kept = json.load(f)
        print(f"{method_name}: reusing the measurement of {kept['measured_at']} ({path})", flush=True)
        return kept["answer"], kept["measured_at"]
    measured_at = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    answer = measure(method_name, method, mesh_path, settings, args)
    if answer == "over" or isinstance(answer, dict):
        with open(path, "w") as f:
            json.dump(dict(answer=answer, measured_at=measured_at), f)
    return answer, measured_at


def interleaved_growth(method, meshes, small, large, settings, args):
    """The growth of FaceCluster's solve phases from `small` to `large`, measured side by side:
    --interleaved-rounds rounds of one child solve at each size in turn, so that the machine's
    drift between measurements minutes apart (7% here) falls on both alike; every other round
    the large size first, so that a drift within a round does not lean one way. Prints each round's
    ratio and their median, and the same without the post-processing (the one phase that visits
    every face: the hierarchical solution alone); returns the median (None when a solve failed)."""
    paths = {}
    for size in (small, large):
        paths[size], hierarchy = hierarchy_of(meshes[size], args.limit, True)
        if paths[size] is None:
            print(f"error: no hierarchy at {size:,} for the interleaved growth: {hierarchy}")
            return None
    ratios, hierarchical, seconds = [], [], {small: [], large: []}
    kept = {small: [], large: []}  # every round's answers, for the phases' growth below
    for round_ in range(args.interleaved_rounds):
        answers = {}
        for size in (small, large) if round_ % 2 == 0 else (large, small):
            answers[size] = in_child(["--child-solve", paths[size], str(method), json.dumps(settings)], args.limit)
            solve = phase_sums(answers[size])["solve_seconds"] if isinstance(answers[size], dict) else None
            if solve is None:
                print(f"error: FaceCluster at {size:,} gave no solve phases in the interleaved growth: {answers[size]}")
                return None
            seconds[size].append(solve)
            kept[size].append(answers[size])
        ratios.append(seconds[large][-1] / seconds[small][-1])
        without = {size: seconds[size][-1] - answers[size]["PostProcessSeconds"] for size in (small, large)}
        hierarchical.append(without[large] / without[small])
        print(f"FaceCluster interleaved round {round_ + 1}: solve phases {seconds[small][-1]:.3f} s at {small:,}, "
              f"{seconds[large][-1]:.3f} s at {large:,}: {ratios[-1]:.3f}x; without the post-processing "
              f"{without[small]:.3f} s and {without[large]:.3f} s: {hierarchical[-1]:.3f}x", flush=True)
    growth = statistics.median(ratios)
    # Where the growth goes: each phase's median at both sizes (the closures apart from the rest
    # of the refinement passes), and what the solution holds.
    parts = [("link refinement", lambda a: a["RefineSeconds"] - (a.get("ClosureSeconds") or 0.0)),
             ("closures", lambda a: a.get("ClosureSeconds") or 0.0), ("gather", lambda a: a["GatherSeconds"]),
             ("push-pull", lambda a: a["PushPullSeconds"]), ("post-processing", lambda a: a["PostProcessSeconds"])]
    for what, part in parts:
        at = {size: statistics.median(part(a) for a in kept[size]) for size in (small, large)}
        print(f"FaceCluster {what}: {at[small]:.3f} s -> {at[large]:.3f} s "
              f"({at[large] / at[small] if at[small] > 0 else float('nan'):.2f}x)", flush=True)
    for what in ("Elements", "LeafElements", "Links", "RaysCast"):
        print(f"FaceCluster {what}: {kept[small][-1][what]:,} -> {kept[large][-1][what]:,} "
              f"({kept[large][-1][what] / kept[small][-1][what]:.2f}x)", flush=True)
    print(f"FaceCluster: solve phases {statistics.median(seconds[small]):.3g} s -> "
          f"{statistics.median(seconds[large]):.3g} s, interleaved over {len(ratios)} rounds: median growth "
          f"{growth:.3f}x (rounds {min(ratios):.3f}x to {max(ratios):.3f}x); without the post-processing "
          f"{statistics.median(hierarchical):.3f}x ({min(hierarchical):.3f}x to {max(hierarchical):.3f}x)", flush=True)
    return growth


# --- The chart and the table ----------------------------------------------------------------

def chart(rows, path, title, limit, layout="museum"):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(os.path.dirname(path), exist_ok=True)
    figure, axes = plt.subplots(1, 2, figsize=(12, 7), layout="tight")
    figure.suptitle(title)
    styles = {"FaceCluster": ("tab:blue", "o"), "VolumeCluster": ("tab:green", "^"), "Progressive": ("tab:orange", "s")}
    for method, (colour, marker) in styles.items():
        points = sorted((r for r in rows if r["method"] == method and r["status"] == "ok"), key=lambda r: r["triangles"])
        over = [r for r in rows if r["method"] == method and r["status"] == "over limit"]
        if not points and not over:
            continue
        x = [r["triangles"] for r in points]
        axes[0].plot(x, [r["seconds"] for r in points], marker=marker, color=colour, label=f"{method} filter, total")
        axes[0].plot(x, [r["cpu_seconds"] for r in points], marker=marker, color=colour, linestyle=":", alpha=0.6,
                     label=f"{method} filter, CPU seconds (all threads)")
        axes[1].plot(x, [r["solve_mib"] for r in points], marker=marker, color=colour,
                     label=f"{method} solve's own memory")
        axes[1].plot(x, [r["peak_mib"] for r in points], marker=marker, color=colour, linestyle=":", alpha=0.6,
                     label=f"{method} peak of the process")
        if method == "FaceCluster":
            axes[0].plot(x, [r["hierarchy_seconds"] for r in points], marker=marker, color=colour, linestyle="--",
                         fillstyle="none", label="FaceCluster hierarchy (once per model)")
            for key, style, label in (
                    ("solve_seconds", dict(marker="D"), "FaceCluster solve phases (refine, gather, push-pull, post)"),
                    ("setup_seconds", dict(marker="v", linestyle="--", fillstyle="none", alpha=0.8),
                     "FaceCluster setup and the filter's own stages")):
                timed = [r for r in points if r.get(key) is not None]
                if timed:
                    axes[0].plot([r["triangles"] for r in timed], [r[key] for r in timed], color="tab:purple",
                                 label=label, **style)
        for r in over:
            axes[0].plot([r["triangles"]], [limit], marker="x", color=colour, markersize=10, linestyle="none",
                         label=f"{method} over {limit / 60:g} min")
    # A line of slope 1 (cost proportional to the triangle count) to read the others against.
    measured = [r for r in rows if r["status"] == "ok"]
    if measured:
        low, high = min(r["triangles"] for r in rows), max(r["triangles"] for r in rows)
        start = min(r["seconds"] for r in measured)
        axes[0].plot([low, high], [start, start * high / low], color="grey", linestyle="-.", linewidth=0.8,
                     label="proportional to triangles")
    axes[0].axhline(limit, color="grey", linestyle="--", linewidth=0.8)
    axes[0].annotate(f"time limit, {limit / 60:g} min", (max(r["triangles"] for r in rows), limit),
                     textcoords="offset points", xytext=(0, -10), fontsize=7, color="grey", ha="right")
    axes[0].set_ylabel("wall seconds (2 cores, shared; median of runs under 30 s)")
    axes[1].set_ylabel("resident memory, MiB")
    for axis in axes:
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel(f"triangles ({layout}, quadric decimation of the largest)")
        axis.set_xticks(sorted({r["triangles"] for r in rows}))
        axis.set_xticklabels([f"{t / 1e6:.2g}M" if t >= 1e6 else f"{t / 1e3:.0f}k"
                              for t in sorted({r["triangles"] for r in rows})])
        axis.minorticks_off()
        axis.grid(True, which="major", alpha=0.3)
        axis.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2)  # below: no point hidden
    figure.savefig(path, dpi=100)
    plt.close(figure)


def growth_table(rows):
    """Markdown: each method's solve time and memory at each size, and the growth between the
    smallest and the largest size it finished."""
    sizes = sorted({int(r["triangles"]) for r in rows})
    methods = [m for m in METHOD_NAMES if any(r["method"] == m for r in rows)]
    lines = ["| method | " + " | ".join(f"{s:,}" for s in sizes) + " |", "| --- |" + " ---: |" * len(sizes)]
    for method in methods:
        cells = []
        for size in sizes:
            r = next((r for r in rows if r["method"] == method and r["triangles"] == size), None)
            if r is None or r["status"] == "not run":
                cells.append("not run")
            elif r["status"] != "ok":
                cells.append(r["status"])
            else:
                split = ", ".join(f"{what} {r[key]:.3g}" for key, what in (("solve_seconds", "solve"), ("setup_seconds", "setup"))
                                  if r.get(key) is not None)
                cells.append(f"{r['seconds']:.3g} s{f' ({split})' if split else ''}, {r['solve_mib']:.0f} MiB")
        lines.append(f"| {method} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def growth(rows, small, large):
    """Per method, the solve-time ratio from `small` to `large` triangles (nearest sizes)."""
    text = []
    for method in METHOD_NAMES:
        done = {r["size"]: r for r in rows if r["method"] == method and r["status"] == "ok"}
        if small in done and large in done:
            a, b = done[small], done[large]
            ratio = b["seconds"] / a["seconds"]
            text.append(f"{method}: filter total {a['seconds']:.3g} s at {int(a['triangles']):,} -> "
                        f"{b['seconds']:.3g} s at {int(b['triangles']):,} triangles: {ratio:.2f}x "
                        f"(CPU {b['cpu_seconds'] / a['cpu_seconds']:.2f}x, memory "
                        f"{b['solve_mib'] / max(a['solve_mib'], 1e-9):.2f}x)")
            for key, what in (("solve_seconds", "solve phases"), ("setup_seconds", "setup and filter stages")):
                if a.get(key) and b.get(key):
                    text.append(f"{method}: {what} {a[key]:.3g} s -> {b[key]:.3g} s: {b[key] / a[key]:.2f}x")
        elif any(r["method"] == method for r in rows):
            text.append(f"{method}: not finished at both {small:,} and {large:,}")
    return "\n".join(text)


def read_rows(path):
    texts = ("scene", "method", "setting", "status", "measured_at")
    with open(path, newline="") as f:
        return [{k: (v if k in texts else float(v) if v not in ("", "None") else None) for k, v in row.items()}
                for row in csv.DictReader(f)]


def report(rows, out, limit, smallest_growth, largest_growth, scene="museum"):
    if scene == "museum":
        picture = os.path.join(out, "images", "cost_against_polygons.png")
        title = "Museum, one layout reduced by quadric decimation: solve cost against triangle count"
    else:
        picture = os.path.join(out, "images", f"cost_against_polygons_{scene}.png")
        title = f"{scene}, reduced by quadric decimation: solve cost against triangle count"
    chart(rows, picture, title, limit, layout=scene)
    print(growth_table(rows))
    print(growth(rows, smallest_growth, largest_growth))
    return picture


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--largest", type=int, default=1_000_000, help="triangles of the museum as made")
    parser.add_argument("--sizes", help="triangle counts (the largest is the museum as made, the rest decimated; "
                                        "default 1000000,300000,100000,30000,10000, with --mesh see above)")
    parser.add_argument("--mesh", help="a scene of your own in place of the museum (any mesh file `python3 -m fcr "
                                       "solve` reads, with reflectance and emission); see the description above")
    benchmark_scenes.add_material_options(parser)
    parser.add_argument("--methods", default=",".join(METHOD_NAMES), help="methods to run")
    parser.add_argument("--epsilon", type=float, default=1e-4, help="FaceCluster's and VolumeCluster's Epsilon")
    parser.add_argument("--progressive-tolerance", type=float, default=0.1,
                        help="Progressive's ProgressiveTolerance (unshot fraction at which it stops)")
    parser.add_argument("--runs", type=int, default=3, help="timed runs per size and method (the median counts)")
    parser.add_argument("--single-run-above", type=float, default=30.0,
                        help="solves whose first run takes longer are run once")
    parser.add_argument("--limit", type=float, default=600.0, help="seconds a child may take")
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--growth", help="the two sizes whose time ratio is printed (default 100000,1000000; with "
                                         "--mesh its smallest and largest)")
    parser.add_argument("--out", help="where the CSV and chart go (default Documentation/; with --mesh the current "
                                      "directory)")
    parser.add_argument("--cache", default="cost-against-polygons-cache", help="where the meshes are kept")
    parser.add_argument("--reuse", default="",
                        help="methods whose measurements kept in --cache are reused (e.g. Progressive)")
    parser.add_argument("--interleaved-rounds", type=int, default=0,
                        help="after the chart, measure FaceCluster's growth between the --growth sizes again in this "
                             "many rounds of one solve at each size in turn (peers side by side)")
    parser.add_argument("--keep-other-rows", action="store_true",
                        help="keep the rows of --out's CSV for the methods and sizes not run now (each says when it "
                             "was measured)")
    parser.add_argument("--meshes-only", action="store_true", help="only make (or check) the cached meshes")
    parser.add_argument("--require-all", action="store_true",
                        help="fail unless every size and method was measured (the smoke run)")
    parser.add_argument("--redraw", action="store_true", help="only draw the chart and print the table from --out's CSV")
    parser.add_argument("--child-hierarchy", nargs=2, help=argparse.SUPPRESS)
    parser.add_argument("--child-solve", nargs=3, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child_hierarchy:
        print(json.dumps(child_hierarchy(*args.child_hierarchy)))
        return 0
    if args.child_solve:
        mesh_path, method, settings = args.child_solve
        print(json.dumps(child_solve(mesh_path, int(method), json.loads(settings))))
        return 0
    args.out = args.out or (os.getcwd() if args.mesh else os.path.join(SOURCE, "Documentation"))
    scene, own = "museum", None
    if args.mesh:
        try:
            scene, own = benchmark_scenes.own_scene(args, taken=("museum",))
        except benchmark_scenes.SceneError as error:
            print(f"error: {error}")
            return 1
        own = own._replace(mesh=triangulated(own.mesh))
        args.largest = own.mesh.GetNumberOfCells()
    table = os.path.join(args.out, "cost-against-polygons.csv" if own is None else f"cost-against-polygons-{scene}.csv")
    default_sizes = ([args.largest] + [args.largest // d for d in (3, 10, 30, 100) if args.largest // d >= 1000]
                     if own is not None else [1000000, 300000, 100000, 30000, 10000])
    sizes = sorted(numbers(args.sizes, int)) if args.sizes else sorted(default_sizes)
    small, large = numbers(args.growth, int) if args.growth else ((sizes[0], sizes[-1]) if own is not None
                                                                  else (100000, 1000000))
    if args.redraw:
        report(read_rows(table), args.out, args.limit, small, large, scene)
        return 0

    if sizes[-1] > args.largest:
        largest = f"{args.mesh} has {args.largest:,} triangles" if own is not None else f"--largest is {args.largest:,}"
        print(f"error: size {sizes[-1]:,} is above the largest: {largest} (decimation only makes meshes smaller)")
        return 1
    available = available_methods()
    wanted = [m for m in args.methods.split(",") if m]
    unknown = [m for m in wanted if m not in METHOD_NAMES]
    if unknown:
        print(f"error: unknown methods {', '.join(unknown)}; the methods are {', '.join(METHOD_NAMES)}")
        return 1
    methods = {m: v for m, v in available.items() if m in wanted}
    if own is None:
        meshes = museum_meshes(sizes, args.largest, args.cache)
    else:
        meshes = own_meshes(scene, own.mesh, sizes, args.cache)
    if args.meshes_only:
        return 0
    settings = dict(epsilon=args.epsilon, progressive_tolerance=args.progressive_tolerance, threads=args.threads)
    knobs = {"FaceCluster": f"Epsilon {args.epsilon:g}", "VolumeCluster": f"Epsilon {args.epsilon:g}",
             "Progressive": f"ProgressiveTolerance {args.progressive_tolerance:g}"}

    rows, stopped = [], {}
    for size in sizes:
        mesh = meshes[size]
        hierarchy_path, hierarchy = None, None
        for method_name, method in methods.items():
            row = dict(scene=scene, size=size, triangles=mesh["triangles"], power_ratio=mesh["power_ratio"],
                       method=method_name, setting=knobs[method_name], status="ok")
            if method_name in stopped:
                row["status"] = "not run"
                print(f"{method_name} at {mesh['triangles']:,}: not run ({stopped[method_name]} at a smaller size)")
                rows.append(row)
                continue
            path = mesh["path"]
            if method_name == "FaceCluster":
                if hierarchy_path is None:
                    hierarchy_path, hierarchy = hierarchy_of(mesh, args.limit, "FaceCluster" in args.reuse.split(","))
                    if hierarchy_path is not None:
                        print(f"hierarchy at {mesh['triangles']:,}: {hierarchy['seconds']:.2f} s (CPU "
                              f"{hierarchy['cpu_seconds']:.2f} s), peak {hierarchy['peak_mib']:.0f} MiB", flush=True)
                if hierarchy_path is None:
                    answer = "over" if hierarchy == "over" else f"hierarchy: {hierarchy}"
                else:
                    path = hierarchy_path
                    row.update(hierarchy_seconds=hierarchy["seconds"], hierarchy_peak_mib=hierarchy["peak_mib"])
                    answer, row["measured_at"] = recorded(method_name, method, path, settings, args)
            else:
                answer, row["measured_at"] = recorded(method_name, method, path, settings, args)
            if answer == "over":
                row["status"] = "over limit"
                stopped[method_name] = f"over {args.limit / 60:g} min"
                print(f"{method_name} at {mesh['triangles']:,}: over {args.limit:g} s, not run at larger sizes",
                      flush=True)
            elif not isinstance(answer, dict):
                row["status"] = "failed"
                stopped[method_name] = "failed"
                print(f"error: {method_name} at {mesh['triangles']:,} failed: {answer}", flush=True)
            else:
                row.update(answer)
                row["solve_mib"] = answer["peak_mib"] - answer["load_mib"]
                split = "".join(f", {what} {answer[key]:.3f} s" for key, what in
                                (("solve_seconds", "solve phases"), ("setup_seconds", "setup and filter stages"))
                                if answer.get(key) is not None)
                print(f"{method_name} at {mesh['triangles']:,}: {answer['seconds']:.3f} s{split} (CPU "
                      f"{answer['cpu_seconds']:.3f} s, {answer['runs']} runs), peak {answer['peak_mib']:.0f} MiB, "
                      f"solve's own {row['solve_mib']:.0f} MiB, {answer['Elements']} elements, "
                      f"{answer['Links']} links, {answer['RaysCast']} rays", flush=True)
            rows.append(row)

    os.makedirs(args.out, exist_ok=True)
    if args.keep_other_rows and os.path.isfile(table):
        run = {(r["size"], r["method"]) for r in rows}
        kept = [r for r in read_rows(table) if (int(r["size"]), r["method"]) not in run]
        for r in kept:
            r["size"], r["triangles"] = int(r["size"]), int(r["triangles"])
            print(f"{r['method']} at {r['triangles']:,}: kept from {table} (measured {r['measured_at']})")
        rows = sorted(rows + kept, key=lambda r: (r["size"], list(METHOD_NAMES).index(r["method"])))
    fields = ["scene", "size", "triangles", "power_ratio", "method", "setting", "status", "measured_at", "runs", "seconds",
              "cpu_seconds", "solve_seconds", "setup_seconds", "load_mib", "peak_mib", "solve_mib", "hierarchy_seconds",
              "hierarchy_peak_mib"]
    fields += list(STATISTICS)
    with open(table, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)
    picture = report(rows, args.out, args.limit, small, large, scene)
    print(f"-> {table}, {picture}")
    if args.interleaved_rounds > 0 and "FaceCluster" in methods and small in meshes and large in meshes:
        if interleaved_growth(methods["FaceCluster"], meshes, small, large, settings, args) is None:
            return 1

    # A failed solve is an error; with --require-all (the smoke run) so is any size and method
    # without a measurement with positive times, or a method missing from the build.
    written = read_rows(table)
    failed = [r for r in written if r["status"] == "failed"]
    unmeasured = [r for r in written if r["status"] != "ok" or not (r["seconds"] > 0.0 and r["cpu_seconds"] > 0.0)]
    pairs = {(r["size"], r["method"]) for r in written}
    complete = len(written) == len(pairs) == len(sizes) * len(METHOD_NAMES)
    if failed or (args.require_all and (unmeasured or not complete)):
        print(f"error: {len(failed)} failed and {len(unmeasured)} unmeasured of {len(written)} rows in {table} "
              f"({len(sizes)} sizes "
              f"x {len(METHOD_NAMES)} methods expected)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
