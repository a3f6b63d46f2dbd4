"""What the checks of the staged install share (imported from beside them)."""
import os
import sys


def loaded_from(library, folder):
    """The real paths the process mapped `library` from, and a failure text unless all are under folder."""
    with open("/proc/self/maps") as maps:
        paths = sorted({os.path.realpath(line.split()[-1]) for line in maps if library in line})
    if not paths or any(not path.startswith(folder + "/") for path in paths):
        return paths, f"{library} loaded from {paths}, not from {folder}"
    return paths, None


def finish(failures, success):
    """Prints the failures and exits 1, or prints the success line."""
    failures = [failure for failure in failures if failure]
    for failure in failures:
        print("FAILED: " + failure)
    if failures:
        sys.exit(1)
    print(success)
