"""Stages `cmake --install` of the build into a scratch root that stands for `/`, so the tests can
use what was installed through the same default look-ups as on the real machine, without
touching /usr/local:

- ROOT/usr/local/...   `DESTDIR=ROOT cmake --install BUILD --prefix /usr/local` (the default prefix);
- ROOT/usr             a virtual environment of Debian's python3 over the system's packages, so
                       ROOT/usr/bin/python3 applies Debian's site rule "<prefix>/local/lib/python3.X/
                       dist-packages" to ROOT/usr exactly as /usr/bin/python3 applies it to /usr;
- ROOT/usr/bin/{pvpython,pvbatch,paraview}  links to Debian's ParaView executables: ParaView loads
                       the plugins found in the folder `plugins` beside the executable it was started
                       as, so these load ROOT/usr/bin/plugins as /usr/bin/pvpython loads /usr/bin/plugins;
- ROOT/work            an empty folder outside the source and build trees to run the tests from.

    StageInstall.py stage ROOT BUILD PVPYTHON     install and check the layout
    StageInstall.py unstage ROOT BUILD            uninstall with the manifest (the uninstall target's
                                                  script), check nothing is left, remove ROOT
"""
import os
import shutil
import subprocess
import sys

PREFIX = "/usr/local"
# What users and ParaView look for, relative to ROOT (checked after the install).
EXPECTED = [
    "usr/local/lib/python{v}/dist-packages/fcr/__init__.py",
    "usr/local/lib/python{v}/dist-packages/fcr/__main__.py",
    "usr/local/lib/paraview-5.11/plugins/FaceClusterRadiosity/FaceClusterRadiosity.so",
    "usr/bin/plugins/FaceClusterRadiosity/FaceClusterRadiosity.so",
]


def clean_environment():
    """The environment of a user who set nothing for this project."""
    env = dict(os.environ)
    for name in ("PYTHONPATH", "PYTHONHOME", "LD_LIBRARY_PATH", "PV_PLUGIN_PATH", "PV_PLUGIN_CONFIG_FILE"):
        env.pop(name, None)
    return env


def run(command, **kwargs):
    print("$", " ".join(command), flush=True)
    subprocess.run(command, check=True, **kwargs)


def stage(root, build, pvpython):
    if os.path.exists(root):
        shutil.rmtree(root)
    os.makedirs(os.path.join(root, "work"))
    # The build's own manifest records a real install; keep it and take this one aside.
    manifest = os.path.join(build, "install_manifest.txt")
    saved = open(manifest, "rb").read() if os.path.exists(manifest) else None
    env = clean_environment()
    env["DESTDIR"] = root
    try:
        run(["cmake", "--install", build, "--prefix", PREFIX], env=env)
        shutil.move(manifest, os.path.join(root, "install_manifest.txt"))
    finally:
        if saved is not None:
            with open(manifest, "wb") as file:
                file.write(saved)
    run([sys.executable, "-m", "venv", "--without-pip", "--system-site-packages", os.path.join(root, "usr")],
        env=clean_environment())
    bin_dir = os.path.dirname(os.path.abspath(pvpython))
    for name in ("pvpython", "pvbatch", "paraview"):
        os.symlink(os.path.join(bin_dir, name), os.path.join(root, "usr", "bin", name))

    version = "%d.%d" % sys.version_info[:2]
    missing = [p for p in (e.format(v=version) for e in EXPECTED) if not os.path.exists(os.path.join(root, p))]
    if missing:
        sys.exit(f"error: {len(missing)} installed files missing under {root}: {missing}")
    with open(os.path.join(root, "install_manifest.txt")) as file:
        installed = file.read().split()
    print(f"staged {len(installed)} installed files under {root}{PREFIX} and its link under {root}/usr/bin/plugins")


def unstage(root, build):
    source = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env = clean_environment()
    env["DESTDIR"] = root
    run(["cmake", f"-DMANIFEST={os.path.join(root, 'install_manifest.txt')}", "-P",
         os.path.join(source, "CMake", "Uninstall.cmake")], env=env)
    left = []
    for top in ("usr/local", "usr/bin/plugins"):
        for folder, _, names in os.walk(os.path.join(root, top)):
            left += [os.path.join(folder, name) for name in names]
    if left:
        sys.exit(f"error: the uninstall left {len(left)} files: {left[:10]}")
    shutil.rmtree(root)
    print(f"uninstalled: nothing left of the install under {root}")


if __name__ == "__main__":
    if len(sys.argv) == 5 and sys.argv[1] == "stage":
        stage(*sys.argv[2:5])
    elif len(sys.argv) == 4 and sys.argv[1] == "unstage":
        unstage(*sys.argv[2:4])
    else:
        sys.exit(__doc__)
