"""Screenshots of the Properties panel of each filter in the real ParaView GUI, for Documentation/.

    /usr/bin/python3 Utilities/grab_property_panels.py PLUGIN.so OUTPUT_FOLDER

For each filter, starts its own Xvfb (with -fbdir, which keeps the screen in an XWD file) and
`paraview --dr --script=...` that builds the Cornell box pipeline as a GUI user does (each filter
applied before the next) and makes that filter active. Then it enlarges ParaView's window (there is
no window manager to do it), grabs the Properties dock, clicks the gear for the advanced properties
and grabs it again, and ends the two processes it started. Writes panel_<Filter>.png and
panel_<Filter>_advanced.png. Needs Xvfb, libX11 and libXtst (all pulled in by ParaView's packages).
"""
import ctypes
import os
import struct
import subprocess
import sys
import tempfile
import time

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCREEN = (1500, 2000)
WINDOW = (1400, 1900)
# Where the Properties dock and its gear button sit in a 1400 x 1900 ParaView 5.11 window with
# ParaView's default layout (measured on a full-screen grab).
DOCK = (0, 790, 292, 1880)
GEAR = (271, 859)
# The blue bar of the collapse button on each section header (Properties, Display, View) runs
# through this column; the filter's own properties end above the second header.
SECTION_BAR_COLUMN = 27
SECTION_HEADER_HALF_HEIGHT = 18
VIEW_FRAME_ROW = 1500
FILTERS = ["FaceClusterHierarchy", "VectorRadiositySolve", "RadiosityToPoints"]

SCRIPT = """
from paraview.simple import *
LoadPlugin({plugin!r}, remote=False, ns=globals())
reader = XMLPolyDataReader(registrationName="cornell_box.vtp", FileName=[{scene!r}])
reader.UpdatePipeline()
clusters = FaceClusterHierarchy(Input=reader)
clusters.UpdatePipeline()
lit = VectorRadiositySolve(Input=clusters)
lit.UpdatePipeline()
smooth = RadiosityToPoints(Input=lit)
smooth.UpdatePipeline()
# Nothing shown: a shown filter's Display section (combined into the panel) widens the dock's
# content beyond the dock and clips the filter's own fields.
SetActiveSource({{"FaceClusterHierarchy": clusters, "VectorRadiositySolve": lit, "RadiosityToPoints": smooth}}[{active!r}])
open({ready!r}, "w").write("ready")
"""


class Display:
    """Xlib and XTest through ctypes: the top-level window, resizing and a mouse click."""

    def __init__(self, name):
        self.x = ctypes.CDLL("libX11.so.6")
        self.xtst = ctypes.CDLL("libXtst.so.6")
        self.x.XOpenDisplay.restype = ctypes.c_void_p
        self.x.XDefaultRootWindow.restype = ctypes.c_ulong
        self.x.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
        self.x.XQueryTree.argtypes = [ctypes.c_void_p, ctypes.c_ulong] + [ctypes.c_void_p] * 4
        self.x.XGetWindowAttributes.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_void_p]
        self.x.XMoveResizeWindow.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int,
                                             ctypes.c_uint, ctypes.c_uint]
        self.x.XFlush.argtypes = [ctypes.c_void_p]
        self.xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                                                   ctypes.c_ulong]
        self.xtst.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
        self.display = self.x.XOpenDisplay(name.encode())
        if not self.display:
            raise RuntimeError(f"cannot open display {name}")

    def largest_window(self):
        root = self.x.XDefaultRootWindow(self.display)
        parent, top = ctypes.c_ulong(), ctypes.c_ulong()
        children, count = ctypes.POINTER(ctypes.c_ulong)(), ctypes.c_uint()
        self.x.XQueryTree(self.display, root, ctypes.byref(top), ctypes.byref(parent), ctypes.byref(children),
                          ctypes.byref(count))
        attributes = (ctypes.c_int * 64)()  # XWindowAttributes starts x, y, width, height
        sizes = []
        for i in range(count.value):
            self.x.XGetWindowAttributes(self.display, children[i], attributes)
            sizes.append((attributes[2] * attributes[3], children[i]))
        return max(sizes)[1]

    def resize(self, window, width, height):
        self.x.XMoveResizeWindow(self.display, window, 0, 0, width, height)
        self.x.XFlush(self.display)

    def click(self, x, y):
        self.xtst.XTestFakeMotionEvent(self.display, 0, x, y, 0)
        self.xtst.XTestFakeButtonEvent(self.display, 1, 1, 0)
        self.xtst.XTestFakeButtonEvent(self.display, 1, 0, 0)
        self.x.XFlush(self.display)


