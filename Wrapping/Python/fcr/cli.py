"""The command line: ``python3 -m fcr hierarchy MESH -o OUT.vtp [--png OUT.png]``,
``python3 -m fcr solve MESH -o OUT.vtp [--points] [--png OUT.png] [--elements-png OUT.png]`` and the
whole job ``python3 -m fcr solve MESH -o OUT`` (OUT.vtp, OUT.ply, OUT.glb and OUT.png)."""
import argparse
import math
import os
import sys
import time

from . import files, materials
from .messages import MessageCollector
from .progress import ProgressBar


def _update(algorithm, label, quiet):
    """Runs `algorithm` with a progress bar (unless quiet) and prints its warnings and errors.
    Returns the seconds it took, or None when it reported an error."""
    messages = MessageCollector(algorithm)
    bar = None if quiet else ProgressBar(label)
    if bar:
        bar.watch(algorithm)
    start = time.monotonic()
    algorithm.Update()
    seconds = time.monotonic() - start
    if bar:
        bar.finish()
    for warning in messages.warnings:
        print(f"warning: {warning}", file=sys.stderr)
    for error in messages.errors:
        print(f"error: {error}", file=sys.stderr)
    return None if messages.errors else seconds


def _new_hierarchy(args, mesh):
    from . import vtkFaceClusterHierarchy

    hierarchy = vtkFaceClusterHierarchy()
    hierarchy.SetInputData(mesh)
    hierarchy.SetClusterCount(args.clusters)
    hierarchy.SetPlanarityWeight(args.planarity_weight)
    hierarchy.SetOrientationWeight(args.orientation_weight)
    hierarchy.SetShapeWeight(args.shape_weight)
    hierarchy.SetBalanceWeight(args.balance_weight)
    hierarchy.SetSizeWeight(args.size_weight)
    hierarchy.SetCoverageWeight(args.coverage_weight)
    return hierarchy


def _hierarchy(args):
    hierarchy = _new_hierarchy(args, files.read_mesh(args.mesh))
    seconds = _update(hierarchy, "Face cluster hierarchy", args.quiet)
    if seconds is None:
        return 1
    output = hierarchy.GetOutput()
    if output.GetNumberOfCells() == 0:
        print(f"error: {args.mesh} has no faces to cluster", file=sys.stderr)
        return 1
    files.write_mesh(output, args.output)
    nodes = output.GetFieldData().GetArray("FaceClusterHierarchyTopology")
    topology_nodes = nodes.GetNumberOfTuples() if nodes else 0
    trees = 2 * output.GetNumberOfCells() - topology_nodes if nodes else 0
    print(f"{args.mesh}: {output.GetNumberOfCells()} faces, {topology_nodes} hierarchy nodes in {trees} "
          f"trees, {seconds:.2f} s -> {args.output}")
    if args.png:
        from . import rendering

        rendering.save_png(rendering.cluster_scene(output), args.png)
        print(f"picture of the {args.clusters} clusters -> {args.png}")
    return 0


def missing_materials(mesh, args):
    """The sentence saying which material arrays the mesh lacks and how to add them, or None
    (`args`: the mesh file name `mesh` and the array names `reflectance` and `emission`)."""
    cells = mesh.GetCellData()
    lacks = [name for name in (args.reflectance, args.emission) if cells.GetArray(name) is None]
    if not lacks:
        return None
    missing = [f"no cell array '{name}' ({what})" for name, what in (
        (args.reflectance, "per-face reflectance, 3 components in [0, 1) or 1 for grey"),
        (args.emission, "per-face emission, W per unit area, 3 components or 1"))
        if name in lacks]
    how = []
    if args.mesh.lower().endswith(".obj"):
        how.append("in the .obj's .mtl, give each material a diffuse colour 'Kd r g b' and the lights an emission "
                   "'Ke r g b' (the .obj names it with mtllib and its faces with usemtl)")
    else:
        how.append("save the mesh as .vtp or .vtk with those cell arrays (e.g. ParaView's Calculator on cell data), "
                   "or as .obj with a .mtl giving Kd and, for the lights, Ke")
    if args.reflectance in lacks:
        how.append("--default-reflectance R gives every face the grey reflectance R")
    return (f"{args.mesh} has {' and '.join(missing)}; the solver needs both. To add them: {'; '.join(how)}. "
            f"Cell arrays of other names: --reflectance and --emission. Or try a ready-made scene: python3 -m fcr scene --help")


