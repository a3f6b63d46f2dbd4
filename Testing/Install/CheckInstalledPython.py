"""Run by the staged root's python3 (a virtual environment of Debian's /usr/bin/python3 with prefix
ROOT/usr, see StageInstall.py) from a folder outside the source and build trees, with no PYTHONPATH:

    ROOT/usr/bin/python3 CheckInstalledPython.py ROOT

`import fcr` must find the installed package through Debian's site rule (<prefix>/local/lib/
python3.X/dist-packages), and the wrapped module its library through the install's RPATH. The same
folder under the real /usr must be on the sys.path of Debian's own python3 and pvpython, so that
the default prefix /usr/local works there."""
import os
import subprocess
import sys

import staged

root = os.path.realpath(sys.argv[1])
site_dir = "local/lib/python%d.%d/dist-packages" % sys.version_info[:2]

import fcr  # noqa: E402
from fcr import vtkFaceClusterHierarchy, vtkRadiosityToPoints, vtkVectorRadiositySolve  # noqa: E402,F401

failures = []
package = os.path.realpath(os.path.dirname(fcr.__file__))
if package != os.path.join(root, "usr", site_dir, "fcr"):
    failures.append(f"fcr imported from {package}, not from the staged install")
# The wrapped module's library, as the dynamic loader found it (through the RPATH $ORIGIN/../../..).
libraries, failure = staged.loaded_from("libFaceClusterRadiosityFilters", os.path.join(root, "usr", "local", "lib"))
failures.append(failure)

hierarchy = vtkFaceClusterHierarchy()
if hierarchy.GetClassName() != "vtkFaceClusterHierarchy":
    failures.append("the wrapped class does not construct")

# The real default: Debian's python3 and pvpython list /usr/local/lib/python3.X/dist-packages.
environment = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
for interpreter in (os.path.join(sys.base_prefix, "bin", "python3"), os.path.join(root, "usr", "bin", "pvpython")):
    listed = subprocess.run([interpreter, "-c", "import sys; print('\\n'.join(sys.path))"], env=environment,
                            capture_output=True, text=True).stdout.split()
    if os.path.join("/usr", site_dir) not in listed:
        failures.append(f"{interpreter} does not have /usr/{site_dir} on sys.path: {listed}")

staged.finish(failures, f"import fcr: {package}, library {libraries}; /usr/{site_dir} is on the default "
              "sys.path of python3 and pvpython")