def read_xwd(path):
    """The screen Xvfb keeps in an XWD file (32 bits per pixel, least significant byte first), as rows of RGB."""
    data = open(path, "rb").read()
    fields = struct.unpack(">25I", data[:100])
    header, width, height, bits, row_bytes, colours = fields[0], fields[4], fields[5], fields[11], fields[12], fields[19]
    if bits != 32 or fields[7] != 0:
        raise RuntimeError(f"unexpected XWD layout: {bits} bits per pixel, byte order {fields[7]}")
    start = header + 12 * colours
    pixels = numpy.frombuffer(data, numpy.uint8, row_bytes * height, start).reshape(height, row_bytes // 4, 4)
    return pixels[:, :width, 2::-1]  # BGRX -> RGB


def write_png(rows, path):
    height, width, _ = rows.shape
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    flipped = numpy.ascontiguousarray(rows[::-1]).reshape(-1, 3)  # VTK's rows run bottom-up
    image.GetPointData().SetScalars(numpy_to_vtk(flipped, deep=True))
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


def filter_section(screen):
    """The dock cut below the filter's own properties (above the Display section's header), and
    at the blue frame of the active render view on its right (the dock widens with its labels)."""
    left, top, right, bottom = DOCK
    row = screen[VIEW_FRAME_ROW, :, :].astype(int)
    frame = numpy.flatnonzero((row[:, 2] > 200) & (row[:, 0] < 80) & (row[:, 1] < 80))
    if len(frame):
        right = int(frame[0]) - 8
    column = screen[top:bottom, SECTION_BAR_COLUMN].astype(int)
    bar_rows = numpy.flatnonzero((column[:, 2] > 150) & (column[:, 0] < 120))
    starts = [row for i, row in enumerate(bar_rows) if i == 0 or row - bar_rows[i - 1] > 5]
    if len(starts) >= 2:
        bottom = top + starts[1] - SECTION_HEADER_HALF_HEIGHT
    return screen[top:bottom, left:right]


def wait_for(path, seconds):
    end = time.monotonic() + seconds
    while not os.path.exists(path):
        if time.monotonic() > end:
            raise RuntimeError(f"ParaView did not get ready in {seconds} s")
        time.sleep(0.5)


def grab(plugin, output, name, display_number):
    scratch = tempfile.mkdtemp(prefix="fcr-panels-")
    ready = os.path.join(scratch, "ready")
    script = os.path.join(scratch, "panel.py")
    with open(script, "w") as file:
        file.write(SCRIPT.format(plugin=plugin, scene=os.path.join(SOURCE, "Data", "cornell_box.vtp"),
                                 active=name, ready=ready))
    display = f":{display_number}"
    xvfb = subprocess.Popen(["Xvfb", display, "-screen", "0", f"{SCREEN[0]}x{SCREEN[1]}x24", "-fbdir", scratch],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    paraview = None
    try:
        time.sleep(2)
        paraview = subprocess.Popen(["paraview", "--dr", f"--script={script}"], env=dict(os.environ, DISPLAY=display),
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wait_for(ready, 120)
        time.sleep(3)
        x = Display(display)
        x.resize(x.largest_window(), *WINDOW)
        time.sleep(3)
        frame = os.path.join(scratch, "Xvfb_screen0")
        if os.environ.get("FCR_PANEL_SCREEN"):  # the whole screen, to measure DOCK and GEAR
            write_png(read_xwd(frame), os.environ["FCR_PANEL_SCREEN"])
        write_png(filter_section(read_xwd(frame)), os.path.join(output, f"panel_{name}.png"))
        x.click(*GEAR)
        x.click(WINDOW[0] // 2, WINDOW[1] - 100)  # off the gear, into the render view
        time.sleep(3)
        write_png(filter_section(read_xwd(frame)), os.path.join(output, f"panel_{name}_advanced.png"))
        print(f"{name}: panel_{name}.png, panel_{name}_advanced.png")
    finally:
        for process in (paraview, xvfb):
            if process:
                process.terminate()
                process.wait()


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    os.makedirs(sys.argv[2], exist_ok=True)
    for index, filter_name in enumerate(os.environ.get("FCR_PANEL_FILTERS", ",".join(FILTERS)).split(",")):
        grab(os.path.abspath(sys.argv[1]), sys.argv[2], filter_name, 90 + index)