def _outputs(args):
    """The files the solved mesh goes to: -o OUT.ext alone, -o OUT without an extension for the
    whole set OUT.vtp, OUT.ply, OUT.glb (and OUT.png, unless --png names another), plus --ply and
    --glb. Vertex colours (.ply, .glb) need vtkRadiosityToPoints: they turn --points on."""
    stem, extension = os.path.splitext(args.output)
    if extension:
        outputs = [args.output]
    else:
        outputs = [stem + ".vtp", stem + ".ply", stem + ".glb"]
        if args.png is None:
            args.png = stem + ".png"
            args.png_optional = True
    outputs += [path for path in (args.ply, args.glb) if path]
    for path in outputs:
        if os.path.splitext(path)[1].lower() not in files.WRITABLE:
            raise files.MeshFileError(f"{path}: cannot write {os.path.splitext(path)[1]!r}; writable are "
                                      f"{', '.join(files.WRITABLE)}, or give -o a name without extension for all")
    if any(os.path.splitext(path)[1].lower() in (".ply", ".glb") for path in outputs):
        args.points = True
    return outputs


def _solve(args):
    from . import vtkVectorRadiositySolve

    args.png_optional = False
    outputs = _outputs(args)
    if args.png_optional and not os.environ.get("DISPLAY"):
        print(f"note: no X server (DISPLAY is not set), so no picture {args.png}; run under xvfb-run -a for it",
              file=sys.stderr)
        args.png = None
    mesh = files.read_mesh(args.mesh)
    try:
        notes = materials.add_materials(mesh, args.mesh, args.reflectance, args.emission, args.default_reflectance)
    except materials.MaterialError as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    for note in notes:
        print(f"materials: {note}")
    problem = missing_materials(mesh, args)
    if problem:
        print(f"error: {problem}", file=sys.stderr)
        return 1
    # A mesh saved by `fcr hierarchy` (or by an earlier solve) brings its hierarchy: reuse it.
    hierarchy = _new_hierarchy(args, mesh)
    hierarchy.ReuseInputHierarchyOn()
    hierarchy_seconds = _update(hierarchy, "Face cluster hierarchy", args.quiet)
    if hierarchy_seconds is None:
        return 1
    solver = vtkVectorRadiositySolve()
    solver.SetInputConnection(hierarchy.GetOutputPort())
    solver.SetInputArrayToProcess(0, 0, 0, 1, args.reflectance)  # 1: cell data
    solver.SetInputArrayToProcess(1, 0, 0, 1, args.emission)
    solver.SetEpsilon(args.epsilon)
    solver.SetSamplesPerLink(args.samples)
    solver.SetMaximumIterations(args.max_iterations)
    solver.SetTwoSided(args.two_sided)
    solver.SetTransferMode(vtkVectorRadiositySolve.SCALAR if args.transfer == "scalar" else vtkVectorRadiositySolve.VECTOR)
    solver.SetNumberOfThreads(args.threads)
    solver.SetSeed(args.seed)
    solver.SetMaximumElements(args.max_elements)
    solver.SetMaximumLinks(args.max_links)
    solver.SetTimeLimit(args.time_limit)
    solver.SetSteppedRefinement(args.stepped_refinement)
    solver.SetFastRayScene(args.fast_ray_scene)
    progressive = args.method == "progressive"
    if args.method == "volumecluster":
        solver.SetMethodToVolumeCluster()
    if progressive:
        if args.elements or args.elements_png:
            print("error: --method progressive has no transport elements; leave out --elements and --elements-png",
                  file=sys.stderr)
            return 1
        solver.SetMethodToProgressive()
        solver.SetProgressiveTolerance(args.progressive_tolerance)
    seconds = _update(solver, "Radiosity solve", args.quiet)
    if seconds is None:
        return 1
    output = solver.GetOutput()
    if output.GetCellData().GetArray("Radiosity") is None:
        print(f"error: {args.mesh} has no faces to light", file=sys.stderr)
        return 1
    points = None
    if args.points:
        points = _points(args, solver)
        if points is None:
            return 1
    for path in outputs:
        files.write_mesh(points if points is not None else output, path)
    if args.elements:
        files.write_mesh(solver.GetOutputDataObject(1), args.elements)

    def stat(name):
        return output.GetFieldData().GetArray("RadiositySolve" + name).GetValue(0)

    converged = "" if stat("Converged") else " (not converged)"
    if progressive:
        print(f"{args.mesh}: {output.GetNumberOfCells()} faces, progressive radiosity {seconds:.2f} s: "
              f"{stat('Shots')} shots, {stat('RaysCast')} rays, unshot {stat('UnshotFraction'):.4f} of the emitted power"
              f"{converged}, energy residual {stat('EnergyResidual'):.4f} -> {', '.join(outputs)}")
    else:
        phases = ", ".join(f"{label} {stat(name + 'Seconds'):.2f}" for label, name in (
            ("setup", "Setup"), ("refine", "Refine"), ("gather", "Gather"), ("push-pull", "PushPull"),
            ("post", "PostProcess")))
        print(f"{args.mesh}: {output.GetNumberOfCells()} faces, hierarchy {hierarchy_seconds:.2f} s, solve {seconds:.2f} s "
              f"({phases} s); {stat('Elements')} elements ({stat('LeafElements')} leaves), {stat('Links')} links, "
              f"{stat('Iterations')} iterations{converged}, energy residual {stat('EnergyResidual'):.4f} -> "
              f"{', '.join(outputs)}")
    if args.elements:
        print(f"transport elements -> {args.elements}")
    if points is not None:
        exposure = points.GetFieldData().GetArray("RadiosityToPointsExposure").GetValue(0)
        print(f"vertex radiosity: {points.GetNumberOfPoints()} points (from {output.GetNumberOfPoints()}), "
              f"{args.points_seconds:.2f} s, RadiosityColor at exposure {exposure:.4g} -> {', '.join(outputs)}")
    if args.png or args.elements_png:
        _solve_pictures(args, output, solver.GetOutputDataObject(1), points)
    return 0


