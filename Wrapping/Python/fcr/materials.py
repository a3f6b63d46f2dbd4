"""Per-face Reflectance and Emission for meshes read from files that describe materials their own
way: a Wavefront .obj with its .mtl (diffuse colour Kd, emission Ke), colours of PLY or OBJ
faces and vertices, or one grey reflectance for every face.

The solver's input is the cell arrays Reflectance (3 components, each in [0, 1)) and Emission
(3 components, W per unit area). ``add_materials`` adds the ones a mesh lacks, when the file
says what they are, and returns sentences saying where they came from.
"""
import os

# Reflectance taken from a colour is capped here: the solver refuses 1 (white 255 or Kd 1 1 1
# would otherwise reflect everything), and light bounces slowly near it.
MAXIMUM_REFLECTANCE = 0.95
NO_MATERIAL = "NO_MATERIAL"  # vtkOBJReader's name for faces before any usemtl


class MaterialError(ValueError):
    """A mesh file whose materials cannot become Reflectance and Emission, with the reason."""


def read_mtl(path):
    """The materials of a Wavefront .mtl file: {name: {"Kd": (r, g, b), "Ke": (r, g, b)}}, with the
    keys present that the file gives. Only newmtl, Kd and Ke are read (the rest is about shading,
    textures and transparency, which radiosity does not use).

    VTK 9.2 parses .mtl files only inside vtkOBJImporter, which builds one actor per material for a
    renderer, keeps no Ke and has no Python binding for its parser, so the few lines are read here.
    """
    materials, current = {}, None
    with open(path, encoding="utf-8", errors="replace") as lines:
        for number, line in enumerate(lines, 1):
            words = line.split("#", 1)[0].split()
            if not words:
                continue
            if words[0] == "newmtl" and len(words) > 1:
                current = materials.setdefault(" ".join(words[1:]), {})
            elif words[0] in ("Kd", "Ke") and current is not None:
                try:
                    values = [float(v) for v in words[1:4]]
                except ValueError:
                    values = []
                if len(values) == 1:  # "Kd r" means grey: g and b default to r
                    values *= 3
                if len(values) != 3 or not all(v >= 0.0 for v in values):
                    raise MaterialError(f"{path}, line {number}: expected '{words[0]} r g b' with numbers at least 0, "
                                        f"got {line.strip()!r} (spectral and CIE XYZ colours are not supported)")
                current[words[0]] = tuple(values)
    return materials


def srgb_to_linear(encoded):
    """sRGB-encoded values in [0, 1] to linear ones (IEC 61966-2-1)."""
    import numpy

    encoded = numpy.asarray(encoded, dtype=numpy.float64)
    return numpy.where(encoded <= 0.04045, encoded / 12.92, numpy.power((encoded + 0.055) / 1.055, 2.4))


def _first_material(obj_path):
    """The material of an .obj's first face: the last usemtl before it, or None."""
    material = None
    with open(obj_path, encoding="utf-8", errors="replace") as lines:
        for line in lines:
            words = line.split()
            if words and words[0] == "usemtl" and len(words) > 1:
                material = words[1]
            elif words and words[0] == "f":
                break
    return material


def obj_face_materials(mesh, obj_path):
    """The material name of every face of a mesh read by vtkOBJReader (cell MaterialIds, field
    MaterialNames), or None when the file names no materials."""
    ids = mesh.GetCellData().GetArray("MaterialIds")
    names = mesh.GetFieldData().GetAbstractArray("MaterialNames")
    if ids is None or names is None:
        return None
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy

    table = [names.GetValue(i) for i in range(names.GetNumberOfValues())]
    faces = [table[i] if 0 <= i < len(table) else NO_MATERIAL for i in vtk_to_numpy(ids).tolist()]
    # VTK 9.2's reader marks its first face NO_MATERIAL even after a usemtl (it records the start
    # of "no material" at the first face unconditionally); its whole first run of faces then carries
    # NO_MATERIAL. When the file names a material before its first face, that run is that material.
    first = _first_material(obj_path)
    if first is not None:
        faces = [first if name == NO_MATERIAL else name for name in faces]
    return numpy.array(faces, dtype=object)


def _material_libraries(mesh, obj_path):
    libraries = mesh.GetFieldData().GetAbstractArray("MaterialLibraries")
    directory = os.path.dirname(os.path.abspath(obj_path))
    names = [libraries.GetValue(i) for i in range(libraries.GetNumberOfValues())] if libraries else []
    return [os.path.join(directory, name) for name in names]


def _count(number, noun):
    return f"{number} {noun}{'' if number == 1 else 's'}"


def _cell_array(mesh, name, values):
    from vtkmodules.util.numpy_support import numpy_to_vtk

    array = numpy_to_vtk(values, deep=1)
    array.SetName(name)
    mesh.GetCellData().AddArray(array)


