"""Collects the errors and warnings a VTK algorithm reports, so scripts can show them plainly
and act on them instead of reading VTK's log."""
from vtkmodules.vtkCommonCore import vtkCommand


class MessageCollector:
    """Observes ``algorithm``'s ErrorEvent and WarningEvent.

    ``errors`` and ``warnings`` hold the messages' text without VTK's file, line and object
    address prefix. While a collector observes an algorithm, VTK does not also print them.
    """

    def __init__(self, algorithm):
        self.errors = []
        self.warnings = []
        algorithm.AddObserver(vtkCommand.ErrorEvent, self._on_error)
        algorithm.AddObserver(vtkCommand.WarningEvent, self._on_warning)

    @staticmethod
    def clean(message):
        text = (message or "").strip()
        return text.split("): ", 1)[-1] if "): " in text else text

    def _on_error(self, caller, event, text=None):
        self.errors.append(self.clean(text))

    _on_error.CallDataType = "string0"

    def _on_warning(self, caller, event, text=None):
        self.warnings.append(self.clean(text))

    _on_warning.CallDataType = "string0"
