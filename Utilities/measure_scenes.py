"""Face counts and generation times of vtkRadiositySceneSource against TargetFaceCount (the
table in Documentation/scenes.md):
    PYTHONPATH=build/python /usr/bin/python3 Utilities/measure_scenes.py [--targets 10000,100000,...]
"""
import argparse
import time

from fcr.scenes import make_scene


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--targets", default="10000,100000,1000000,3000000")
    parser.add_argument("--scenes", default="museum,furnace-sphere,pebbles")
    parser.add_argument("--pebbles", type=int, default=10_000)
    args = parser.parse_args()
    print("| scene | target | faces | off by | seconds |")
    print("| --- | ---: | ---: | ---: | ---: |")
    for name in args.scenes.split(","):
        for target in (int(t) for t in args.targets.split(",")):
            extra = {"pebbles": args.pebbles} if name == "pebbles" else {}
            source = make_scene(name, faces=target, **extra)
            start = time.monotonic()
            source.Update()
            seconds = time.monotonic() - start
            faces = source.GetOutput().GetNumberOfCells()
            label = f"{name} ({args.pebbles:,} pebbles)" if extra else name
            print(f"| {label} | {target:,} | {faces:,} | {100.0 * (faces / target - 1.0):+.2f}% | {seconds:.2f} |",
                  flush=True)


if __name__ == "__main__":
    main()
