"""Small vtkPolyData meshes built in the tests themselves."""
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
import os

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data")


def bunny():
    """The Stanford bunny of Data/bunny.vtp (3,674 triangles)."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(DATA, "bunny.vtp"))
    reader.Update()
    return reader.GetOutput()


def grid(n, quads=False):
    """An n x n grid on [0,1]^2 as 2 n^2 triangles (or n^2 quads), normals +z."""
    points = vtkPoints()
    for j in range(n + 1):
        for i in range(n + 1):
            points.InsertNextPoint(i / n, j / n, 0.0)
    cells = vtkCellArray()
    for j in range(n):
        for i in range(n):
            a, b, c, d = j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i
            if quads:
                cells.InsertNextCell(4, [a, b, c, d])
            else:
                cells.InsertNextCell(3, [a, b, c])
                cells.InsertNextCell(3, [a, c, d])
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    return mesh


def add_cell_array(mesh, name, components=1):
    """Adds a double cell array whose value is a known function of the cell id."""
    array = vtkDoubleArray()
    array.SetName(name)
    array.SetNumberOfComponents(components)
    for cell in range(mesh.GetNumberOfCells()):
        array.InsertNextTuple([cell * 0.5 + c for c in range(components)])
    mesh.GetCellData().AddArray(array)
    return array


def add_point_array(mesh, name, scale=1.0):
    """Adds a double point array whose value is the point id times `scale`."""
    array = vtkDoubleArray()
    array.SetName(name)
    for p in range(mesh.GetNumberOfPoints()):
        array.InsertNextValue(p * scale)
    mesh.GetPointData().AddArray(array)
    return array


class quiet_pipeline:
    """Silences VTK's log on stderr (the executive's "returned failure" report) inside a test
    that expects a filter to refuse its input; the filter's own messages are still observed."""

    def __enter__(self):
        from vtkmodules.vtkCommonCore import vtkLogger
        self.level = vtkLogger.GetCurrentVerbosityCutoff()
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
        return self

    def __exit__(self, *exc):
        from vtkmodules.vtkCommonCore import vtkLogger
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_INFO)
        return False