def _points(args, solver):
    """--points: vtkRadiosityToPoints on the solve's output; its output, or None on an error."""
    from . import vtkRadiosityToPoints

    to_points = vtkRadiosityToPoints()
    to_points.SetInputConnection(solver.GetOutputPort())
    to_points.SetReflectanceArrayName(args.reflectance)
    to_points.SetEmissionArrayName(args.emission)
    to_points.SetFeatureAngle(args.feature_angle)
    to_points.SetRefinedMesh(args.refined)
    if args.exposure is not None:
        to_points.SetExposure(args.exposure)
    seconds = _update(to_points, "Vertex radiosity", True)
    if seconds is None:
        return None
    args.points_seconds = seconds
    return to_points.GetOutput()


def camera_option(text):
    """--camera: 'auto', 'fit', 'cornell' or ten numbers (see chosen_camera)."""
    if text in ("auto", "fit", "cornell"):
        return text
    from . import rendering

    try:
        return rendering.Camera.parse(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error))


def _positive_number(text):
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value > 0.0):
        raise argparse.ArgumentTypeError(f"expected a positive number, not {text!r}")
    return value


def reflectance_option(text):
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not 0.0 <= value < 1.0:
        raise argparse.ArgumentTypeError(f"expected a reflectance in [0, 1), not {text!r}")
    return value


def chosen_camera(option, mesh):
    """The rendering.Camera a --camera option (camera_option) means for `mesh`: None to fit it."""
    from . import rendering

    if option == "auto":
        return rendering.default_camera(mesh)
    return {"fit": None, "cornell": rendering.CORNELL_BOX_CAMERA}.get(option, option)


def _solve_pictures(args, output, elements, points=None):
    from . import rendering

    camera = chosen_camera(args.camera, output)
    seen = ("the published Cornell box camera" if camera == rendering.CORNELL_BOX_CAMERA
            else "a camera fitting the mesh" if camera is None else "the given camera")
    if args.png and points is not None:
        exposure = points.GetFieldData().GetArray("RadiosityToPointsExposure").GetValue(0)
        rendering.save_png(rendering.point_colour_scene(points, camera), args.png)
        print(f"picture of the vertex radiosity, smooth RadiosityColor (exposure {exposure:.4g}, {seen}) -> {args.png}")
    elif args.png:
        exposure = args.exposure
        if exposure is None:
            exposure = rendering.radiosity_exposure(output, emission_name=args.emission)
        rendering.save_png(rendering.radiosity_scene(output, camera, exposure=exposure, emission_name=args.emission),
                           args.png)
        print(f"picture of the radiosity (exposure {exposure:.4g}, {seen}) -> {args.png}")
    if args.elements_png:
        rendering.save_png(rendering.elements_scene(elements, camera), args.elements_png)
        print(f"picture of the {elements.GetNumberOfCells()} transport element cells ({seen}) -> {args.elements_png}")


