"""Error metrics: how far a radiosity result is from a reference, per face and on pictures.

    from fcr import metrics
    errors = metrics.radiosity_errors(result_mesh, reference_mesh)   # errors.l1, errors.l2
    image = metrics.image_errors("a.png", "b.png")                   # image.rmse, image.psnr

Per face, area weighted and relative, summed over the three colour channels c:

    L1 = sum_f A_f sum_c |B_fc - R_fc| / sum_f A_f sum_c |R_fc|
    L2 = sqrt(sum_f A_f sum_c (B_fc - R_fc)^2) / sqrt(sum_f A_f sum_c R_fc^2)

with B the result and R the reference on the same mesh (same faces in the same order). With
``regions`` (a region id per face, e.g. from ``grid_regions``) the same sums run over regions
instead, each region's B and R its faces' area-weighted means: a Monte Carlo reference's noise
averages out over a region's faces where it would swamp a per-face comparison. When
the reference carries ``RadiosityStandardError`` (a Monte Carlo reference), its own noise on
these metrics is reported too: a result equal to the true radiosity would still measure about
that much, so an error is only meaningful well above it.

``python3 -m fcr compare RESULT REFERENCE`` prints both for two meshes, or RMSE and PSNR for
two images.
"""
import math
import os
import sys
from typing import NamedTuple, Optional

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy

from .rendering import _cell_areas, _cell_rgb

STANDARD_ERROR_ARRAY = "RadiosityStandardError"


class MetricsError(ValueError):
    """Two data sets that cannot be compared, with the reason."""


class RadiosityErrors(NamedTuple):
    faces: int
    l1: float
    l2: float
    # The reference's own noise on L1 and L2 (from its standard errors), or None without them.
    reference_noise_l1: Optional[float]
    reference_noise_l2: Optional[float]


class ImageErrors(NamedTuple):
    pixels: int
    rmse: float   # in the images' own units (0..255 for 8-bit pictures)
    psnr: float   # dB against `peak`; infinite for identical images
    peak: float


def _face_values(mesh, name, role):
    values = _cell_rgb(mesh, name)
    if values is None:
        raise MetricsError(f"the {role} has no cell array '{name}'")
    return values


def grid_regions(mesh, cells=8):
    """A region id per face of ``mesh``: the cube of a fixed grid (``cells`` cubes along the
    longest side of the mesh's bounds) that holds the face's centroid, and which of the six axis
    directions its normal is nearest to, so that a region averages nearby faces facing the same
    way (the floor and the wall of a corner stay apart). Same mesh, same regions."""
    from vtkmodules.vtkFiltersCore import vtkCellCenters, vtkPolyDataNormals

    if cells < 1:
        raise MetricsError(f"a grid needs at least 1 cell along its longest side, not {cells}")
    centres = vtkCellCenters()
    centres.SetInputData(mesh)
    centres.VertexCellsOff()
    centres.Update()
    normals = vtkPolyDataNormals()
    for switch in ("ComputePointNormals", "Splitting", "Consistency", "AutoOrientNormals"):
        getattr(normals, switch + "Off")()
    normals.ComputeCellNormalsOn()
    normals.SetInputData(mesh)
    normals.Update()
    if normals.GetOutput().GetNumberOfCells() != mesh.GetNumberOfCells():
        raise MetricsError("grid regions need a mesh of polygons only")
    points = vtk_to_numpy(centres.GetOutput().GetPoints().GetData()).astype(numpy.float64)
    n = vtk_to_numpy(normals.GetOutput().GetCellData().GetNormals()).astype(numpy.float64)
    low = numpy.array(mesh.GetBounds()[0::2])
    size = max(float((numpy.array(mesh.GetBounds()[1::2]) - low).max()), 1e-300) / cells
    index = numpy.clip(((points - low) / size).astype(numpy.int64), 0, cells - 1)
    axis = numpy.abs(n).argmax(axis=1)
    direction = 2 * axis + (n[numpy.arange(len(n)), axis] < 0.0)
    return ((index[:, 0] * cells + index[:, 1]) * cells + index[:, 2]) * 6 + direction


