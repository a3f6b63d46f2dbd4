"""The command line: ``python3 -m fcr hierarchy MESH -o OUT.vtp [--png OUT.png]``."""
import argparse
import sys
import time

from . import files
from .messages import MessageCollector
from .progress import ProgressBar


def _hierarchy(args):
    from . import vtkFaceClusterHierarchy

    mesh = files.read_mesh(args.mesh)
    hierarchy = vtkFaceClusterHierarchy()
    hierarchy.SetInputData(mesh)
    hierarchy.SetClusterCount(args.clusters)
    hierarchy.SetPlanarityWeight(args.planarity_weight)
    hierarchy.SetOrientationWeight(args.orientation_weight)
    hierarchy.SetShapeWeight(args.shape_weight)
    hierarchy.SetBalanceWeight(args.balance_weight)
    hierarchy.SetSizeWeight(args.size_weight)
    hierarchy.SetCoverageWeight(args.coverage_weight)
    messages = MessageCollector(hierarchy)
    bar = None if args.quiet else ProgressBar("Face cluster hierarchy")
    if bar:
        bar.watch(hierarchy)
    start = time.monotonic()
    hierarchy.Update()
    seconds = time.monotonic() - start
    if bar:
        bar.finish()
    for warning in messages.warnings:
        print(f"warning: {warning}", file=sys.stderr)
    if messages.errors:
        for error in messages.errors:
            print(f"error: {error}", file=sys.stderr)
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


def build_parser():
    from . import vtkFaceClusterHierarchy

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
    hierarchy.add_argument("--clusters", type=int, default=100,
                           help="clusters in the cut labelled FaceClusterId (default 100)")
    defaults = vtkFaceClusterHierarchy()
    for name, text in (("planarity", "plane fit error"), ("orientation", "normals against the plane"),
                       ("shape", "irregularity growth"), ("balance", "lopsided merges"),
                       ("size", "log2 of merged area over mesh area"),
                       ("coverage", "merged area over mesh area")):
        value = getattr(defaults, f"Get{name.capitalize()}Weight")()
        hierarchy.add_argument(f"--{name}-weight", type=float, default=value,
                               help=f"weight of the {name} term ({text}); default {value:g}")
    hierarchy.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    hierarchy.set_defaults(run=_hierarchy)
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except files.MeshFileError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