def inward_sphere(resolution=100, radius=1.0):
    """A closed UV sphere (vtkSphereSource, 2 resolution (resolution / 2) triangles) with its faces
    turned inward: an enclosure where every face sees every other unoccluded."""
    from vtkmodules.vtkFiltersCore import vtkReverseSense
    from vtkmodules.vtkFiltersSources import vtkSphereSource

    sphere = vtkSphereSource()
    sphere.SetRadius(radius)
    sphere.SetThetaResolution(resolution)
    sphere.SetPhiResolution(resolution // 2 + 1)
    inward = vtkReverseSense()
    inward.SetInputConnection(sphere.GetOutputPort())
    inward.ReverseCellsOn()
    inward.ReverseNormalsOn()
    inward.Update()
    mesh = vtkPolyData()
    mesh.ShallowCopy(inward.GetOutput())
    return mesh


def add_uniform_cell_array(mesh, name, value, components=3):
    """Adds a double cell array with the same value in every component of every cell."""
    array = vtkDoubleArray()
    array.SetName(name)
    array.SetNumberOfComponents(components)
    array.SetNumberOfTuples(mesh.GetNumberOfCells())
    array.Fill(value)
    mesh.GetCellData().AddArray(array)
    return array


def lit_sphere(resolution=100, reflectance=0.5, emission=1.0):
    """inward_sphere with uniform Reflectance and Emission (3 components): radiosity is
    emission / (1 - reflectance) everywhere."""
    mesh = inward_sphere(resolution)
    add_uniform_cell_array(mesh, "Reflectance", reflectance)
    add_uniform_cell_array(mesh, "Emission", emission)
    return mesh


def cell_areas(mesh):
    """The area of every cell, as a numpy array."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter

    sizes = vtkCellSizeFilter()
    sizes.SetInputData(mesh)
    sizes.ComputeVertexCountOff()
    sizes.ComputeLengthOff()
    sizes.ComputeVolumeOff()
    sizes.Update()
    return vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Area"))


def _write(writer, mesh, path):
    writer.SetFileName(path)
    writer.SetInputData(mesh)
    if writer.Write() != 1:
        raise RuntimeError(f"cannot write {path}")
    return path


def write_vtp(mesh, path):
    """Writes `mesh` as inline binary .vtp (appended data does not read back on Debian 12, see
    PLATFORM.md); returns the path."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    writer = vtkXMLPolyDataWriter()
    writer.SetDataModeToBinary()
    return _write(writer, mesh, path)


def write_stl(mesh, path):
    """Writes `mesh` as binary .stl (geometry only); returns the path."""
    from vtkmodules.vtkIOGeometry import vtkSTLWriter

    writer = vtkSTLWriter()
    writer.SetFileTypeToBinary()
    return _write(writer, mesh, path)


def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def write_text(path, text):
    with open(path, "w") as stream:
        stream.write(text)
    return path


def cube_room_obj(path, n, material_of_side, mtllib="room.mtl"):
    """Writes the inside of the unit cube as an .obj: n x n quads per side, facing into the cube,
    side k (0..5: -x, +x, -y, +y, -z, +z) under `usemtl material_of_side(k)`. Returns the path."""
    lines, vertices = [f"mtllib {mtllib}"], 0
    for side in range(6):
        axis, high = side // 2, side % 2
        u, v = (axis + 1) % 3, (axis + 2) % 3  # cyclic: u x v points along +axis
        lines.append(f"usemtl {material_of_side(side)}")
        for j in range(n):
            for i in range(n):
                corners = []
                for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    point = [0.0, 0.0, 0.0]
                    point[axis], point[u], point[v] = float(high), (i + du) / n, (j + dv) / n
                    corners.append(point)
                # Counter-clockwise about +axis: facing +axis, inward on the low side; reversed on the high.
                if high:
                    corners.reverse()
                lines += [f"v {x:g} {y:g} {z:g}" for x, y, z in corners]
                lines.append("f " + " ".join(str(vertices + k + 1) for k in range(4)))
                vertices += 4
    return write_text(path, "\n".join(lines) + "\n")
def snapshot(mesh):
    """A deep copy of `mesh`, to compare with after a filter ran on it."""
    copy = vtkPolyData()
    copy.DeepCopy(mesh)
    return copy


def differences(before, after, ignore=()):
    """What differs between two meshes: points, cells and the values of every point, cell and
    field array (NaN equal to NaN); names in `ignore` are arrays a filter adds. Empty if none."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    found = []

    def same(a, b):
        a, b = np.asarray(a), np.asarray(b)
        if a.shape != b.shape:
            return False
        if a.dtype.kind == "f":
            return bool(np.array_equal(a, b, equal_nan=True))
        return bool(np.array_equal(a, b))

    if before.GetNumberOfPoints() != after.GetNumberOfPoints() or (
            before.GetNumberOfPoints() and not same(vtk_to_numpy(before.GetPoints().GetData()),
                                                    vtk_to_numpy(after.GetPoints().GetData()))):
        found.append("points")
    for kind in ("Verts", "Lines", "Polys", "Strips"):
        a, b = getattr(before, "Get" + kind)(), getattr(after, "Get" + kind)()
        if a.GetNumberOfCells() != b.GetNumberOfCells() or (a.GetNumberOfCells() and not (
                same(vtk_to_numpy(a.GetConnectivityArray()), vtk_to_numpy(b.GetConnectivityArray())) and
                same(vtk_to_numpy(a.GetOffsetsArray()), vtk_to_numpy(b.GetOffsetsArray())))):
            found.append(kind.lower())
    for where in ("PointData", "CellData", "FieldData"):
        da, db = getattr(before, "Get" + where)(), getattr(after, "Get" + where)()
        names = {da.GetAbstractArray(i).GetName() for i in range(da.GetNumberOfArrays())}
        names |= {db.GetAbstractArray(i).GetName() for i in range(db.GetNumberOfArrays())}
        for name in sorted(n for n in names if n not in ignore):
            a, b = da.GetAbstractArray(name), db.GetAbstractArray(name)
            if a is None or b is None or not same(vtk_to_numpy(a), vtk_to_numpy(b)):
                found.append(f"{where} {name}")
    return found


def tree_in_room(leaves=2000, seed=1, n=8):
    """A "tree": `leaves` small triangles (about 4 cm, random orientation, one-sided) in a ball of
    radius 0.4 around (0, 0, 0.8), in a closed 2 m room (n x n squares per side, grey 0.5, facing
    in) with a 0.6 m square lamp (20) in the ceiling: disconnected, space-filling geometry, the
    face cluster paper's stated weakness. Leaves green (0.2, 0.6, 0.2)."""
    import numpy as np
    from vtkmodules.vtkCommonDataModel import vtkCellArray as _Cells
    rng = np.random.default_rng(seed)
    pts, tris, refl, emit = [], [], [], []
    def quad_grid(origin, u, v, normal_in, lamp=False):
        base = len(pts)
        for j in range(n + 1):
            for i in range(n + 1):
                pts.append(origin + u * i / n + v * j / n)
        for j in range(n):
            for i in range(n):
                a, b, c, d = base + j*(n+1)+i, base + j*(n+1)+i+1, base + (j+1)*(n+1)+i+1, base + (j+1)*(n+1)+i
                for t in ((a, b, c), (a, c, d)):
                    p = [pts[k] for k in t]
                    nn = np.cross(p[1]-p[0], p[2]-p[0])
                    if np.dot(nn, normal_in) < 0: t = (t[0], t[2], t[1])
                    tris.append(t)
                    cen = sum(p) / 3
                    is_lamp = lamp and abs(cen[0]) < 0.3 and abs(cen[1]) < 0.3
                    refl.append((0.5, 0.5, 0.5)); emit.append((20.0, 20.0, 20.0) if is_lamp else (0, 0, 0))
    L = 1.0
    O = np.array
    quad_grid(O([-L,-L,0.]), O([2*L,0,0]), O([0,2*L,0]), O([0,0,1.]))
    quad_grid(O([-L,-L,2*L]), O([2*L,0,0]), O([0,2*L,0]), O([0,0,-1.]), lamp=True)
    quad_grid(O([-L,-L,0.]), O([2*L,0,0]), O([0,0,2*L]), O([0,1.,0]))
    quad_grid(O([-L,L,0.]), O([2*L,0,0]), O([0,0,2*L]), O([0,-1.,0]))
    quad_grid(O([-L,-L,0.]), O([0,2*L,0]), O([0,0,2*L]), O([1.,0,0]))
    quad_grid(O([L,-L,0.]), O([0,2*L,0]), O([0,0,2*L]), O([-1.,0,0]))
    for k in range(leaves):
        while True:
            c = rng.uniform(-0.4, 0.4, 3)
            if np.linalg.norm(c) < 0.4: break
        c = c + O([0, 0, 0.8])
        base = len(pts)
        for i in range(3):
            pts.append(c + rng.normal(size=3) * 0.03)
        tris.append((base, base+1, base+2)); refl.append((0.2, 0.6, 0.2)); emit.append((0, 0, 0))
    mesh = vtkPolyData(); p = vtkPoints()
    for q in pts: p.InsertNextPoint(*q)
    cells = _Cells()
    for t in tris: cells.InsertNextCell(3, list(t))
    mesh.SetPoints(p); mesh.SetPolys(cells)
    for name, vals in (("Reflectance", refl), ("Emission", emit)):
        a = vtkDoubleArray(); a.SetName(name); a.SetNumberOfComponents(3)
        for v in vals: a.InsertNextTuple(v)
        mesh.GetCellData().AddArray(a)
    return mesh


def face_normals(mesh):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkFiltersCore import vtkPolyDataNormals

    normals = vtkPolyDataNormals()
    normals.SetInputData(mesh)
    normals.ComputePointNormalsOff()
    normals.ComputeCellNormalsOn()
    normals.ConsistencyOff()  # keep each face's own orientation: it decides which side emits
    normals.AutoOrientNormalsOff()
    normals.SplittingOff()
    normals.Update()
    return vtk_to_numpy(normals.GetOutput().GetCellData().GetNormals())


def decimate(original, larger, target):
    """`larger` (the original or a decimation of it) reduced to about `target` triangles by
    vtkQuadricDecimation, every cell array taken from the `original` face nearest to each new
    face's centroid."""
    import numpy
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkStaticCellLocator
    from vtkmodules.vtkFiltersCore import vtkQuadricDecimation
    from vtkmodules.vtkFiltersCore import vtkCellCenters
    from vtkmodules.vtkCommonCore import reference

    decimation = vtkQuadricDecimation()
    decimation.SetInputData(larger)
    decimation.SetTargetReduction(1.0 - target / larger.GetNumberOfCells())
    decimation.VolumePreservationOn()  # keeps thin parts (the lamps, the flagstone joints) in place
    decimation.Update()
    reduced = vtkPolyData()
    reduced.ShallowCopy(decimation.GetOutput())
    reduced.GetCellData().Initialize()
    reduced.GetPointData().Initialize()

    centres = vtkCellCenters()
    centres.SetInputData(reduced)
    centres.Update()
    centroids = vtk_to_numpy(centres.GetOutput().GetPoints().GetData())
    locator = vtkStaticCellLocator()
    locator.SetDataSet(original)
    locator.BuildLocator()
    nearest = numpy.empty(len(centroids), dtype=numpy.int64)
    closest, cell, sub, distance = [0.0, 0.0, 0.0], reference(0), reference(0), reference(0.0)
    for i, c in enumerate(centroids):
        locator.FindClosestPoint(c, closest, cell, sub, distance)
        nearest[i] = cell.get()

    source = original.GetCellData()
    for a in range(source.GetNumberOfArrays()):
        array = source.GetAbstractArray(a)
        values = vtk_to_numpy(array)[nearest]
        copy = numpy_to_vtk(numpy.ascontiguousarray(values), deep=1, array_type=array.GetDataType())
        copy.SetName(array.GetName())
        reduced.GetCellData().AddArray(copy)
    reduced.GetFieldData().ShallowCopy(original.GetFieldData())  # PartNames

    # Edge collapses may turn a face over; its emission and reflection would then face the wrong way.
    flipped = int((numpy.einsum("ij,ij->i", face_normals(reduced), face_normals(original)[nearest]) < 0.0).sum())
    return reduced, flipped