def _region_means(values, weights, regions):
    """Per region, the ``weights``-weighted mean of each column of ``values``, and the weights' sum."""
    _, inverse = numpy.unique(regions, return_inverse=True)
    totals = numpy.stack([numpy.bincount(inverse, weights[:, 0] * values[:, c]) for c in range(values.shape[1])], 1)
    weight = numpy.bincount(inverse, weights[:, 0])[:, None]
    return totals / numpy.maximum(weight, 1e-300), weight, inverse


def radiosity_errors(result, reference, array="Radiosity", reference_array=None,
                     standard_error_array=STANDARD_ERROR_ARRAY, exclude_emitters=None, regions=None):
    """Area-weighted relative L1 and L2 of the cell array ``array`` of ``result`` against
    ``reference_array`` (default: the same name) of ``reference``, both vtkPolyData of one mesh.
    ``exclude_emitters``: the name of the reference's emission cell array, to leave out the
    faces that emit (whose radiosity is mostly their own emission, known exactly to every
    method, and which dominate L2). ``regions``: an integer region id per face (``grid_regions``)
    to compare region means instead of faces. Raises MetricsError when the meshes or arrays do
    not match."""
    reference_array = reference_array or array
    faces = result.GetNumberOfCells()
    if faces != reference.GetNumberOfCells():
        raise MetricsError(f"the result has {faces} faces and the reference {reference.GetNumberOfCells()}: "
                           "compare results on the same mesh")
    if faces == 0:
        raise MetricsError("the meshes have no faces")
    b = _face_values(result, array, "result")
    r = _face_values(reference, reference_array, "reference")
    areas = _cell_areas(reference)
    other = numpy.abs(_cell_areas(result) - areas) > 1e-6 * max(float(areas.max()), 1e-300)
    if other.any():
        raise MetricsError(f"{int(other.sum())} of {faces} faces differ in area between the result and the "
                           "reference: they are not the same mesh (same faces in the same order)")
    if not (numpy.isfinite(b).all() and numpy.isfinite(r).all()):
        raise MetricsError("the radiosity holds NaN or infinite values")
    weights = areas[:, None].copy()
    if exclude_emitters:
        emission = _face_values(reference, exclude_emitters, "reference")
        weights[(emission > 0.0).any(axis=1)] = 0.0
    errors = reference.GetCellData().GetArray(standard_error_array)
    sigma = None
    if errors is not None and errors.GetNumberOfTuples() == faces and errors.GetNumberOfComponents() == 3:
        sigma = vtk_to_numpy(errors).astype(numpy.float64).reshape(faces, 3)
    if regions is not None:
        regions = numpy.asarray(regions)
        if regions.shape != (faces,):
            raise MetricsError(f"{regions.size} region ids for {faces} faces: give one per face")
        face_weights = weights
        b, _, _ = _region_means(b, face_weights, regions)
        r, weights, inverse = _region_means(r, face_weights, regions)
        if sigma is not None:
            # A region mean's standard error: sqrt(sum w^2 sigma^2) / sum w over its faces.
            spread = numpy.stack([numpy.bincount(inverse, (face_weights[:, 0] * sigma[:, c]) ** 2)
                                  for c in range(3)], 1)
            sigma = numpy.sqrt(spread) / numpy.maximum(weights, 1e-300)
    l1_norm = float((weights * numpy.abs(r)).sum())
    l2_norm = math.sqrt(float((weights * r * r).sum()))
    if l1_norm == 0.0:
        raise MetricsError(f"the reference's '{reference_array}' is zero everywhere: relative errors are undefined")
    difference = b - r
    l1 = float((weights * numpy.abs(difference)).sum()) / l1_norm
    l2 = math.sqrt(float((weights * difference * difference).sum())) / l2_norm
    noise_l1 = noise_l2 = None
    if sigma is not None:
        # Expected |N(0, sigma)| is sigma sqrt(2 / pi); expected N(0, sigma)^2 is sigma^2.
        noise_l1 = math.sqrt(2.0 / math.pi) * float((weights * sigma).sum()) / l1_norm
        noise_l2 = math.sqrt(float((weights * sigma * sigma).sum())) / l2_norm
    return RadiosityErrors(faces, l1, l2, noise_l1, noise_l2)


