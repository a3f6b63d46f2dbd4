"""Face cluster radiosity for VTK (Willmott, Heckbert, Garland 1999).

    from fcr import vtkFaceClusterHierarchy, vtkVectorRadiositySolve, vtkRadiosityToPoints
    from fcr import vtkRadiosityReference   # Monte Carlo reference; fcr.metrics compares results

The filters are VTK algorithms: wire them into a pipeline like any other. ``python3 -m fcr``
is the command line.
"""
from .FaceClusterRadiosityFilters import *  # noqa: F401,F403  (the wrapped C++ filters)

__all__ = ["vtkFaceClusterHierarchy", "vtkVectorRadiositySolve", "vtkRadiosityToPoints", "vtkRadiositySceneSource",
           "vtkRadiosityReference"]
