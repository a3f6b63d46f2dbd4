"""The scene library on the command line:
``python3 -m fcr scene NAME -o OUT.vtp [--faces N] [--pebbles N] [--seed N]``.

NAME is one of ``cornell-box``, ``museum``, ``furnace-sphere``, ``pebbles`` (vtkRadiositySceneSource)."""
import sys
import time

# Command-line names of the scenes and the setter of vtkRadiositySceneSource for each.
SCENES = {
    "cornell-box": "SetSceneToCornellBox",
    "museum": "SetSceneToMuseum",
    "furnace-sphere": "SetSceneToFurnaceSphere",
    "pebbles": "SetSceneToPebbles",
}


def make_scene(name, faces=None, pebbles=None, seed=None, reflectance=None, emission=None):
    """A configured vtkRadiositySceneSource for the scene ``name`` (a key of SCENES); the
    arguments left None keep the source's defaults."""
    from . import vtkRadiositySceneSource

    if name not in SCENES:
        raise ValueError(f"unknown scene {name!r}; the scenes are {', '.join(SCENES)}")
    source = vtkRadiositySceneSource()
    getattr(source, SCENES[name])()
    for value, setter in ((faces, source.SetTargetFaceCount), (pebbles, source.SetPebbleCount), (seed, source.SetSeed),
                          (reflectance, source.SetFurnaceReflectance), (emission, source.SetFurnaceEmission)):
        if value is not None:
            setter(value)
    return source


def _in_range(low, high, what):
    def parse(text):
        import argparse

        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number of {what}, not {text!r}")
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"{what} must be between {low:,} and {high:,}, not {value:,}")
        return value
    return parse


def _run(args):
    from . import files
    from .cli import _update

    source = make_scene(args.name, args.faces, args.pebbles, args.seed, args.reflectance, args.emission)
    start = time.monotonic()
    seconds = _update(source, "Scene", args.quiet)
    if seconds is None:
        return 1
    output = source.GetOutput()
    files.write_mesh(output, args.output)
    print(f"{args.name}: {output.GetNumberOfCells():,} faces, {output.GetNumberOfPoints():,} points, "
          f"{time.monotonic() - start:.2f} s -> {args.output}")
    return 0


def add_command(commands):
    """Adds the ``scene`` command to the subparsers ``commands`` of the command line."""
    scene = commands.add_parser(
        "scene", help="write a ready-made scene with Reflectance and Emission",
        description="Writes a scene of vtkRadiositySceneSource to a .vtp file: cell arrays Reflectance, "
                    "Emission and PartId (QuadId for the Cornell box), ready for `solve`. cornell-box: the "
                    "published Cornell box (mm); museum: a gallery (m) with a skylight, lights, a stone floor, "
                    "a podium and bunnies; furnace-sphere: a closed sphere seen from inside, exact answer "
                    "B = e / (1 - rho); pebbles: a pile of separate pebbles on a floor under a light.")
    scene.add_argument("name", choices=list(SCENES), help="the scene")
    scene.add_argument("-o", "--output", required=True, help="output .vtp (or .vtk, .ply) file")
    scene.add_argument("--faces", type=_in_range(100, 50_000_000, "faces"),
                       help="about how many triangles (museum, furnace-sphere, pebbles; default 100,000)")
    scene.add_argument("--pebbles", type=_in_range(1, 100_000, "pebbles"), help="pebbles in the pile (default 1,000)")
    scene.add_argument("--seed", type=int, help="seed of the pebbles (default 1)")
    scene.add_argument("--reflectance", type=float, help="furnace-sphere: grey reflectance in [0, 0.99] (default 0.5)")
    scene.add_argument("--emission", type=float, help="furnace-sphere: emission, W/m^2 (default 1)")
    scene.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    scene.set_defaults(run=_run)
    return scene


if __name__ == "__main__":
    from .cli import main

    sys.exit(main(["scene"] + sys.argv[1:]))