def _image_array(image):
    """An image as an (h, w, components) float64 array: vtkImageData or a PNG file name."""
    if isinstance(image, (str, os.PathLike)):
        from vtkmodules.vtkIOImage import vtkPNGReader

        if not os.path.isfile(image):
            raise MetricsError(f"{image}: no such file")
        reader = vtkPNGReader()
        if not reader.CanReadFile(os.fspath(image)):
            raise MetricsError(f"{image}: not a PNG file")
        reader.SetFileName(os.fspath(image))
        reader.Update()
        image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    if scalars is None:
        raise MetricsError("the image has no pixel values")
    width, height, depth = image.GetDimensions()
    values = vtk_to_numpy(scalars).reshape(height * depth, width, scalars.GetNumberOfComponents())
    peak = {"unsigned char": 255.0, "unsigned short": 65535.0}.get(scalars.GetDataTypeAsString(), 1.0)
    return values.astype(numpy.float64), peak


def image_errors(a, b, peak=None):
    """RMSE and PSNR between two images of the same size (vtkImageData or PNG file names), over
    the colour channels (an alpha channel is left out). ``peak`` defaults to the largest value of
    the pixel type (255 for 8-bit pictures; 1 for floating point)."""
    first, first_peak = _image_array(a)
    second, _ = _image_array(b)
    if first.shape[:2] != second.shape[:2]:
        raise MetricsError(f"the images differ in size: {first.shape[1]} x {first.shape[0]} against "
                           f"{second.shape[1]} x {second.shape[0]} pixels")
    channels = min(first.shape[2], second.shape[2], 3)
    if channels not in (1, 3) or (first.shape[2] >= 3) != (second.shape[2] >= 3):
        raise MetricsError("compare two colour images or two grey ones")
    difference = first[:, :, :channels] - second[:, :, :channels]
    rmse = math.sqrt(float(numpy.mean(difference * difference)))
    peak = float(peak if peak is not None else first_peak)
    psnr = math.inf if rmse == 0.0 else 20.0 * math.log10(peak / rmse)
    return ImageErrors(first.shape[0] * first.shape[1], rmse, psnr, peak)


def _compare(args):
    from . import files

    try:
        if all(path.lower().endswith(".png") for path in (args.result, args.reference)):
            e = image_errors(args.result, args.reference)
            print(f"{args.result} against {args.reference}: {e.pixels} pixels, RMSE {e.rmse:.4g} "
                  f"(of {e.peak:g}), PSNR {e.psnr:.2f} dB")
            return 0
        result, reference = files.read_mesh(args.result), files.read_mesh(args.reference)
        e = radiosity_errors(result, reference, args.array, args.reference_array,
                             exclude_emitters=args.emission if args.exclude_emitters else None)
    except (MetricsError, files.MeshFileError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    noise = ""
    if e.reference_noise_l1 is not None:
        noise = (f" (the reference's own noise: L1 {e.reference_noise_l1:.4f}, "
                 f"L2 {e.reference_noise_l2:.4f})")
    faces = f"{e.faces} faces" + (" (emitters left out)" if args.exclude_emitters else "")
    print(f"{args.result} against {args.reference}: {faces}, '{args.array}' relative L1 {e.l1:.4f}, "
          f"L2 {e.l2:.4f}{noise}")
    return 0


def add_compare_command(commands):
    """Registers ``compare`` with the command line's subparsers."""
    compare = commands.add_parser(
        "compare", help="error of a result against a reference (meshes: relative L1, L2; images: RMSE, PSNR)",
        description="Compares two results. Two meshes (.vtp, .vtk, .ply, .stl, .obj) of the same faces in the "
                    "same order: the area-weighted relative L1 and L2 errors of the per-face radiosity of RESULT "
                    "against REFERENCE, summed over the colour channels, and, when the reference has the cell "
                    "array RadiosityStandardError (from vtkRadiosityReference), the part of them its own noise "
                    "accounts for. Two PNG pictures of the same size: the RMSE and the PSNR.")
    compare.add_argument("result", help="the result to judge (mesh or PNG)")
    compare.add_argument("reference", help="the reference (mesh or PNG), e.g. the output of vtkRadiosityReference")
    compare.add_argument("--array", default="Radiosity", help="cell array compared (default Radiosity)")
    compare.add_argument("--reference-array", help="cell array of the reference, if named otherwise (default: --array)")
    compare.add_argument("--exclude-emitters", action="store_true",
                         help="leave out the faces that emit (by the reference's --emission array)")
    compare.add_argument("--emission", default="Emission", help="emission cell array of the reference (default Emission)")
    compare.set_defaults(run=_compare)
    return compare
