"""A terminal progress bar fed by VTK's ProgressEvent."""
import sys
import time

from vtkmodules.vtkCommonCore import vtkCommand


class ProgressBar:
    """Draws ``label [#####.....]  42%  3.1 s`` on a terminal; on a pipe or file it writes a
    line every 10 % instead, so logs stay short."""

    def __init__(self, label, stream=None, width=30):
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        self.width = width
        self.start = time.monotonic()
        self.interactive = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.last_step = -1

    def update(self, fraction):
        fraction = min(max(fraction, 0.0), 1.0)
        elapsed = time.monotonic() - self.start
        if self.interactive:
            filled = int(round(fraction * self.width))
            bar = "#" * filled + "." * (self.width - filled)
            self.stream.write(f"\r{self.label} [{bar}] {100 * fraction:5.1f}%  {elapsed:6.1f} s")
            self.stream.flush()
        else:
            step = int(fraction * 10)
            if step > self.last_step:
                self.last_step = step
                self.stream.write(f"{self.label}: {100 * fraction:3.0f}%  {elapsed:.1f} s\n")
                self.stream.flush()

    def finish(self):
        if self.interactive:
            self.update(1.0)
            self.stream.write("\n")
            self.stream.flush()
        elif self.last_step < 10:
            self.update(1.0)

    def watch(self, algorithm):
        """Follows ``algorithm``'s ProgressEvent; returns the observer tag."""
        return algorithm.AddObserver(
            vtkCommand.ProgressEvent, lambda caller, event: self.update(caller.GetProgress()))