def _add_hierarchy_options(command, defaults):
    command.add_argument("--clusters", type=int, default=100,
                         help="clusters in the cut labelled FaceClusterId (default 100)")
    for name, text in (("planarity", "plane fit error"), ("orientation", "normals against the plane"),
                       ("shape", "irregularity growth"), ("balance", "lopsided merges"),
                       ("size", "log2 of merged area over mesh area"),
                       ("coverage", "merged area over mesh area")):
        value = getattr(defaults, f"Get{name.capitalize()}Weight")()
        command.add_argument(f"--{name}-weight", type=float, default=value,
                             help=f"weight of the {name} term ({text}); default {value:g}")
    command.add_argument("-q", "--quiet", action="store_true", help="no progress bar")


def build_parser():
    from . import vtkFaceClusterHierarchy, vtkVectorRadiositySolve

    parser = argparse.ArgumentParser(
        prog="python3 -m fcr",
        description="Face cluster radiosity (Willmott, Heckbert, Garland 1999) for VTK meshes.")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    hierarchy = commands.add_parser(
        "hierarchy", help="build the face cluster hierarchy of a mesh",
        description="Builds the face cluster hierarchy of a surface mesh (.vtp, .vtk, .ply, .stl, "
                    ".obj) and writes the mesh with the hierarchy in field data to a .vtp file; "
                    "optionally renders the clusters at a cut in random colours.")
    hierarchy.add_argument("mesh", help="input mesh file")
    hierarchy.add_argument("-o", "--output", required=True, help="output .vtp file")
    hierarchy.add_argument("--png", help="also render the clusters to this PNG (needs an X server; "
                                         "use xvfb-run -a without a display)")
    hierarchy_defaults = vtkFaceClusterHierarchy()
    _add_hierarchy_options(hierarchy, hierarchy_defaults)
    hierarchy.set_defaults(run=_hierarchy)

    solve = commands.add_parser(
        "solve", help="solve for the radiosity of a mesh with reflectance and emission",
        description="Computes the radiosity of every face of a mesh (.vtp, .vtk, .ply, .stl, .obj) "
                    "with per-face cell arrays of reflectance and emission, by face cluster "
                    "radiosity, and writes the mesh with the cell arrays Radiosity and Irradiance "
                    "and the solve's statistics (field arrays RadiositySolve*) to a .vtp file. A "
                    "hierarchy saved in the mesh (by `hierarchy`) is reused; otherwise one is built. "
                    "`solve MESH -o OUT` does the whole job: hierarchy, solve and vertex radiosity, "
                    "written to OUT.vtp, OUT.ply and OUT.glb, and a picture OUT.png.")
    solve.add_argument("mesh", help="input mesh file with cell arrays of reflectance and emission, or an .obj whose "
                                    ".mtl gives them (Kd, Ke), or colours (PLY) for the reflectance")
    solve.add_argument("-o", "--output", required=True, metavar="OUT",
                       help="output file: .vtp (or .vtk), or .ply / .glb (vertex colours, turn --points on); or a "
                            "name without extension for the whole job: OUT.vtp, OUT.ply, OUT.glb with --points, and "
                            "the picture OUT.png (skipped with a note when there is no X server)")
    solve.add_argument("--ply", help="also write the vertex-coloured mesh to this .ply (turns --points on)")
    solve.add_argument("--glb", help="also write the vertex-coloured mesh to this binary glTF 2.0 file, unlit, for "
                                     "viewers outside VTK (turns --points on)")
    solve.add_argument("--elements", help="also write the transport elements of the solution to this .vtp")
    solve.add_argument("--png", help="also render the radiosity to this PNG, as the eye would see it: flat face "
                                     "colours, unlit, exposed for the walls (see --exposure), sRGB (needs an X "
                                     "server; use xvfb-run -a without a display)")
    solve.add_argument("--points", action="store_true",
                       help="write the vertex-smoothed mesh of vtkRadiosityToPoints instead: point arrays Radiosity "
                            "and RadiosityColor, vertices split at creases and material boundaries; with --png, "
                            "draw RadiosityColor interpolated smoothly over the faces (exposure by the 99th "
                            "percentile of non-emitting points, by count, unless --exposure)")
    solve.add_argument("--feature-angle", type=float, default=30.0,
                       help="with --points: faces meeting at a sharper angle (degrees) are not averaged (default 30)")
    solve.add_argument("--refined", action="store_true",
                       help="with --points: write the solution's refined mesh, the solver's sub-faces as cells (cell "
                            "array InputFaceId names their input face), so shadows inside big faces show")
    solve.add_argument("--elements-png", metavar="PNG",
                       help="also render the transport elements to this PNG: neighbouring elements in different "
                            "colours, their outlines in thin lines, to see where the solver refined")
    solve.add_argument("--camera", type=camera_option, default="auto",
                       help="camera of the pictures: 'auto' (default) is the published Cornell box camera when the "
                            "mesh is Data/cornell_box.vtp (recognised by its field array QuadNames, which a solved "
                            "copy keeps) and 'fit' otherwise; 'fit' shows the whole mesh from the front, a little "
                            "above and to the right; 'cornell' is the Cornell box camera (eye 278,273,-800 mm "
                            "looking along +z, 39.3 degrees); or x,y,z,dx,dy,dz,upx,upy,upz,angle: eye, viewing "
                            "direction, up and vertical view angle in degrees")
    solve.add_argument("--exposure", type=_positive_number,
                       help="factor from radiosity to display values before clamping to 1 and sRGB encoding; "
                            "default: 1 over the 99th percentile, by area, of the luminance of the faces that "
                            "do not emit (printed; pass it again to compare solves at one exposure)")
    solve.add_argument("--reflectance", default="Reflectance",
                       help="cell array of reflectance, each channel in [0, 1) (default Reflectance)")
    solve.add_argument("--emission", default="Emission",
                       help="cell array of emission, W per unit area (default Emission)")
    solve.add_argument("--default-reflectance", type=reflectance_option, metavar="R",
                       help="grey reflectance in [0, 1) for faces the file gives none (no reflectance array, "
                            "colour or .mtl Kd)")
    solver_defaults = vtkVectorRadiositySolve()
    solve.add_argument("--epsilon", type=float, default=solver_defaults.GetEpsilon(),
                       help="largest error of a link as a fraction of the emitted power; smaller is more "
                            f"accurate and slower (default {solver_defaults.GetEpsilon():g})")
    solve.add_argument("--samples", type=int, default=solver_defaults.GetSamplesPerLink(),
                       help=f"sample pairs per link (default {solver_defaults.GetSamplesPerLink()})")
    solve.add_argument("--max-iterations", type=int, default=solver_defaults.GetMaximumIterations(),
                       help=f"gather sweeps at most (default {solver_defaults.GetMaximumIterations()})")
    solve.add_argument("--two-sided", action="store_true",
                       help="faces emit and reflect on both sides (adds RadiosityBack, IrradianceBack)")
    solve.add_argument("--method", choices=("facecluster", "volumecluster", "progressive"), default="facecluster",
                       help="face cluster radiosity (default); hierarchical radiosity with volume clustering (HRVC), "
                            "the paper's baseline (its cost grows with the faces); or progressive shooting radiosity "
                            "on the input faces (slow: its cost grows with the square of the faces); "
                            "Documentation/methods.md")
    solve.add_argument("--progressive-tolerance", type=float, default=solver_defaults.GetProgressiveTolerance(),
                       help="with --method progressive: stop when the unshot power is below this fraction of the "
                            f"emitted power (default {solver_defaults.GetProgressiveTolerance()})")
    solve.add_argument("--transfer", choices=("vector", "scalar"), default="vector",
                       help="how links carry light: irradiance vectors (default) or scalars, for comparison")
    solve.add_argument("--threads", type=int, default=solver_defaults.GetNumberOfThreads(),
                       help="threads, 0 for one per core (default); the result does not depend on it")
    solve.add_argument("--seed", type=int, default=solver_defaults.GetSeed(),
                       help=f"seed of the sample patterns (default {solver_defaults.GetSeed()})")
    solve.add_argument("--max-elements", type=int, default=0,
                       help="budget: at most this many transport elements (0: no limit); refinement stops there "
                            "with a warning, and the solution is finished on what there is")
    solve.add_argument("--max-links", type=int, default=0, help="budget: at most this many links (0: no limit)")
    solve.add_argument("--time-limit", type=float, default=0.0,
                       help="budget: seconds of refinement (0: no limit; the first, coarsest pass always finishes)")
    solve.add_argument("--stepped-refinement", action="store_true",
                       help="refine in passes of falling Epsilon (from 1e-2, 4x per pass), each followed by a gather: "
                            "more accurate on the bunny box at about the same time, less on some analytic scenes "
                            "(Documentation/methods.md)")
    solve.add_argument("--fast-ray-scene", action="store_true",
                       help="build the ray scene with Embree's fast build, rebuilt with its default build once the "
                            "solve has cast four rays per face: faster for coarse solves of large meshes, slower "
                            "for fine ones (FastRayScene; Documentation/solver.md)")
    _add_hierarchy_options(solve, hierarchy_defaults)
    solve.set_defaults(run=_solve)

    from . import scenes

    scenes.add_command(commands)

    from .metrics import add_compare_command

    add_compare_command(commands)
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except files.MeshFileError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
