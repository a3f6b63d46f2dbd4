"""Runs the filters of the package on a mesh the way the tests need them: observed messages,
VTK's log silenced where a refusal is expected."""
from fcr import vtkFaceClusterHierarchy, vtkRadiosityToPoints, vtkVectorRadiositySolve
from fcr.messages import MessageCollector

import meshes


def with_hierarchy(mesh):
    """The mesh as vtkFaceClusterHierarchy outputs it (the hierarchy in field data)."""
    hierarchy = vtkFaceClusterHierarchy()
    hierarchy.SetInputData(mesh)
    hierarchy.Update()
    return hierarchy.GetOutput()


def run(algorithm, mesh, quiet=False, arrays=None, **properties):
    """Updates `algorithm` on `mesh`: `arrays` maps an input array index to a cell array name,
    `properties` are set as Set<Name>(value); `quiet` silences VTK's log where a refusal is
    expected. Returns the algorithm and its MessageCollector."""
    for index, name in (arrays or {}).items():
        algorithm.SetInputArrayToProcess(index, 0, 0, 1, name)  # 1: vtkDataObject.FIELD_ASSOCIATION_CELLS
    for name, value in properties.items():
        getattr(algorithm, "Set" + name)(value)
    algorithm.SetInputData(mesh)
    messages = MessageCollector(algorithm)
    if quiet:
        with meshes.quiet_pipeline():
            algorithm.Update()
    else:
        algorithm.Update()
    return algorithm, messages


def solve(mesh, quiet=False, arrays=None, **properties):
    """Runs vtkVectorRadiositySolve on `mesh` (which must carry its hierarchy already).

    `arrays` maps an input array index (0 reflectance, 1 emission) to a cell array name;
    `properties` are set as Set<Name>(value). Returns the filter and its MessageCollector."""
    return run(vtkVectorRadiositySolve(), mesh, quiet, arrays, **properties)


def to_points(mesh, quiet=False, array=None, **properties):
    """Runs vtkRadiosityToPoints on `mesh`, with the cell array `array` as radiosity if given;
    returns the filter and its MessageCollector."""
    return run(vtkRadiosityToPoints(), mesh, quiet, None if array is None else {0: array}, **properties)


def statistic(data, name):
    """The value of the field array RadiositySolve<name>."""
    return data.GetFieldData().GetArray("RadiositySolve" + name).GetValue(0)


def check_progress_rises(test, algorithm):
    """Updates `algorithm` and checks, with the unittest.TestCase `test`, that its ProgressEvents
    come several times, never go back, pass between 0 and 1 and end at 1."""
    from vtkmodules.vtkCommonCore import vtkCommand

    seen = []
    algorithm.AddObserver(vtkCommand.ProgressEvent, lambda caller, event: seen.append(caller.GetProgress()))
    algorithm.Update()
    test.assertGreaterEqual(len(seen), 3, seen)
    test.assertEqual(seen, sorted(seen))
    test.assertEqual(seen[-1], 1.0)
    test.assertTrue(any(0.0 < p < 1.0 for p in seen), seen)


def update_aborting(algorithm):
    """Updates `algorithm`, asking it to abort at its first progress event; returns its
    MessageCollector."""
    from vtkmodules.vtkCommonCore import vtkCommand

    algorithm.AddObserver(vtkCommand.ProgressEvent, lambda caller, event: caller.SetAbortExecute(1))
    messages = MessageCollector(algorithm)
    with meshes.quiet_pipeline():
        algorithm.Update()
    return messages