def _colour_reflectance(mesh):
    """Per-face reflectance from uint8 colours: cell RGB(A) as they are, point RGB(A) (PLY and OBJ
    vertex colours) averaged over each face's corners; sRGB decoded, capped. With the array's
    name, or (None, None)."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy

    for data, on_points in ((mesh.GetCellData(), False), (mesh.GetPointData(), True)):
        for name in ("RGB", "RGBA"):
            array = data.GetArray(name)
            if array is None or array.GetNumberOfComponents() < 3:
                continue
            linear = srgb_to_linear(vtk_to_numpy(array)[:, :3] / 255.0)
            if on_points:
                polys = mesh.GetPolys()
                if polys.GetNumberOfCells() != mesh.GetNumberOfCells():
                    continue  # corners of cells other than polygons: leave it to the user
                offsets = vtk_to_numpy(polys.GetOffsetsArray()).astype(numpy.int64)
                corners = linear[vtk_to_numpy(polys.GetConnectivityArray()).astype(numpy.int64)]
                sums = numpy.add.reduceat(corners, offsets[:-1], axis=0) if len(offsets) > 1 else corners[:0]
                linear = sums / numpy.diff(offsets)[:, None]
            return numpy.minimum(linear, MAXIMUM_REFLECTANCE), f"{'point' if on_points else 'cell'} colours {name}"
    return None, None


def add_materials(mesh, path, reflectance_name="Reflectance", emission_name="Emission", default_reflectance=None):
    """Adds the cell arrays ``reflectance_name`` and ``emission_name`` to ``mesh`` (read from
    ``path``) where it has none and the file says what they are:

    - .obj with materials: Reflectance from each material's Kd, Emission from its Ke (0 for
      materials without Ke; added only when some material emits);
    - face or vertex colours (PLY, OBJ vertex colours): Reflectance, sRGB decoded;
    - ``default_reflectance`` (a grey in [0, 1)): faces that still have no reflectance.

    Reflectance from files is capped at MAXIMUM_REFLECTANCE. Returns sentences saying what was
    added; raises MaterialError when only some faces could be given a reflectance."""
    import numpy

    cells = mesh.GetCellData()
    faces = mesh.GetNumberOfCells()
    notes = []
    need_reflectance = cells.GetArray(reflectance_name) is None
    need_emission = cells.GetArray(emission_name) is None
    if faces == 0 or not (need_reflectance or need_emission):
        return notes
    reflectance = numpy.full((faces, 3), numpy.nan) if need_reflectance else None

    names = obj_face_materials(mesh, path) if path.lower().endswith(".obj") else None
    if names is not None:
        libraries = _material_libraries(mesh, path)
        materials = {}
        for library in libraries:
            if not os.path.isfile(library):
                raise MaterialError(f"{path} uses the material library {library}, which does not exist")
            materials.update(read_mtl(library))
        used = sorted(set(names.tolist()))
        if need_reflectance:
            for name in used:
                if "Kd" in materials.get(name, {}):
                    reflectance[names == name] = numpy.minimum(materials[name]["Kd"], MAXIMUM_REFLECTANCE)
            given = [name for name in used if "Kd" in materials.get(name, {})]
            if given:
                notes.append(f"{reflectance_name} from the diffuse colour Kd of {_count(len(given), 'material')} in "
                             f"{', '.join(os.path.basename(l) for l in libraries)}")
        emitting = [name for name in used if any(v > 0.0 for v in materials.get(name, {}).get("Ke", ()))]
        if need_emission and emitting:
            emission = numpy.zeros((faces, 3))
            for name in emitting:
                emission[names == name] = materials[name]["Ke"]
            _cell_array(mesh, emission_name, emission)
            count = int(numpy.isin(names, emitting).sum())
            notes.append(f"{emission_name} from the emission Ke of {_count(len(emitting), 'material')} "
                         f"({', '.join(emitting)}: {count} of {faces} faces emit)")

    if need_reflectance and numpy.isnan(reflectance[:, 0]).all():
        colours, source = _colour_reflectance(mesh)
        if colours is not None:
            reflectance = colours
            notes.append(f"{reflectance_name} from the {source} (sRGB decoded, capped at {MAXIMUM_REFLECTANCE})")
    if need_reflectance:
        missing = numpy.isnan(reflectance[:, 0])
        if missing.all() and default_reflectance is None:
            return notes  # nothing known: the caller explains what the mesh lacks
        if missing.any():
            if default_reflectance is None:
                unnamed = sorted(set(names[missing].tolist())) if names is not None else []
                raise MaterialError(
                    f"{path}: {int(missing.sum())} of {faces} faces have no reflectance"
                    + (f" (materials without a Kd line: {', '.join(unnamed)})" if unnamed else "")
                    + "; give those materials a 'Kd r g b' line, or pass --default-reflectance R for them")
            reflectance[missing] = default_reflectance
            notes.append(f"{reflectance_name} {default_reflectance:g} (grey, --default-reflectance) for "
                         f"{int(missing.sum())} of {faces} faces")
        _cell_array(mesh, reflectance_name, reflectance)
    return notes
