"""Runs the filters of the package on a mesh the way the tests need them: observed messages,
VTK's log silenced where a refusal is expected."""
from fcr import vtkFaceClusterHierarchy, vtkVectorRadiositySolve
from fcr.messages import MessageCollector

import meshes


def with_hierarchy(mesh):
    """The mesh as vtkFaceClusterHierarchy outputs it (the hierarchy in field data)."""
    hierarchy = vtkFaceClusterHierarchy()
    hierarchy.SetInputData(mesh)
    hierarchy.Update()
    return hierarchy.GetOutput()


def solve(mesh, quiet=False, arrays=None, **properties):
    """Runs vtkVectorRadiositySolve on `mesh` (which must carry its hierarchy already).

    `arrays` maps an input array index (0 reflectance, 1 emission) to a cell array name;
    `properties` are set as Set<Name>(value). Returns the filter and its MessageCollector."""
    solver = vtkVectorRadiositySolve()
    for index, name in (arrays or {}).items():
        solver.SetInputArrayToProcess(index, 0, 0, 1, name)  # 1: vtkDataObject.FIELD_ASSOCIATION_CELLS
    for name, value in properties.items():
        getattr(solver, "Set" + name)(value)
    solver.SetInputData(mesh)
    messages = MessageCollector(solver)
    if quiet:
        with meshes.quiet_pipeline():
            solver.Update()
    else:
        solver.Update()
    return solver, messages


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
